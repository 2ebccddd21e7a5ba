#!/usr/bin/env python3
"""Where a run's soles are, computed by Pinocchio (not by heeltoe) from the state CSV's q columns, for the browser
test of heeltoe view's page (browser.mjs compares the page's drawn feet with these to 1e-6 m).

  expected_feet.py --urdf ROBOT.urdf --state RUN_state.csv --sole NAME:FRAME:HEEL:TOE [--sole ...]
                   [--instants 3] --out FEET.json

The base is read from the columns as heeltoe writes them: planar (q.base_x, q.base_z, q.base_pitch: the root link at
(x, 0, z) pitched about +y) or floating (q.root_joint.x … q.root_joint.qw, Pinocchio's free-flyer convention). Each
joint's angle comes from its q.<joint> column, by name. The instants are rows spread over the run (at 1/4, 1/2, 3/4
of its rows); where two rows share a time (before and after an event) the later one is the one the page shows.
"""
import argparse
import csv
import json

import numpy as np
import pinocchio as pin


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--urdf", required=True)
    p.add_argument("--state", required=True)
    p.add_argument("--sole", action="append", required=True, help="NAME:FRAME:HEEL:TOE")
    p.add_argument("--instants", type=int, default=3)
    p.add_argument("--out", required=True)
    a = p.parse_args()

    with open(a.state, newline="") as f:
        rows = list(csv.DictReader(f))
    floating = "q.root_joint.x" in rows[0]
    model = pin.buildModelFromUrdf(a.urdf, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(a.urdf)
    data = model.createData()

    times = [float(r["t"]) for r in rows]
    picks = []
    for k in range(1, a.instants + 1):
        i = (k * len(rows)) // (a.instants + 1)
        while i + 1 < len(rows) and times[i + 1] == times[i]:
            i += 1
        picks.append(i)

    soles = []
    for spec in a.sole:
        name, frame, heel, toe = spec.split(":")
        soles.append((name, model.getFrameId(frame), float(heel), float(toe)))

    instants = []
    for i in picks:
        row = rows[i]
        q = pin.neutral(model)
        first = 1
        if floating:
            q[:7] = [float(row["q.root_joint." + c]) for c in ("x", "y", "z", "qx", "qy", "qz", "qw")]
            q[3:7] /= np.linalg.norm(q[3:7])
            first = 2
        for j in range(first, model.njoints):
            angle, at = float(row["q." + model.names[j]]), model.joints[j].idx_q
            if model.joints[j].nq == 2:   # a continuous joint: Pinocchio's q is (cos, sin)
                q[at], q[at + 1] = np.cos(angle), np.sin(angle)
            else:
                q[at] = angle
        pin.framesForwardKinematics(model, data, q)
        base = pin.SE3.Identity()
        if not floating:
            x, z, pitch = (float(row["q.base_" + c]) for c in ("x", "z", "pitch"))
            base = pin.SE3(pin.utils.rotate("y", pitch), np.array([x, 0.0, z]))
        feet = []
        for name, fid, heel, toe in soles:
            placement = base * data.oMf[fid]
            at = lambda s: (placement.act(np.array([s, 0.0, 0.0]))).tolist()
            feet.append({"name": name, "heel": at(heel), "toe": at(toe)})
        instants.append({"t": times[i], "row": i + 2, "feet": feet})

    with open(a.out, "w") as f:
        json.dump({"by": "Pinocchio " + pin.__version__, "state": a.state, "instants": instants}, f, indent=1)


if __name__ == "__main__":
    main()
