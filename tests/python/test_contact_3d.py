"""The 3-D contact layer from Python: spatial soles on Talos against Pinocchio's constraintDynamics with two 6-D
contacts (the C++ oracle's check, tests/test_contact_oracle.cpp, made from Python), a box on an incline that sticks or
slides down the fall line at g (sin θ − K cos θ), the sole's admissible-wrench margins, and bad input named."""
import math
import os
import sys

import numpy as np
import pytest

import heeltoe as ht
from conftest import ORACLE, oracle_robots, repo_path

GRAVITY = 9.81


def floating_box():
    model = ht.load_urdf(repo_path("models", "box", "box.urdf"), ht.Base.Floating)
    model.gravity = np.array([0.0, 0.0, -GRAVITY])
    return model


def resting_box(model, ground, yaw):
    """The box flat on the plane, its underside centred at the plane's point under the origin, turned by yaw."""
    plane = ground.plane(0)
    c, s = math.cos(yaw), math.sin(yaw)
    rotation = plane.basis @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    q = model.neutral_configuration()
    q[0:3] = plane.offset * plane.normal() + rotation @ np.array([0.0, 0.0, 0.1])
    w = math.sqrt(max(0.0, 1.0 + np.trace(rotation))) / 2.0
    q[3:7] = [(rotation[2, 1] - rotation[1, 2]) / (4 * w), (rotation[0, 2] - rotation[2, 0]) / (4 * w),
              (rotation[1, 0] - rotation[0, 1]) / (4 * w), w]
    return q, rotation


@pytest.mark.parametrize("ratio", [0.5, 1.1])
@pytest.mark.parametrize("heading", [0.0, 1.2, 2.5, -2.0])
def test_a_box_on_an_incline_sticks_or_slides_down_the_fall_line(ratio, heading):
    theta = math.radians(25.0)
    k = ratio * math.tan(theta)
    model, data = floating_box(), None
    data = ht.Data(model)
    contacts = ht.ContactSet()
    sole = contacts.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1)
    assert contacts.contacts[sole].kind == ht.ContactKind.Sole and contacts.contacts[sole].spatial()
    # Edge k runs from corner k to corner k + 1: corner0 = (heel, right), corner1 = (toe, right), ...
    assert [contacts.contacts[i].name for i in contacts.contacts[sole].edge_contacts] == [
        "bottom.right", "bottom.toe", "bottom.left", "bottom.heel"]
    ground = ht.Ground.inclined(theta, heading, k)
    n = ground.plane(0).normal()
    q, rotation = resting_box(model, ground, 0.4 * heading - 0.3)
    v = tau = np.zeros(model.nv)
    fall = np.array([0.0, 0.0, -1.0]) + n[2] * n
    fall /= np.linalg.norm(fall)
    solver = ht.ConstrainedDynamics(model, contacts)
    modes = contacts.all_off()
    if k > math.tan(theta):
        modes[sole] = ht.ContactState.sticking_at(q[0:3] - rotation @ np.array([0.0, 0.0, 0.1]))
        ddq = solver.solve(data, q, v, tau, modes, ground)
        assert np.max(np.abs(ddq)) < 1e-9
        f = solver.forces[sole]
        assert abs(np.linalg.norm(f.force - f.force.dot(n) * n) - 2.0 * GRAVITY * math.sin(theta)) < 1e-9
        assert f.friction_margin() > 0
    else:
        modes[sole] = ht.ContactState.sliding_along(fall)
        ddq = solver.solve(data, q, v, tau, modes, ground)
        # The centre's world acceleration R v̇ (v = (ω, v) in the box frame), no rotation.
        expected = GRAVITY * (math.sin(theta) - k * math.cos(theta)) * fall
        assert np.max(np.abs(rotation @ ddq[3:6] - expected)) < 1e-9
        assert np.max(np.abs(ddq[0:3])) < 1e-9


def test_a_sole_s_margins_place_its_centre_of_pressure():
    # The box on flat ground pushed down off-centre: the centre of pressure where the moment puts it, margins ≥ 0.
    model = floating_box()
    data = ht.Data(model)
    contacts = ht.ContactSet()
    sole = contacts.add_sole_polygon(model, "bottom", "bottom",
                                     np.array([[-0.25, -0.1], [0.25, -0.1], [0.25, 0.1], [-0.25, 0.1]]))
    box = contacts.contacts[sole]
    assert box.polygon.shape == (4, 2) and abs(box.torsion_radius) > 0.05
    ground = ht.Ground(0.0, 0.8)
    q = model.neutral_configuration()
    q[2] = 0.1
    modes = contacts.all_off()
    modes[sole] = ht.ContactState.sticking_at(np.zeros(3))
    # A moment about the box's +y axis (turning its +x end down) moves the pressure toward the toe: the ground's
    # moment −τ_y = −m g p_x balances it at p_x = 0.2 m, 0.05 m from the toe edge (0.1 m from the sides).
    tau = np.zeros(model.nv)
    tau[1] = 2.0 * GRAVITY * 0.2
    solver = ht.ConstrainedDynamics(model, contacts)
    solver.solve(data, q, np.zeros(model.nv), tau, modes, ground)
    f = solver.forces[sole]
    # The box body's world placement is the floating base's (the sole frame "bottom" is on it).
    body = ht.frame_placement(model, data, q, "bottom") * box.placement.inverse()
    rotation = ht.contact_frame_rotation(box, body, ground)
    margins = ht.sole_wrench_margins(box, rotation, f)
    assert abs(margins.lift - 2.0 * GRAVITY) < 1e-9
    assert np.max(np.abs(margins.center_of_pressure - [0.2, 0.0])) < 1e-12
    assert len(margins.edge) == 4 and min(margins.edge) > 0 and margins.slip > 0 and margins.spin > 0
    assert box.edge_names[margins.weakest_edge()] == "edge1"   # the edge at x = 0.25, nearest the pressure
    assert abs(margins.edge[1] - 2.0 * GRAVITY * 0.05) < 1e-9   # f_n times the distance to it


def test_bad_spatial_input_is_named():
    model = floating_box()
    contacts = ht.ContactSet()
    with pytest.raises(ht.ArgumentError, match="3 columns, expected 2"):
        contacts.add_sole_polygon(model, "s", "bottom", np.zeros((4, 3)))
    with pytest.raises(ht.ArgumentError, match="convex"):
        contacts.add_sole_polygon(model, "s", "bottom", np.array([[0.0, 0.0], [0.1, 0.0], [0.0, 0.1], [0.1, 0.1]]))
    with pytest.raises(ht.ArgumentError, match="slope"):
        ht.Ground.inclined(2.0, 0.0, 0.5)


pin = pytest.importorskip("pinocchio")
sys.path.insert(0, ORACLE)
from pinocchio_contact_reference import six_d_contacts  # noqa: E402
from pinocchio_reference import Layout, draw_state  # noqa: E402


def test_talos_on_both_flat_feet_matches_pinocchio_constraint_dynamics():
    talos = [u for u, b in oracle_robots() if b == "floating" and "talos" in u]
    assert talos, "example-robot-data's Talos is missing (tools/python_env.sh installs it)"
    urdf = talos[0]
    feet = ["left_sole_link", "right_sole_link"]
    pmodel = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer(), False)
    pdata = pmodel.createData()
    layout = Layout(pmodel, True)
    ids = [pmodel.getFrameId(f) for f in feet]
    constraints, cdata = six_d_contacts(pmodel, pdata, ids)
    exact = pin.ProximalSettings(1e-14, 0.0, 20)

    model = ht.load_urdf(urdf, ht.Base.Floating, mimic_as_independent=True, massless_inertia_as_written=True)
    model.gravity = np.array([0.0, 0.0, -9.81])
    data = ht.Data(model)
    contacts = ht.ContactSet()
    soles = [contacts.add_sole_rectangle(model, f, f, -0.1, 0.1, -0.065, 0.065) for f in feet]
    solver = ht.ConstrainedDynamics(model, contacts)
    modes = contacts.all_off()
    for s in soles:
        modes[s] = ht.ContactState.sticking_at(np.zeros(3))
    qi = np.array([model.q_index("root_joint") + k for k in range(7)] + [model.q_index(n) for n in layout.names])
    vi = np.array([model.v_index("root_joint") + k for k in range(6)] + [model.v_index(n) for n in layout.names])
    rng = np.random.default_rng(11)
    for _ in range(3):
        q_base, angles, v_h, _, tau_h = draw_state(rng, layout)
        pq, pv, ptau = layout.q_to_pin(q_base, angles), layout.vec_to_pin(v_h), layout.vec_to_pin(tau_h)
        pin.computeJointJacobians(pmodel, pdata, pq)
        pin.framesForwardKinematics(pmodel, pdata, pq)
        jac = np.vstack([pin.getFrameJacobian(pmodel, pdata, fid, pin.ReferenceFrame.LOCAL) for fid in ids])
        pv = pv - np.linalg.pinv(jac) @ (jac @ pv)   # both feet at rest
        pddq = pin.constraintDynamics(pmodel, pdata, pq, pv, ptau, constraints, cdata, exact)
        q, v, tau = np.empty(model.nq), np.empty(model.nv), np.empty(model.nv)
        q[qi] = np.concatenate([q_base, angles])
        v[vi], tau[vi] = layout.vec_to_heeltoe(pv), tau_h
        # Pinocchio has no joint damping: heeltoe gets τ + D q̇, so that the damping cancels.
        ddq = solver.solve(data, q, v, tau + model.damping * v, modes, ht.Ground(0.0, 100.0))
        expected = layout.vec_to_heeltoe(pddq)
        assert np.max(np.abs(ddq[vi] - expected)) <= 1e-9 * (1 + np.max(np.abs(expected)))
        for s, fid, cd in zip(soles, ids, cdata):
            rotation = pdata.oMf[fid].rotation
            theirs = np.concatenate([rotation @ cd.contact_force.angular, rotation @ cd.contact_force.linear])
            f = solver.forces[s]
            mine = np.concatenate([f.torque, f.force])
            assert np.max(np.abs(mine - theirs)) <= 1e-9 * (1 + np.max(np.abs(theirs))), (mine, theirs)
