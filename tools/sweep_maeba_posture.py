#!/usr/bin/env python3
"""Runs the paper's feed-forward walking scenario from a grid of initial postures (docs/results_maeba.md).

    python3 tools/sweep_maeba_posture.py [--heeltoe build/apps/heeltoe] [--scenario scenarios/maeba_walk.scn]
                                         [--integrator cvode|fixed]

The paper gives no initial joint angles. This varies the swing leg (hip flexion, knee bend, foot pitch) and the lean
of the stance leg around the shipped posture, keeping everything else of the scenario (controller, K, d, g), and
prints one line per run: how it ended, heel strikes ("z6 <= 0"), stance changes, events, paper phases visited.
"""
import argparse
import itertools
import os
import re
import subprocess
import tempfile

PAPER = ["I", "I'", "II", "II'", "III", "III'", "IV"]


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--heeltoe", default=os.path.join(here, "build", "apps", "heeltoe"))
    p.add_argument("--scenario", default=os.path.join(here, "scenarios", "maeba_walk.scn"))
    p.add_argument("--integrator", choices=["cvode", "fixed"], default=None,
                   help="override the scenario's integrator (default: the scenario's)")
    a = p.parse_args()
    base = open(a.scenario).read()
    base = base.replace("urdf = ../models", "urdf = " + os.path.join(here, "models"))
    counts = {"runs": 0, "turnover": 0, "end": 0, "failed": 0}
    print("swing hip, knee, foot pitch, stance lean (deg) | ended | heel strikes, stance changes, events | paper phases")
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "posture.scn")
        for hip, knee, pitch, lean in itertools.product([-10, -20, -30], [20, 40, 60], [0, -10], [0, 5]):
            # Swing foot pitch = waist pitch (0) + hip + knee + ankle; the stance leg leans by `lean`, waist level.
            s = re.sub(r"q\.left_hip = .*", f"q.left_hip = {hip}", base)
            s = re.sub(r"q\.left_knee = .*", f"q.left_knee = {knee}", s)
            s = re.sub(r"q\.left_ankle = .*", f"q.left_ankle = {pitch - hip - knee}", s)
            s = re.sub(r"q\.right_ankle = .*", f"q.right_ankle = {lean}", s)
            s = re.sub(r"q\.right_hip = .*", f"q.right_hip = {-lean}", s)
            open(path, "w").write(s)
            r = subprocess.run([a.heeltoe, "walk", "--scenario", path, "--state-csv", os.path.join(work, "s.csv"),
                                "--events-csv", os.path.join(work, "e.csv")]
                               + (["--integrator", a.integrator] if a.integrator else []),
                               capture_output=True, text=True)
            out = r.stdout + r.stderr
            counts["runs"] += 1
            if r.returncode != 0:
                counts["failed"] += 1
                ended = out.splitlines()[0].replace("heeltoe walk: the run failed: ", "FAILED: ")
                numbers, phases = "", ""
            else:
                ended = re.search(r"ended: (.*)", out).group(1)
                counts["turnover" if "turnover" in ended else "end"] += 1
                m = re.search(r"heel strikes \(z6 <= 0\): (\d+), stance changes: (\d+), events: (\d+)", out)
                numbers = ", ".join(m.groups())
                seen = re.search(r"phases: (.*)", out).group(1).split(" ")
                phases = " ".join(ph for ph in PAPER if ph in seen)
            print(f"{hip:4d} {knee:4d} {pitch:4d} {lean:3d} | {ended[:110]} | {numbers} | {phases}")
    print(counts)


if __name__ == "__main__":
    main()
