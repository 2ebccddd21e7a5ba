"""A walking run from Python equals the command's CSV files bit for bit: every number of the state and event logs
(the CSV writes the shortest text that reads back as the same double), every phase and condition."""
import csv
import os
import subprocess

import numpy as np
import pytest

import heeltoe as ht
from conftest import repo_path


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def cli_run(heeltoe_cli, scenario, tmp_path, *extra):
    state, events = str(tmp_path / "state.csv"), str(tmp_path / "events.csv")
    subprocess.run([heeltoe_cli, "walk", "--scenario", scenario, "--state-csv", state, "--events-csv", events,
                    "--quiet", *extra], check=True)
    return read_csv(state), read_csv(events)


def assert_same_table(table, header, rows):
    assert list(table) == header
    for j, column in enumerate(header):
        cells = [r[j] for r in rows]
        values = table[column]
        if isinstance(values, np.ndarray):
            # Bit for bit: the CSV's text is the shortest one that reads back as the same double.
            assert np.array_equal(values, np.array([float(c) for c in cells]), equal_nan=True), column
            assert values.dtype == np.float64
        else:
            assert list(values) == cells, column


@pytest.mark.parametrize("name,extra,end", [
    ("maeba_walk.scn", [], None),                     # the paper's run, to its turnover
    ("maeba_walk_feedback.scn", ["--end", "4"], 4.0),  # feedback, four steps' worth, to its end time
    ("maeba_free_fall_slide.scn", ["--integrator", "fixed"], None),
    ("box_tumble.scn", [], None),                     # 3-D: a floating base, spatial sole, corners and edges
])
def test_a_run_equals_the_commands_csv_bit_for_bit(heeltoe_cli, tmp_path, name, extra, end):
    path = repo_path("scenarios", name)
    (state_header, state_rows), (event_header, event_rows) = cli_run(heeltoe_cli, path, tmp_path, *extra)
    scenario = ht.load_scenario(path)
    if end is not None:
        scenario.end_time = end
    if "fixed" in extra:
        scenario.integrator.kind = ht.IntegratorKind.FixedStep
    run = ht.run_walk(scenario)
    assert run.succeeded
    assert_same_table(ht.tables.state_table(run), state_header, state_rows)
    assert_same_table(ht.tables.event_table(run), event_header, event_rows)
    frame = ht.state_frame(run)
    assert list(frame.columns) == state_header and len(frame) == len(state_rows)
    assert np.array_equal(frame["t"].to_numpy(), [float(r[0]) for r in state_rows])
    assert list(ht.event_frame(run)["condition"]) == [r[3] for r in event_rows]


def test_the_run_writes_no_file_unless_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scenario = ht.load_scenario(repo_path("scenarios", "maeba_walk.scn"))
    scenario.end_time = 0.5
    ht.run_walk(scenario)
    assert os.listdir(tmp_path) == []
    run = ht.run_walk(scenario, write_files=True)
    assert sorted(os.listdir(tmp_path)) == sorted([scenario.state_csv, scenario.events_csv])
    header, rows = read_csv(tmp_path / scenario.state_csv)
    assert len(rows) == run.states.shape[0] and header == run.state_columns


def test_an_unrecorded_run_keeps_its_summary_and_last_state():
    scenario = ht.load_scenario(repo_path("scenarios", "maeba_walk.scn"))
    full, summary = ht.run_walk(scenario), ht.run_walk(scenario, record=False)
    assert summary.states is None and summary.phase == []
    assert np.array_equal(summary.last_state, full.states[-1])
    assert (summary.end_time, summary.turnover, summary.phases) == (full.end_time, full.turnover, full.phases)
    with pytest.raises(ValueError, match="not recorded"):
        ht.state_frame(summary)


def test_a_failed_run_reports_its_reason_and_raises_nothing():
    # A limit of two events in the whole run stops the paper's run at its third: reported in the result.
    scenario = ht.load_scenario(repo_path("scenarios", "maeba_walk.scn"), {"run.max_events": 2})
    run = ht.run_walk(scenario)
    assert not run.succeeded and run.stop_reason == "too many events", run.message
    assert len(run.events) <= 3


def test_ctrl_c_stops_a_run_inside_cpp_and_writes_nothing(tmp_path, monkeypatch):
    # SIGINT arrives 0.1 s into the feedback run (about 0.45 s in C++): KeyboardInterrupt is raised within about 50 ms
    # of wall time, not when the run would have ended, and the interrupted run leaves no file.
    import _thread
    import threading
    import time

    monkeypatch.chdir(tmp_path)
    scenario = ht.load_scenario(repo_path("scenarios", "maeba_walk_feedback.scn"))
    full_start = time.perf_counter()
    ht.run_walk(scenario, record=False)
    full = time.perf_counter() - full_start
    timer = threading.Timer(0.1, _thread.interrupt_main)
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ht.run_walk(scenario, write_files=True)
    elapsed = time.perf_counter() - start
    timer.join()
    assert elapsed < 0.1 + 0.5 * (full - 0.1), (elapsed, full)
    assert os.listdir(tmp_path) == []
    # The next run is not disturbed.
    assert ht.run_walk(scenario, record=False).succeeded
