"""The Python calls against Pinocchio (`pin`) on the real robots of the oracle suite (tests/oracle/robots.txt),
mapped to heeltoe's conventions by the oracle's own Layout (tests/oracle/pinocchio_reference.py): every algorithm
to 1e-10 relative, as the C++ oracle requires."""
import os
import sys

import numpy as np
import pytest

import heeltoe as ht
from conftest import ORACLE, oracle_robots

pin = pytest.importorskip("pinocchio")
sys.path.insert(0, ORACLE)
from pinocchio_reference import SIX_D_TO_HEELTOE, Layout, draw_state  # noqa: E402

ROBOTS = oracle_robots()
TOL = 1e-10
SAMPLES = 3


def close(mine, theirs, what):
    mine, theirs = np.asarray(mine, dtype=float), np.asarray(theirs, dtype=float)
    err = np.max(np.abs(mine - theirs)) if mine.size else 0.0
    assert err <= TOL * (1 + np.max(np.abs(theirs))), "%s: error %g" % (what, err)


def test_the_oracle_robots_are_found():
    assert len(ROBOTS) == 7, "example-robot-data's robots are missing (tools/python_env.sh installs them)"


@pytest.mark.parametrize("urdf,base", ROBOTS, ids=["%s_%s" % (os.path.basename(u)[:-5], b) for u, b in ROBOTS])
def test_every_algorithm_matches_pinocchio(urdf, base):
    floating = base == "floating"
    pmodel = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(urdf)
    pdata = pmodel.createData()
    layout = Layout(pmodel, floating)
    model = ht.load_urdf(urdf, ht.Base.Floating if floating else ht.Base.Fixed, mimic_as_independent=True,
                         massless_inertia_as_written=True)
    model.gravity = np.array([0.0, 0.0, -9.81])
    data = ht.Data(model)
    # heeltoe's coordinates of each joint, by name, in the layout's order.
    qi = ([model.q_index("root_joint") + k for k in range(7)] if floating else [])
    vi = ([model.v_index("root_joint") + k for k in range(6)] if floating else [])
    qi += [model.q_index(n) for n in layout.names]
    vi += [model.v_index(n) for n in layout.names]
    qi, vi = np.array(qi), np.array(vi)
    rng = np.random.default_rng(7)
    for _ in range(SAMPLES):
        q_base, angles, v_l, a_l, tau_l = draw_state(rng, layout)
        pq = layout.q_to_pin(q_base, angles)
        pv, pa, ptau = (layout.vec_to_pin(x) for x in (v_l, a_l, tau_l))
        q = np.empty(model.nq)
        q[qi] = np.concatenate([q_base, angles])
        v, a, tau = np.empty(model.nv), np.empty(model.nv), np.empty(model.nv)
        v[vi], a[vi], tau[vi] = v_l, a_l, tau_l

        def mine(x):
            return np.asarray(x)[vi]

        close(mine(ht.rnea(model, data, q, v, a)), layout.vec_to_heeltoe(pin.rnea(pmodel, pdata, pq, pv, pa)), "rnea")
        close(mine(ht.nonlinear_effects(model, data, q, v)),
              layout.vec_to_heeltoe(pin.nonLinearEffects(pmodel, pdata, pq, pv)), "nonlinear_effects")
        close(mine(ht.gravity(model, data, q)),
              layout.vec_to_heeltoe(pin.computeGeneralizedGravity(pmodel, pdata, pq)), "gravity")
        pm = pin.crba(pmodel, pdata, pq)
        pm = np.triu(pm) + np.triu(pm, 1).T
        close(ht.crba(model, data, q)[np.ix_(vi, vi)], layout.matrix_to_heeltoe(pm), "crba")
        close(mine(ht.aba(model, data, q, v, tau)), layout.vec_to_heeltoe(pin.aba(pmodel, pdata, pq, pv, ptau)), "aba")
        close(ht.center_of_mass(model, data, q), pin.centerOfMass(pmodel, pdata, pq), "center_of_mass")
        close(ht.center_of_mass_jacobian(model, data, q)[:, vi],
              layout.columns_to_heeltoe(pin.jacobianCenterOfMass(pmodel, pdata, pq)), "center_of_mass_jacobian")
        close(ht.kinetic_energy(model, data, q, v), pin.computeKineticEnergy(pmodel, pdata, pq, pv), "kinetic")
        close(ht.potential_energy(model, data, q), pin.computePotentialEnergy(pmodel, pdata, pq), "potential")
        # Every link frame: placement and world-aligned Jacobian.
        pin.computeJointJacobians(pmodel, pdata, pq)
        pin.updateFramePlacements(pmodel, pdata)
        for fid, frame in enumerate(pmodel.frames):
            if frame.type != pin.FrameType.BODY or not model.has_frame(frame.name):
                continue
            placement = ht.frame_placement(model, data, q, frame.name)
            close(placement.translation, pdata.oMf[fid].translation, "placement of " + frame.name)
            close(placement.rotation, pdata.oMf[fid].rotation, "orientation of " + frame.name)
            pj = pin.getFrameJacobian(pmodel, pdata, fid, pin.LOCAL_WORLD_ALIGNED)[SIX_D_TO_HEELTOE]
            close(ht.frame_jacobian(model, data, q, frame.name)[:, vi], layout.columns_to_heeltoe(pj),
                  "Jacobian of " + frame.name)
