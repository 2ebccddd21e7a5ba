"""One run of a study, as a Dask task or in a loop: the base scenario's text with the run's keys replaced, read by
the file reader and run without keeping its samples; its row of the results table. A run that cannot be read or
fails records its error: the study goes on."""
import os
import socket
import time

from .. import _heeltoe
from ..scenario import override_text

# The columns every row has, after the parameters.
OUTCOME_COLUMNS = ["outcome", "end_time", "distance", "steps", "heel_strikes", "events", "slips", "turnover",
                   "stop", "wall_seconds", "worker", "error"]


class BaseScenario:
    """The study's scenario file, read once by the client and shipped to the workers as text; relative robot
    paths stay relative to the file's folder."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        self.folder = os.path.dirname(self.path)
        with open(self.path, encoding="utf-8-sig") as f:
            self.text = f.read()

    def scenario(self, overrides):
        return _heeltoe.scenario_from_text(override_text(self.text, overrides), self.path, self.folder)


def outcome_of(run):
    """walked across (its end time), turned over, or failed (any other stop: Zeno, inconsistent, solver)."""
    if run.turned_over:
        return "turned over"
    return "walked across" if run.succeeded else "failed"


def run_one(base, run_id, parameters, overrides):
    """The results row of one run: the parameters, the outcome with its time and distance (the centre of mass's
    final x, m), steps, heel strikes, events, slips (contacts starting to slip), the wall time, any error."""
    began = time.perf_counter()
    row = {"run": run_id, **parameters}
    row.update({c: "" for c in OUTCOME_COLUMNS})
    row["worker"] = "%s:%d" % (socket.gethostname(), os.getpid())
    try:
        run = _heeltoe.run_walk(base.scenario(overrides), record=False)
    except Exception as e:  # a bad value or model: recorded, the study goes on
        row.update(outcome="error", error="%s: %s" % (type(e).__name__, e))
    else:
        com_x = run.numeric_columns.index("com.x")
        row.update(outcome=outcome_of(run), end_time=run.end_time, steps=run.steps, heel_strikes=run.heel_strikes,
                   events=len(run.events), slips=sum("starts slipping" in e.condition for e in run.events),
                   turnover=run.turnover if run.turned_over else "", stop=run.stop_reason,
                   error="" if run.succeeded else run.message)
        row["distance"] = run.last_state[com_x] if run.last_state else ""
    row["wall_seconds"] = time.perf_counter() - began
    return row
