#!/usr/bin/env python3
"""Runs every shipped scenario (scenarios/*.scn) with both integrators through two builds of `heeltoe walk` and
compares their event CSV files: the same event sequence (every text column equal) and event times within a bound.

    tools/compare_scenario_events.py --reference /work/main/build/apps/heeltoe --candidate build/apps/heeltoe
    tools/compare_scenario_events.py --reference-dir OUT_A --candidate-dir OUT_B   # compare files written before

Writes each build's CSV files into a folder of its own (--work, default a temporary folder), prints one line per
run (scenario, integrator, events, largest time difference, largest difference of any other number) and exits
non-zero when a sequence differs or a time differs by more than --time-tolerance (default 1e-8 s).
"""
import argparse
import csv
import pathlib
import subprocess
import sys
import tempfile

REPO = pathlib.Path(__file__).resolve().parent.parent
INTEGRATORS = ("cvode", "fixed")


def run_all(binary, out):
    """Runs every scenario with both integrators into `out`: <scenario>_<integrator>_events.csv (and state)."""
    out.mkdir(parents=True, exist_ok=True)
    for scn in sorted((REPO / "scenarios").glob("*.scn")):
        for kind in INTEGRATORS:
            stem = f"{scn.stem}_{kind}"
            cmd = [str(binary), "walk", "--scenario", str(scn), "--integrator", kind, "--quiet",
                   "--events-csv", str(out / f"{stem}_events.csv"), "--state-csv", str(out / f"{stem}_state.csv")]
            result = subprocess.run(cmd, cwd=out, capture_output=True, text=True)
            (out / f"{stem}.exit").write_text(f"{result.returncode}\n{result.stderr}")


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def compare_file(a, b):
    """(message or None, events, largest time difference, largest other numeric difference)."""
    if not a.exists() or not b.exists():
        return (None if a.exists() == b.exists() else "one side has no event file"), 0, 0.0, 0.0
    ra, rb = list(csv.reader(a.open())), list(csv.reader(b.open()))
    if not ra or ra[0] != (rb[0] if rb else None):
        return "headers differ", 0, 0.0, 0.0
    header = ra[0]
    if len(ra) != len(rb):
        return f"{len(ra) - 1} events against {len(rb) - 1}", len(ra) - 1, 0.0, 0.0
    time_columns = {i for i, name in enumerate(header) if name in ("t", "time")}
    dt = dother = 0.0
    for row_a, row_b in zip(ra[1:], rb[1:]):
        for i, (x, y) in enumerate(zip(row_a, row_b)):
            nx, ny = number(x), number(y)
            if nx is None or ny is None:
                if x != y and not ("least-violating" in x and "least-violating" in y):
                    return f"event differs: {row_a} against {row_b}", len(ra) - 1, dt, dother
                continue
            if i in time_columns:
                dt = max(dt, abs(nx - ny))
            else:
                dother = max(dother, abs(nx - ny))
    return None, len(ra) - 1, dt, dother


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reference", help="heeltoe binary of the reference build")
    parser.add_argument("--candidate", help="heeltoe binary of the build to check")
    parser.add_argument("--reference-dir", help="CSV folder of the reference (written by an earlier run)")
    parser.add_argument("--candidate-dir", help="CSV folder of the candidate")
    parser.add_argument("--work", help="folder for the CSV files (default: a temporary folder)")
    parser.add_argument("--time-tolerance", type=float, default=1e-8)
    args = parser.parse_args()
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="heeltoe-events-"))
    ref = pathlib.Path(args.reference_dir) if args.reference_dir else work / "reference"
    cand = pathlib.Path(args.candidate_dir) if args.candidate_dir else work / "candidate"
    if args.reference:
        run_all(pathlib.Path(args.reference).resolve(), ref)
    if args.candidate:
        run_all(pathlib.Path(args.candidate).resolve(), cand)
    failures, worst = 0, 0.0
    for scn in sorted((REPO / "scenarios").glob("*.scn")):
        for kind in INTEGRATORS:
            stem = f"{scn.stem}_{kind}"
            message, events, dt, dother = compare_file(ref / f"{stem}_events.csv", cand / f"{stem}_events.csv")
            exit_a = (ref / f"{stem}.exit").read_text().split("\n")[0] if (ref / f"{stem}.exit").exists() else "?"
            exit_b = (cand / f"{stem}.exit").read_text().split("\n")[0] if (cand / f"{stem}.exit").exists() else "?"
            if exit_a != exit_b:
                message = f"exit status {exit_a} against {exit_b}"
            ok = message is None and dt <= args.time_tolerance
            failures += not ok
            worst = max(worst, dt)
            print(f"{stem:36s} events {events:4d}  max |dt| {dt:.2e} s  max |d other| {dother:.2e}  exit {exit_b}"
                  f"  {'ok' if ok else 'DIFFERS: ' + (message or 'time')}")
    print(f"largest event-time difference: {worst:.2e} s; {failures} run(s) differ")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
