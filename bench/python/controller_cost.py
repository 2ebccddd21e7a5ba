#!/usr/bin/env python3
"""The cost of one call of a controller written in Python (docs/python.md, "A controller in Python").

    PYTHONPATH=build/python build/venv/bin/python bench/python/controller_cost.py [--repeat 7]

Runs a scenario whose own controller is τ = 0 (C++) and the same scenario with τ = 0 returned by a Python function,
the median of `repeat` runs each; the difference of their wall times over the number of Python calls is the cost of
a call: taking the GIL, q and v as new arrays, the sensors object, the call and the check of τ.
"""
import argparse
import os
import statistics
import time

import numpy as np

import heeltoe as ht

HERE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def wall(scenario, controller=None):
    began = time.perf_counter()
    run = ht.run_walk(scenario, record=False, controller=controller)
    return time.perf_counter() - began, run


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default=os.path.join(HERE, "scenarios", "maeba_free_fall_toe.scn"))
    p.add_argument("--repeat", type=int, default=7)
    a = p.parse_args()
    scenario = ht.load_scenario(a.scenario)
    nv = ht.load_urdf(scenario.urdf, ht.Base.Planar).nv
    zero = np.zeros(nv)

    def python_zero(t, q, v, sensors):
        return zero

    native = [wall(scenario)[0] for _ in range(a.repeat)]
    runs = [wall(scenario, python_zero) for _ in range(a.repeat)]
    python = [w for w, _ in runs]
    calls = runs[0][1].controller_calls
    assert all(r.controller_calls == calls for _, r in runs)
    n, p_ = statistics.median(native), statistics.median(python)
    print("scenario %s: %d Python calls per run" % (os.path.basename(a.scenario), calls))
    print("C++ tau = 0: %.4f s (%.4f-%.4f); Python tau = 0: %.4f s (%.4f-%.4f)" % (
        n, min(native), max(native), p_, min(python), max(python)))
    print("cost of a call: %.2f us (median difference / calls)" % ((p_ - n) / calls * 1e6))
    print("load average: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
