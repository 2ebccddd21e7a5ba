#!/usr/bin/env python3
"""Pinocchio oracle for heeltoe's spatial contacts: a floating robot with two feet flat and sticking.

Usage:
    python pinocchio_contact_reference.py --urdf PATH --feet left_sole_link,right_sole_link --samples N --seed S
                                          --out FILE

Per sample: a random state (pinocchio_reference.draw_state) whose velocity is projected so that both feet are at rest
(J v = 0 for the two 6-D frame Jacobians), random torques, and Pinocchio's constraintDynamics with one
RigidConstraintModel CONTACT_6D per foot (LOCAL), its proximal settings made exact (mu = 0, accuracy 1e-14). The file
holds q, v, tau, the acceleration and each foot's contact wrench, in heeltoe's conventions (pinocchio_reference.py's
Layout: coordinates by joint name, base v = (omega; v), wrenches [moment; force] in world axes at the foot frame).
The script checks M a + nle = tau + sum J_i^T lambda_i and J a + drift = 0 before writing.
"""

import argparse
import os
import sys

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pinocchio_reference import Layout, draw_state, fail, fmt_all, close  # noqa: E402

FORMAT = "heeltoe-contact-oracle"


def six_d_contacts(model, data, frame_ids):
    """One RigidConstraintModel CONTACT_6D (LOCAL) per frame, their data, initialised for constraintDynamics."""
    constraints = pin.StdVec_RigidConstraintModel()
    for fid in frame_ids:
        frame = model.frames[fid]
        constraints.append(pin.RigidConstraintModel(pin.ContactType.CONTACT_6D, model, frame.parentJoint,
                                                    frame.placement, pin.ReferenceFrame.LOCAL))
    constraint_data = pin.StdVec_RigidConstraintData()
    for c in constraints:
        constraint_data.append(c.createData())
    pin.initConstraintDynamics(model, data, constraints, constraint_data)
    return constraints, constraint_data


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--urdf", required=True)
    ap.add_argument("--feet", required=True, help="two comma-separated frame names")
    ap.add_argument("--samples", required=True, type=int)
    ap.add_argument("--seed", required=True, type=int)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    try:
        model = pin.buildModelFromUrdf(args.urdf, pin.JointModelFreeFlyer(), False)
    except Exception as e:
        fail("Pinocchio cannot load %s: %s" % (args.urdf, e))
    data = model.createData()
    layout = Layout(model, True)
    feet = args.feet.split(",")
    ids = []
    for name in feet:
        if not model.existFrame(name):
            fail("no frame named %r" % name)
        ids.append(model.getFrameId(name))
    constraints, constraint_data = six_d_contacts(model, data, ids)
    exact = pin.ProximalSettings(1e-14, 0.0, 20)
    rng = np.random.default_rng(args.seed)
    lines = ["%s 1" % FORMAT, "nv %d" % model.nv, "coords %d %s" % (len(layout.names), " ".join(layout.names)),
             "frames %d %s" % (len(feet), " ".join(feet)), "samples %d" % args.samples]
    for s in range(args.samples):
        q_base, angles, v_h, _, tau_h = draw_state(rng, layout)
        q = layout.q_to_pin(q_base, angles)
        v = layout.vec_to_pin(v_h)
        tau = layout.vec_to_pin(tau_h)
        # Both feet at rest: v minus its part that moves them.
        pin.computeJointJacobians(model, data, q)
        pin.framesForwardKinematics(model, data, q)
        jac = np.vstack([pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL) for fid in ids])
        v = v - np.linalg.pinv(jac) @ (jac @ v)
        ddq = pin.constraintDynamics(model, data, q, v, tau, constraints, constraint_data, exact)
        # Self-checks: the equation of motion with the contact wrenches, and the feet's accelerations zero.
        nle = pin.nonLinearEffects(model, data, q, v)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        lam = np.concatenate([np.concatenate([f.linear, f.angular]) for f in (cd.contact_force for cd in constraint_data)])
        close(mass @ ddq + nle, tau + jac.T @ lam, 1e-9, "M a + nle = tau + J^T lambda")
        pin.forwardKinematics(model, data, q, v, ddq)
        pin.updateFramePlacements(model, data)
        for fid in ids:
            acc = pin.getFrameAcceleration(model, data, fid, pin.ReferenceFrame.LOCAL)
            close(acc.vector, np.zeros(6), 1e-8, "foot acceleration zero")
        lines.append("sample %d" % s)
        lines.append("q " + fmt_all(layout.q_to_heeltoe(q)))
        lines.append("v " + fmt_all(layout.vec_to_heeltoe(v)))
        lines.append("tau " + fmt_all(layout.vec_to_heeltoe(tau)))
        lines.append("ddq " + fmt_all(layout.vec_to_heeltoe(ddq)))
        for name, fid, f in zip(feet, ids, [cd.contact_force for cd in constraint_data]):
            rotation = data.oMf[fid].rotation
            lines.append("wrench %s %s" % (name, fmt_all(np.concatenate([rotation @ f.angular, rotation @ f.linear]))))
    with open(args.out, "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
