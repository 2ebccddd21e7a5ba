"""Studies: on a LocalCluster of two workers a study gives the same table as its runs one by one; a worker that
dies mid-study loses no finished row and its run is retried; a run that fails records its error and the study goes
on; an interrupted study resumes where it stopped; the shipped studies and the command."""
import functools
import os
import signal
import subprocess
import sys

import cloudpickle
import pandas as pd
import pytest

import heeltoe.study as hs
from conftest import repo_path

SCENARIO = repo_path("scenarios", "maeba_walk.scn")
# Which columns depend on where and when a run ran, not on what it computed.
VOLATILE = ["wall_seconds", "worker"]


def small_study():
    """30 short runs of the paper's scenario (1.5 s each): friction × swing-hip angle, and one bad friction."""
    grid = {"ground.friction": [0.3, 0.5, 0.8, -1.0, 1.2], "hip": [-10, -15, -20, -25, -30, -35]}
    return hs.Study(SCENARIO, grid=grid, set={"initial.q.left_hip": "{hip}"}, end=1.5, name="small")


def table(path):
    t = hs.read_table(path).drop(columns=VOLATILE)
    return t.sort_values("run").reset_index(drop=True)


@pytest.fixture(scope="module")
def one_by_one(tmp_path_factory):
    path = tmp_path_factory.mktemp("serial") / "serial.csv"
    assert hs.run_study(small_study(), path, serial=True, progress=False) == 30
    return table(path)


@pytest.fixture(scope="module")
def client():
    with hs.dask_client(workers=2) as c:
        yield c


def test_one_by_one_records_every_run_and_the_bad_ones_error(one_by_one):
    assert len(one_by_one) == 30 and one_by_one["run"].is_unique
    bad = one_by_one[one_by_one["ground.friction"] == -1.0]
    assert len(bad) == 6 and set(bad["outcome"]) == {"error"}
    assert bad["error"].str.contains(r"ScenarioError: .*maeba_walk.scn:\d+: \[ground\] friction").all()
    good = one_by_one[one_by_one["ground.friction"] != -1.0]
    assert set(good["outcome"]) <= {"walked across", "turned over", "failed"} and (good["end_time"] > 0).all()
    assert (good.loc[good["outcome"] == "walked across", "end_time"] == 1.5).all()


def test_two_workers_give_the_same_table_as_one_by_one(tmp_path, client, one_by_one):
    path = tmp_path / "dask.csv"
    assert hs.run_study(small_study(), path, client=client, progress=False) == 30
    workers = hs.read_table(path)["worker"].dropna().unique()
    pd.testing.assert_frame_equal(table(path), one_by_one)
    assert len(workers) == 2, "both workers ran: %s" % workers


def die_once(marker, target_hip, base, run_id, parameters, overrides):
    """A runner whose process dies (SIGKILL) the first time it gets the target run."""
    if parameters.get("hip") == target_hip and parameters.get("ground.friction") == 0.8 and not os.path.exists(marker):
        open(marker, "w").close()
        os.kill(os.getpid(), signal.SIGKILL)
    return hs.run_one(base, run_id, parameters, overrides)


def test_a_dead_workers_run_is_retried_and_no_row_is_lost(tmp_path, client, one_by_one):
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    marker = str(tmp_path / "died")
    path = tmp_path / "dying.csv"
    runner = functools.partial(die_once, marker, -35)
    hs.run_study(small_study(), path, client=client, runner=runner, progress=False)
    assert os.path.exists(marker), "the worker did not die"
    pd.testing.assert_frame_equal(table(path), one_by_one)


def stop_after(count, base, run_id, parameters, overrides):
    """A runner interrupted (as by Ctrl-C) after `count` runs of this process."""
    stop_after.calls = getattr(stop_after, "calls", 0) + 1
    if stop_after.calls > count:
        raise KeyboardInterrupt
    return hs.run_one(base, run_id, parameters, overrides)


def test_an_interrupted_study_resumes_where_it_stopped(tmp_path, one_by_one):
    path = tmp_path / "resume.csv"
    stop_after.calls = 0
    with pytest.raises(KeyboardInterrupt):
        hs.run_study(small_study(), path, serial=True, runner=functools.partial(stop_after, 11), progress=False)
    assert len(hs.read_table(path)) == 11
    with open(path, "a") as f:
        f.write("cut-short,0.5")   # a row cut short by the interruption
    assert hs.run_study(small_study(), path, serial=True, progress=False) == 19
    pd.testing.assert_frame_equal(table(path), one_by_one)


def test_a_table_of_another_study_is_refused(tmp_path):
    path = tmp_path / "other.csv"
    path.write_text("run,x,outcome\n")
    with pytest.raises(ValueError, match="results of another study"):
        hs.run_study(small_study(), path, serial=True, progress=False)


def test_grids_lists_random_draws_and_templates():
    assert len(small_study().tasks()) == 30
    draws = hs.Study(SCENARIO, ranges={"ground.friction": (0.1, 0.9)}, samples=5, seed=3)
    again = hs.Study(SCENARIO, ranges={"ground.friction": (0.1, 0.9)}, samples=5, seed=3)
    assert draws.tasks() == again.tasks()
    assert all(0.1 <= p["ground.friction"] <= 0.9 for _, p, _ in draws.tasks())
    assert draws.tasks() != hs.Study(SCENARIO, ranges={"ground.friction": (0.1, 0.9)}, samples=5, seed=4).tasks()
    listed = hs.Study(SCENARIO, runs=[{"ground.friction": 0.2}, {"run.end": 2}])
    assert [o for _, _, o in listed.tasks()] == [{"ground.friction": 0.2}, {"run.end": 2}]
    ice = hs.load_study(repo_path("studies", "feedback_ice.toml"))
    tasks = ice.tasks()
    assert len(tasks) == 120
    assert tasks[0][2] == {"ground.region": "6.5 0 0.01 slippery"}
    posture = hs.load_study(repo_path("studies", "maeba_posture.toml")).tasks()
    assert len(posture) == 36 and posture[0][2]["initial.q.left_ankle"] == 0 - (-10) - 20
    with pytest.raises(hs.StudyError, match="'k' is not a parameter"):
        hs.Study(SCENARIO, grid={"K": [1]}, set={"ground.friction": "{k}"}).tasks()
    with pytest.raises(hs.StudyError, match="not arithmetic"):
        hs.Study(SCENARIO, grid={"K": [1]}, set={"ground.friction": "{__import__('os')}"}).tasks()


def test_the_command_runs_a_study_and_plots_it(tmp_path):
    out, png = tmp_path / "k.csv", tmp_path / "k.png"
    done = subprocess.run([sys.executable, "-m", "heeltoe.study", "--scenario", SCENARIO, "--grid",
                           "ground.friction=0.3,0.5", "--grid", "run.end=0.5,1", "--serial", "--quiet", "--out",
                           str(out), "--plot", str(png)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "4 runs (4 now)" in done.stdout and png.stat().st_size > 1000
    assert len(hs.read_table(out)) == 4
    bad = subprocess.run([sys.executable, "-m", "heeltoe.study", "--scenario", SCENARIO, "--grid", "x"],
                         capture_output=True, text=True)
    assert bad.returncode == 1 and "expected NAME=VALUE" in bad.stderr
