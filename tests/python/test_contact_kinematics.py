"""The contact and kinematics bindings against physics and their own definitions: a rod standing on one end is held
by m g with no acceleration, a sliding end's friction is −s K f_n; a DH chain's product of Eq. 1 equals its engine
model's frame placement; the sagittal IK's angles rebuild its ankle point (Eq. 13 as corrected); the numerical IK
reaches a pose made by forward kinematics."""
import math

import numpy as np
import pytest

import heeltoe as ht
from conftest import repo_path

ROD = repo_path("models", "rod", "rod.urdf")


@pytest.fixture
def standing_rod():
    """The 1 kg rod upright on its end_b (pitch 90°: +x points down), on flat ground of K = 0.4."""
    model = ht.load_urdf(ROD, ht.Base.Planar)
    model.gravity = np.array([0.0, 0.0, -9.81])
    data = ht.Data(model)
    q = np.zeros(model.nq)
    q[model.q_index("base_pitch")] = math.pi / 2
    q[model.q_index("base_z")] = 0.5
    end = ht.frame_placement(model, data, q, "end_b").translation
    assert abs(end[2]) < 1e-12
    contacts = ht.ContactSet()
    index = contacts.add_point(model, "end_b", "end_b")
    contacts.add_point(model, "end_a", "end_a")
    return model, data, q, contacts, index, end[0]


def test_a_rod_standing_on_its_end_is_held_by_its_weight(standing_rod):
    model, data, q, contacts, index, x = standing_rod
    solver = ht.ConstrainedDynamics(model, contacts)
    modes = contacts.all_off()
    modes[index] = ht.ContactState.sticking(x)
    ddq = solver.solve(data, q, np.zeros(model.nv), np.zeros(model.nv), modes, ht.Ground(0.0, 0.4))
    force = solver.forces[index]
    assert force.active and solver.rows == 2
    assert force.normal == pytest.approx(model.total_mass * 9.81, rel=1e-12)
    assert abs(force.tangential) < 1e-9 and np.max(np.abs(ddq)) < 1e-9
    assert not solver.forces[1 - index].active


def test_a_sliding_end_feels_friction_against_its_slip(standing_rod):
    model, data, q, contacts, index, _ = standing_rod
    solver = ht.ConstrainedDynamics(model, contacts)
    for direction in (1, -1):
        modes = contacts.all_off()
        modes[index] = ht.ContactState.sliding(direction)
        solver.solve(data, q, np.zeros(model.nv), np.zeros(model.nv), modes, ht.Ground(0.0, 0.4))
        force = solver.forces[index]
        assert force.normal > 0
        assert force.tangential == pytest.approx(-direction * 0.4 * force.normal, rel=1e-12)
    with pytest.raises(ht.ArgumentError):
        solver.solve(data, q, np.zeros(model.nv), np.zeros(model.nv), [], ht.Ground())


def test_ground_regions():
    ground = ht.Ground([ht.GroundRegion(0.0, 0.0, 0.5), ht.GroundRegion(7.0, 0.1, 0.02, "ice")])
    assert ground.friction(6.9) == 0.5 and ground.friction(7.0) == 0.02 and ground.height(8.0) == 0.1
    assert ground.regions[1].name == "ice"
    with pytest.raises(ht.ArgumentError, match="region"):
        ht.Ground([ht.GroundRegion(0.0), ht.GroundRegion(5.0), ht.GroundRegion(3.0)])


def two_link_chain():
    chain = ht.DhChain("arm")
    for name, a, alpha in (("shoulder", 0.3, 0.0), ("elbow", 0.25, math.pi / 2)):
        joint = ht.DhJoint()
        joint.name, joint.link, joint.a, joint.alpha = name, name + "_link", a, alpha
        joint.inertia = ht.Inertia(1.0, np.array([a / 2, 0, 0]), np.eye(3) * 1e-3)
        chain.add_joint(joint)
    return chain


def test_a_dh_chains_product_equals_its_models_frames():
    chain = two_link_chain()
    model = chain.build("arm")
    data = ht.Data(model)
    q = np.array([0.4, -1.1])
    product = ht.DhChain.dh_transform(q[0], 0, 0.3, 0) * ht.DhChain.dh_transform(q[1], 0, 0.25, math.pi / 2)
    for pose in (chain.frame_pose(q, 2), ht.frame_placement(model, data, q, chain.dh_frame_name(2))):
        assert np.allclose(pose.translation, product.translation, atol=1e-14)
        assert np.allclose(pose.rotation, product.rotation, atol=1e-14)
    assert np.allclose(product.translation[:2], [0.3 * math.cos(0.4) + 0.25 * math.cos(-0.7),
                                                 0.3 * math.sin(0.4) + 0.25 * math.sin(-0.7)], atol=1e-14)


def test_the_sagittal_ik_rebuilds_its_ankle():
    leg = ht.LegGeometry()
    hip, ankle = np.array([0.02, 0.5]), np.array([0.08, 0.16])
    ik = ht.sagittal_ik(leg, hip, ankle, 0.1)
    assert ik.flags.reachable and ik.knee >= 0
    rebuilt = hip - leg.thigh * np.array([math.sin(ik.hip_pitch), math.cos(ik.hip_pitch)]) \
        - leg.shank * np.array([math.sin(ik.shank_inclination), math.cos(ik.shank_inclination)])
    assert np.allclose(rebuilt, ankle, atol=1e-12)
    assert ik.ankle_pitch == pytest.approx(ik.foot_pitch - ik.shank_inclination, abs=1e-14)
    far = ht.sagittal_ik(leg, hip, np.array([0.0, -1.0]))
    assert not far.flags.reachable and far.flags.message


def test_the_numerical_ik_reaches_a_pose_of_forward_kinematics():
    robot = ht.load_dh_file(repo_path("models", "hernandez_biped", "hernandez_biped.dh"))
    model = ht.build_model(robot)
    data = ht.Data(model)
    legs = [n for n in model.joint_names if n.startswith("r_")][:6]
    q_target = model.neutral_configuration()
    for k, name in enumerate(legs):
        q_target[model.q_index(name)] = 0.1 * (k % 3) - 0.05
    frame = [f.name for f in model.frames if f.name.startswith("r_") and "sole" in f.name][0]
    target = ht.frame_placement(model, data, q_target, frame)
    ik = ht.NumericalIk(model, frame, legs)
    result = ik.solve(target, model.neutral_configuration())
    assert result.converged, result.message
    reached = ht.frame_placement(model, data, result.q, frame)
    assert np.allclose(reached.translation, target.translation, atol=1e-10)
    assert np.allclose(reached.rotation, target.rotation, atol=1e-10)
