"""python -m heeltoe.study: a parameter study of a walking scenario on Dask (docs/python.md, "Studies").

    python -m heeltoe.study studies/feedback_ice.toml --out ice.csv --plot ice.png
    python -m heeltoe.study --scenario scenarios/maeba_walk.scn --grid ground.friction=0.3,0.5,0.8 --out k.csv
    python -m heeltoe.study --scenario S.scn --random K=0.01:0.3 --samples 200 --seed 1 \\
                            --set "ground.region={K} 0 0.02 ice" --out r.csv --scheduler tcp://host:8786

A parameter `section.key` sets that scenario key; other names are variables for the --set templates. The table
(CSV, one row per run) is written as runs finish; run the same command again to resume an interrupted study.
"""
import argparse
import json
import os
import sys

from .engine import run_study
from .plot import plot_outcomes
from .spec import Study, StudyError, load_study
from .table import read_table


def _number(text):
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def _pairs(items, what):
    out = {}
    for item in items:
        if "=" not in item:
            raise StudyError("%s %r: expected NAME=VALUE" % (what, item))
        name, value = item.split("=", 1)
        out[name.strip()] = value
    return out


def study_of(a):
    """The study of a file, or of --scenario with --grid / --random / --runs."""
    if a.study:
        study = load_study(a.study)
        if a.end is not None:
            study.end = a.end
        study.set.update(_pairs(a.set, "--set"))   # e.g. --set run.integrator=fixed
        return study
    if not a.scenario:
        raise StudyError("give a study file, or --scenario with --grid, --random or --runs")
    grid = {n: [_number(x) for x in v.split(",")] for n, v in _pairs(a.grid, "--grid").items()}
    ranges = {}
    for n, v in _pairs(a.random, "--random").items():
        lo, _, hi = v.partition(":")
        ranges[n] = (float(lo), float(hi))
    runs = [json.loads(r) for r in a.runs]
    return Study(a.scenario, grid=grid or None, ranges=ranges or None, runs=runs or None, samples=a.samples,
                 seed=a.seed, set=_pairs(a.set, "--set"), end=a.end)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m heeltoe.study", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", nargs="?", help="a study file (TOML or JSON, studies/*.toml)")
    p.add_argument("--scenario", help="the base scenario file (without a study file)")
    p.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,...")
    p.add_argument("--random", action="append", default=[], metavar="NAME=LOW:HIGH")
    p.add_argument("--samples", type=int, default=0, help="random draws")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--runs", action="append", default=[], metavar="JSON", help='one run: \'{"ground.friction": 0.1}\'')
    p.add_argument("--set", action="append", default=[], metavar="KEY=TEMPLATE")
    p.add_argument("--end", type=float, help="end time of every run (s)")
    p.add_argument("--out", help="results table (CSV; default: <study name>.csv)")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--scheduler", help="an existing Dask scheduler, tcp://host:port")
    p.add_argument("--serial", action="store_true", help="one run after another in this process, without Dask")
    p.add_argument("--plot", help="draw the outcome over two parameters into this PNG")
    p.add_argument("--plot-x", help="the plot's x parameter (default: the study's, else the first)")
    p.add_argument("--plot-y", help="the plot's y parameter (default: the study's, else the second)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    a = p.parse_args(argv)
    try:
        study = study_of(a)
        out = a.out or study.name + ".csv"
        made = run_study(study, out, workers=a.workers, scheduler=a.scheduler, serial=a.serial,
                         progress=not a.quiet)
        table = read_table(out)
        counts = table["outcome"].value_counts().to_dict()
        print("%s: %d runs (%d now): %s" % (out, len(table), made, ", ".join("%d %s" % (n, o)
                                                                             for o, n in counts.items())))
        if a.plot:
            names = study.parameter_names()
            x = a.plot_x or study.plot.get("x") or names[0]
            y = a.plot_y or study.plot.get("y") or (names[1] if len(names) > 1 else names[0])
            plot_outcomes(table, x, y, a.plot, title="%s, %d runs" % (study.name, len(table)),
                          log_x=bool(study.plot.get("log_x")), log_y=bool(study.plot.get("log_y")))
            print("wrote " + a.plot)
    except (StudyError, OSError, ValueError) as e:
        sys.stderr.write("heeltoe.study: %s\n" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
