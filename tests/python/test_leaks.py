"""No reference leaks: 10 000 calls of each kind (a result view, a Transform, a failing call raising) leave the
reference counts of their arguments and the Python heap as they were."""
import gc
import sys
import tracemalloc

import numpy as np

import heeltoe as ht
from conftest import repo_path

CALLS = 10_000


def test_ten_thousand_calls_leak_no_reference():
    model = ht.load_urdf(repo_path("models", "maeba_biped", "maeba_biped.urdf"), ht.Base.Planar)
    data = ht.Data(model)
    q, v, a = model.neutral_configuration(), np.ones(model.nv), np.ones(model.nv)
    bad = np.zeros(3)

    def calls():
        ht.rnea(model, data, q, v, a)
        ht.crba(model, data, q)
        ht.frame_placement(model, data, q, "left_sole")
        ht.rnea(model, data, list(q), v, a)
        try:
            ht.aba(model, data, q, v, bad)
        except ht.ArgumentError:
            pass

    calls()   # first calls allocate lazily (numpy import, exception type)
    gc.collect()
    counts = [sys.getrefcount(x) for x in (model, data, q, v, a, bad)]
    tracemalloc.start()
    start, _ = tracemalloc.get_traced_memory()
    for _ in range(CALLS):
        calls()
    gc.collect()
    end, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert [sys.getrefcount(x) for x in (model, data, q, v, a, bad)] == counts
    assert end - start < 64 * 1024, "the Python heap grew by %d bytes over %d calls" % (end - start, CALLS)


def test_a_run_leaks_no_reference():
    scenario = ht.load_scenario(repo_path("scenarios", "maeba_free_fall_toe.scn"))
    scenario.end_time = 0.05
    ht.state_frame(ht.run_walk(scenario))   # the first call imports pandas
    gc.collect()
    count = sys.getrefcount(scenario)
    objects = len(gc.get_objects())
    for _ in range(200):
        run = ht.run_walk(scenario)
        ht.state_frame(run)
    del run
    gc.collect()
    assert sys.getrefcount(scenario) == count
    assert len(gc.get_objects()) - objects < 100
