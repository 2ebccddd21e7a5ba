"""A walking run's state and event logs as NumPy columns or pandas DataFrames, with the columns of the CSV files
of `heeltoe walk` (docs/cli.md), without writing a file."""
import numpy as np


def state_table(run):
    """{column: values} in the state CSV's order: float64 arrays (views of run.states) and the phase and stance
    columns as lists of str. The run must have been recorded (run_walk(..., record=True))."""
    if run.states is None:
        raise ValueError("state_table: the run was not recorded (run_walk(scenario, record=True))")
    numeric = dict(zip(run.numeric_columns, np.asarray(run.states).T))
    text = {"phase": run.phase, "stance": run.stance}
    return {c: text[c] if c in text else numeric[c] for c in run.state_columns}


def state_frame(run):
    """The state log as a pandas DataFrame (the state CSV's columns)."""
    import pandas as pd
    return pd.DataFrame(state_table(run), columns=run.state_columns)


def event_table(run):
    """{t, from, to, condition, heel_x}: the event CSV's rows — the initial state, every event, and the end when the
    run reached its end time."""
    rows = [(run.start_time, "start", run.phases[0], "initial state", run.start_front_heel_x)]
    rows += [(e.time, e.from_phase, e.to_phase, e.condition, e.heel_x) for e in run.events]
    if run.stop_reason == "end time":
        rows.append((run.end_time, run.phases[-1], "end", "end time", run.end_front_heel_x))
    columns = ["t", "from", "to", "condition", "heel_x"]
    table = {c: [r[i] for r in rows] for i, c in enumerate(columns)}
    table["t"] = np.array(table["t"], dtype=float)
    table["heel_x"] = np.array(table["heel_x"], dtype=float)
    return table


def event_frame(run):
    """The event log as a pandas DataFrame (the event CSV's columns)."""
    import pandas as pd
    return pd.DataFrame(event_table(run))
