"""A controller written in Python: τ = 0 from Python gives the scenario's own zero-controller run bit for bit; a
constant torque acts with its sign and size (the rod's pitch rate grows at the ABA's q̈ until it lands); the hooks
run at the start and at each committed event and see the committed contacts; what it raises, or a τ of the wrong
size or not finite, raises from run_walk."""
import numpy as np
import pytest

import heeltoe as ht
from conftest import repo_path

ROD = repo_path("scenarios", "rod_drop.scn")


class Recorder:
    """Applies `torque` on coordinate `index` (none if -1) and records what it is shown."""

    def __init__(self, nv, index=-1, torque=0.0):
        self.nv, self.index, self.value = nv, index, torque
        self.starts, self.events, self.calls, self.seen = 0, [], 0, set()

    def torque(self, t, q, v, sensors):
        self.calls += 1
        self.seen.add(sensors.describe())
        tau = np.zeros(self.nv)
        if self.index >= 0:
            tau[self.index] = self.value
        return tau

    def start(self, t, q, v, sensors):
        self.starts += 1
        self.start_modes = [sensors.touching(n) for n in sensors.names]

    def on_event(self, t, q, v, sensors):
        self.events.append((t, sensors.mode("end_b")))


def test_zero_torque_from_python_is_the_scenarios_zero_run_bit_for_bit():
    scenario = ht.load_scenario(ROD)
    passive = ht.run_walk(scenario)
    recorder = Recorder(3)
    driven = ht.run_walk(scenario, controller=recorder)
    assert passive.succeeded and driven.succeeded
    assert np.array_equal(driven.states, passive.states)
    assert [e.time for e in driven.events] == [e.time for e in passive.events]
    assert driven.controller_calls == recorder.calls + recorder.starts + len(recorder.events) > 100
    # One start hook, one hook per committed event (the landing: end_b sticks); before it nothing touched.
    assert recorder.starts == 1 and recorder.start_modes == [False, False]
    committed = [e for e in driven.events if e.to_phase != "turnover"]
    assert [t for t, _ in recorder.events] == [e.time for e in committed]
    assert recorder.events[0][1] == ht.ContactMode.Sticking
    assert recorder.seen == {"none", "end_b:sticking"}


def test_a_constant_torque_acts_with_its_sign_and_size():
    scenario = ht.load_scenario(ROD)
    model = ht.load_urdf(scenario.urdf, ht.Base.Planar)
    model.gravity = np.array([0.0, 0.0, -9.81])
    pitch = model.v_index("base_pitch")
    run = ht.run_walk(scenario, controller=Recorder(3, pitch, 0.5))
    frame = ht.state_frame(run)
    landing = run.events[0].time
    before = frame[frame["t"] < landing]
    # In the air, from rest: q̈ of the free rod under τ (ABA, not the simulator's KKT solve), constant.
    tau = np.zeros(3)
    tau[pitch] = 0.5
    q0 = before[["q.base_x", "q.base_z", "q.base_pitch"]].to_numpy()[0]
    ddq = ht.aba(model, ht.Data(model), q0, np.zeros(3), tau)
    assert ddq[pitch] > 0
    rates = before["v.base_pitch"].to_numpy()
    assert np.allclose(rates, ddq[pitch] * before["t"].to_numpy(), rtol=1e-8, atol=1e-10)
    assert len(rates) > 5


def test_a_plain_function_is_a_controller():
    scenario = ht.load_scenario(ROD)
    calls = []
    run = ht.run_walk(scenario, controller=lambda t, q, v, sensors: calls.append(t) or [0.0, 0.0, 0.0])
    assert run.succeeded and len(calls) > 100


def test_what_the_controller_raises_comes_out_of_run_walk():
    scenario = ht.load_scenario(ROD)

    def failing(t, q, v, sensors):
        if t > 0.05:
            raise KeyError("no gain for t = %.3f" % t)
        return np.zeros(3)
    with pytest.raises(KeyError, match="no gain for t"):
        ht.run_walk(scenario, controller=failing)


def test_a_bad_torque_raises_with_the_reason():
    scenario = ht.load_scenario(ROD)
    with pytest.raises(ht.ArgumentError, match=r"^controller: torque returned 2 values, expected 3 \(nv\)$"):
        ht.run_walk(scenario, controller=lambda t, q, v, s: np.zeros(2))
    with pytest.raises(ht.ArgumentError, match="not finite at index 1"):
        ht.run_walk(scenario, controller=lambda t, q, v, s: [0.0, np.nan, 0.0])
    with pytest.raises(ht.ArgumentError, match="torque returned str"):
        ht.run_walk(scenario, controller=lambda t, q, v, s: "zero")
    with pytest.raises(ht.ArgumentError, match="controller must be a callable"):
        ht.run_walk(scenario, controller=3)


def test_sensors_are_valid_during_their_call_only():
    kept = []
    ht.run_walk(ht.load_scenario(ROD), controller=lambda t, q, v, s: kept.append(s) or np.zeros(3))
    with pytest.raises(ht.ArgumentError, match="used after the controller call"):
        kept[0].names
