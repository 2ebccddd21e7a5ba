#!/usr/bin/env python3
"""Pinocchio oracle for heeltoe's spatial contacts: a floating robot with two feet flat and sticking.

Usage:
    python pinocchio_contact_reference.py --urdf PATH --feet left_sole_link,right_sole_link --samples N --seed S
                                          --out FILE

Per sample: a random state (pinocchio_reference.draw_state) whose velocity is projected so that both feet are at rest
(J v = 0 for the two 6-D frame Jacobians), random torques, and Pinocchio's constraintDynamics with one
RigidConstraintModel CONTACT_6D per foot (LOCAL), its proximal settings made exact (mu = 0, accuracy 1e-14). The file
holds q, v, tau, the acceleration and each foot's contact wrench, in heeltoe's conventions (pinocchio_reference.py's
Layout: coordinates by joint name, base v = (omega; v), wrenches [moment; force] in world axes at the foot frame),
then computeConstraintDynamicsDerivatives: d ddq / d(q, v, tau) (nv x nv, rows and columns in the file's v order)
and each foot's d wrench / d(q, v, tau) (6 x nv). Pinocchio's force derivatives are of the LOCAL force f_l; the world
wrench is w = R f_l, so dw/dq_j = R df_l/dq_j + omega_j x (R f_l), omega_j the foot's world angular velocity per unit
tangent step j (the LOCAL_WORLD_ALIGNED Jacobian's angular rows); R is fixed under v and tau.
The script checks M a + nle = tau + sum J_i^T lambda_i and J a + drift = 0 before writing, and on the first sample
the derivatives against central differences of constraintDynamics through integrate (1e-5 relative).
"""

import argparse
import os
import sys

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pinocchio_reference import Layout, draw_state, fail, fmt_all, close  # noqa: E402

FORMAT = "heeltoe-contact-oracle"
VERSION = 2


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


def world_wrench(data, fid, force):
    """A foot's LOCAL contact force -> [moment; force] in world axes at the foot frame."""
    rotation = data.oMf[fid].rotation
    return np.concatenate([rotation @ force.angular, rotation @ force.linear])


def derivative_lines(model, data, constraints, constraint_data, settings, layout, feet, ids, q, v, tau, check):
    """computeConstraintDynamicsDerivatives at (q, v, tau), in heeltoe's conventions, as text lines."""
    nv = model.nv
    pin.constraintDynamics(model, data, q, v, tau, constraints, constraint_data, settings)
    forces = [cd.contact_force.copy() for cd in constraint_data]
    ddq_dq, ddq_dv, ddq_dtau, dl_dq, dl_dv, dl_dtau = [np.array(x) for x in pin.computeConstraintDynamicsDerivatives(
        model, data, constraints, constraint_data, settings)]
    pin.computeJointJacobians(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    # Per foot: d(world wrench)/d(q, v, tau) (6 x nv, Pinocchio's column order).
    wrench_derivatives = []
    for k, (fid, f) in enumerate(zip(ids, forces)):
        rotation = data.oMf[fid].rotation
        rows = slice(6 * k, 6 * k + 6)
        omega = pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[3:6]
        w = world_wrench(data, fid, f)
        per = []
        for which, dl in enumerate((dl_dq, dl_dv, dl_dtau)):
            d = np.vstack([rotation @ dl[rows][3:6], rotation @ dl[rows][0:3]])
            if which == 0:
                d[0:3] += np.cross(omega.T, w[0:3]).T
                d[3:6] += np.cross(omega.T, w[3:6]).T
            per.append(d)
        wrench_derivatives.append(per)
    if check:
        check_by_differences(model, data, constraints, constraint_data, settings, ids, q, v, tau,
                             (ddq_dq, ddq_dv, ddq_dtau), wrench_derivatives)
    out = []
    for name, m in zip(("ddq_dq", "ddq_dv", "ddq_dtau"), (ddq_dq, ddq_dv, ddq_dtau)):
        out.append(name + " " + fmt_all(layout.matrix_to_heeltoe(m).ravel()))
    for name, per in zip(feet, wrench_derivatives):
        for label, d in zip(("dq", "dv", "dtau"), per):
            out.append("dwrench_%s %s %s" % (label, name, fmt_all(layout.columns_to_heeltoe(d).ravel())))
    return out


def check_by_differences(model, data, constraints, constraint_data, settings, ids, q, v, tau, ddq_d, wrench_d):
    """Central differences (h = 1e-6) of constraintDynamics along each tangent of q, each v and each tau."""
    nv, h = model.nv, 1e-6

    def solve(qs, vs, ts):
        ddq = pin.constraintDynamics(model, data, qs, vs, ts, constraints, constraint_data, settings).copy()
        pin.framesForwardKinematics(model, data, qs)
        return ddq, [world_wrench(data, fid, cd.contact_force) for fid, cd in zip(ids, constraint_data)]

    for which in range(3):
        a_fd, w_fd = np.zeros((nv, nv)), [np.zeros((6, nv)) for _ in ids]
        for j in range(nv):
            sides = []
            for e in (h, -h):
                d = np.zeros(nv)
                d[j] = e
                sides.append(solve(pin.integrate(model, q, d) if which == 0 else q, v + d if which == 1 else v,
                                   tau + d if which == 2 else tau))
            a_fd[:, j] = (sides[0][0] - sides[1][0]) / (2 * h)
            for k in range(len(ids)):
                w_fd[k][:, j] = (sides[0][1][k] - sides[1][1][k]) / (2 * h)
        close(ddq_d[which], a_fd, 1e-5, "d ddq against central differences (%d)" % which)
        for k in range(len(ids)):
            close(wrench_d[k][which], w_fd[k], 1e-5, "d wrench against central differences (%d)" % which)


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
    lines = ["%s %d" % (FORMAT, VERSION), "nv %d" % model.nv, "coords %d %s" % (len(layout.names), " ".join(layout.names)),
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
        lines.extend(derivative_lines(model, data, constraints, constraint_data, exact, layout, feet, ids, q, v, tau,
                                      check=(s == 0)))
    with open(args.out, "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
