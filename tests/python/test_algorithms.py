"""The algorithms through the binding against their own identities on random states of the paper's planar biped
and of the floating-base Solo-12 shape (a URDF written here): what the C++ suite proves of the C++ functions,
proven again of the Python calls, plus the views handed out (no copy, read-only, kept alive by Data)."""
import gc

import numpy as np
import pytest

import heeltoe as ht
from conftest import repo_path

BIPED = repo_path("models", "maeba_biped", "maeba_biped.urdf")


def random_state(model, rng):
    q = ht.random_configuration(model, int(rng.integers(1 << 31)))
    return q, rng.uniform(-2, 2, model.nv), rng.uniform(-2, 2, model.nv)


def close(x, y, tol):
    x, y = np.asarray(x), np.asarray(y)
    assert np.max(np.abs(x - y)) <= tol * (1 + np.max(np.abs(y))), (x, y)


@pytest.fixture(params=[ht.Base.Planar, ht.Base.Floating], ids=["planar", "floating"])
def biped(request):
    model = ht.load_urdf(BIPED, request.param)
    return model, ht.Data(model)


def test_inverse_and_forward_dynamics_agree(biped):
    model, data = biped
    rng = np.random.default_rng(1)
    for _ in range(20):
        q, v, a = random_state(model, rng)
        tau = ht.rnea(model, data, q, v, a).copy()
        mass = ht.crba(model, data, q).copy()
        h = ht.nonlinear_effects(model, data, q, v).copy()
        close(tau, mass @ a + h, 1e-12)
        close(mass, mass.T, 1e-14)
        close(ht.aba(model, data, q, v, tau), a, 1e-10)
        close(ht.gravity(model, data, q), ht.nonlinear_effects(model, data, q, np.zeros(model.nv)), 1e-14)
        close(ht.kinetic_energy(model, data, q, v), 0.5 * v @ mass @ v, 1e-12)


def test_jacobians_are_the_derivatives_of_placements(biped):
    model, data = biped
    rng = np.random.default_rng(2)
    q, v, _ = random_state(model, rng)
    eps = 1e-6
    frame = "left_sole"
    jac = ht.frame_jacobian(model, data, q, frame).copy()
    # The classical velocity of the frame's origin by central differences along v.
    ahead = ht.frame_placement(model, data, ht.integrate(model, q, v, eps), frame).translation
    behind = ht.frame_placement(model, data, ht.integrate(model, q, v, -eps), frame).translation
    close(jac[3:] @ v, (ahead - behind) / (2 * eps), 1e-7)
    ht.forward_kinematics(model, data, q, v)
    close(ht.frame_velocity(model, data, frame), jac @ v, 1e-12)
    jcom = ht.center_of_mass_jacobian(model, data, q)
    close(jcom @ v, ht.center_of_mass_velocity(model, data, q, v), 1e-12)
    c_ahead = ht.center_of_mass(model, data, ht.integrate(model, q, v, eps)).copy()
    c_behind = ht.center_of_mass(model, data, ht.integrate(model, q, v, -eps)).copy()
    close((c_ahead - c_behind) / (2 * eps), ht.center_of_mass_velocity(model, data, q, v), 1e-7)


def test_potential_energy_is_weight_times_height(biped):
    model, data = biped
    q = ht.random_configuration(model, 3)
    g = -model.gravity[2]
    close(ht.potential_energy(model, data, q), model.total_mass * g * ht.center_of_mass(model, data, q)[2], 1e-12)


def test_derivatives_match_finite_differences():
    model = ht.load_urdf(BIPED, ht.Base.Planar)
    data = ht.Data(model)
    q, v, a = random_state(model, np.random.default_rng(4))
    d_dq, d_dv, d_da = (x.copy() for x in ht.rnea_derivatives(model, data, q, v, a))
    eps = 1e-6
    for i in range(model.nv):
        e = np.zeros(model.nv)
        e[i] = eps
        fd_v = (ht.rnea(model, data, q, v + e, a) - ht.rnea(model, data, q, v - e, a).copy()) / (2 * eps)
        up = ht.rnea(model, data, ht.integrate(model, q, e), v, a).copy()
        down = ht.rnea(model, data, ht.integrate(model, q, -e), v, a).copy()
        close(d_dv[:, i], fd_v, 1e-7)
        close(d_dq[:, i], (up - down) / (2 * eps), 1e-6)
    close(d_da, ht.crba(model, data, q), 1e-12)
    _, _, minv = ht.aba_derivatives(model, data, q, v, a)
    close(minv @ ht.crba(model, data, q), np.eye(model.nv), 1e-9)


def test_results_are_new_arrays_and_data_holds_read_only_views():
    model = ht.load_urdf(BIPED, ht.Base.Planar)
    data = ht.Data(model)
    q = model.neutral_configuration()
    z = np.zeros(model.nv)
    tau = ht.rnea(model, data, q, z, z)
    # A result is the caller's: a later call does not change it, so f(x) - f(y) means what it says.
    other = ht.rnea(model, data, q, z, np.ones(model.nv))
    assert not np.shares_memory(tau, other) and not np.array_equal(tau, other)
    close(other - tau, ht.crba(model, data, q) @ np.ones(model.nv), 1e-12)
    # data's arrays are the workspaces themselves: no copy, read-only, and they keep Data alive.
    view = data.tau
    assert np.shares_memory(view, data.tau) and not view.flags.writeable and np.array_equal(view, other)
    with pytest.raises(ValueError):
        view[0] = 1.0
    ht.rnea(model, data, q, z, z)
    assert np.array_equal(view, tau)
    mass = data.mass_matrix
    del data
    gc.collect()
    assert np.all(np.isfinite(view)) and mass.shape == (model.nv, model.nv)


def test_lists_and_integer_arrays_are_converted():
    model = ht.load_urdf(BIPED, ht.Base.Planar)
    data = ht.Data(model)
    q = model.neutral_configuration()
    expected = ht.rnea(model, data, q, np.zeros(model.nv), np.zeros(model.nv)).copy()
    got = ht.rnea(model, data, list(q), [0] * model.nv, np.zeros(model.nv, dtype=int))
    assert np.array_equal(got, expected)
    strided = np.zeros((model.nv, 2))[:, 0]   # not contiguous: converted once
    assert np.array_equal(ht.rnea(model, data, q, strided, strided), expected)
