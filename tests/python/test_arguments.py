"""Bad arguments raise a Python exception carrying the C++ message (the messages of test_arguments.cpp and of the
scenario reader), never crash: wrong sizes and shapes, NaN, unknown joints, frames and contacts, a Data of another
model, bad scenario values."""
import numpy as np
import pytest

import heeltoe as ht
from conftest import repo_path

BIPED = repo_path("models", "maeba_biped", "maeba_biped.urdf")
SCENARIO = repo_path("scenarios", "maeba_walk.scn")


@pytest.fixture
def biped():
    model = ht.load_urdf(BIPED, ht.Base.Planar)
    return model, ht.Data(model), model.neutral_configuration(), np.zeros(model.nv)


def test_a_vector_of_the_wrong_size_names_the_function_and_argument(biped):
    model, data, q, z = biped
    with pytest.raises(ht.ArgumentError, match=r"^rnea: a has size 3, expected 11$"):
        ht.rnea(model, data, q, z, np.zeros(3))
    with pytest.raises(ValueError, match=r"^crba: q has size 12, expected 11$"):   # an ArgumentError is a ValueError
        ht.crba(model, data, np.zeros(12))


def test_a_matrix_where_a_vector_is_expected(biped):
    model, data, q, z = biped
    with pytest.raises(ht.ArgumentError, match=r"^aba: tau has shape \(11, 2\), expected a vector$"):
        ht.aba(model, data, q, z, np.zeros((11, 2)))
    with pytest.raises(ht.ArgumentError, match=r"^gravity: q has shape \(\), expected a vector$"):
        ht.gravity(model, data, 1.0)


def test_not_finite_values_name_their_index(biped):
    model, data, q, z = biped
    bad = q.copy()
    bad[4] = np.nan
    with pytest.raises(ht.ArgumentError, match=r"^rnea: q\[4\] is not finite$"):
        ht.rnea(model, data, bad, z, z)
    v = z.copy()
    v[2] = np.inf
    with pytest.raises(ht.ArgumentError, match=r"^kinetic_energy: v\[2\] is not finite$"):
        ht.kinetic_energy(model, data, q, v)


def test_unknown_joints_frames_and_contacts(biped):
    model, data, q, _ = biped
    with pytest.raises(ht.ModelError, match="^model 'maeba_biped': no moving joint named 'knee'$"):
        model.q_index("knee")
    with pytest.raises(ht.ModelError, match="no frame, link or joint named 'toe_tip'"):
        ht.frame_jacobian(model, data, q, "toe_tip")
    with pytest.raises(ht.ArgumentError, match=r"frame_placement: frame index 999 does not exist"):
        ht.frame_placement(model, data, q, 999)
    contacts = ht.ContactSet()
    with pytest.raises(ht.Error, match="nowhere"):
        contacts.add_point(model, "tip", "nowhere")
    with pytest.raises(ht.ArgumentError, match="'left'"):
        contacts.index("left")


def test_a_data_of_another_model_is_refused(biped):
    model, _, q, z = biped
    other = ht.Data(ht.load_urdf(BIPED, ht.Base.Fixed))
    with pytest.raises(ht.ArgumentError, match=r"^rnea: data was made for another model"):
        ht.rnea(model, other, q, z, z)


def test_bad_urdf_and_scenario_files_carry_the_readers_messages(tmp_path):
    with pytest.raises(ht.ModelError, match="cannot open the file"):
        ht.load_urdf(str(tmp_path / "missing.urdf"))
    with pytest.raises(ht.ModelError, match="is not XML"):
        ht.load_urdf_string("# not a robot", source="robot.urdf")
    bad = tmp_path / "bad.scn"
    bad.write_text(open(SCENARIO).read().replace("friction = 0.5", "friction = high"))
    with pytest.raises(ht.ScenarioError) as from_file:
        ht.load_scenario(str(bad))
    line = [i + 1 for i, l in enumerate(bad.read_text().splitlines()) if l.startswith("friction = high")][0]
    assert str(from_file.value) == "%s:%d: [ground] friction: expected a number, got 'high'" % (bad, line)


def test_a_scenario_dict_gets_the_file_readers_messages():
    sections = {"robot": {"urdf": BIPED}, "ground": {"friction": "high"}}
    line = ht.scenario_text(sections).splitlines().index("friction = high") + 1
    with pytest.raises(ht.ScenarioError) as error:
        ht.scenario_from_dict(sections)
    assert str(error.value) == "<dict>:%d: [ground] friction: expected a number, got 'high'" % line
    with pytest.raises(ht.ScenarioError, match=r"\[ground\] frictoin"):
        ht.scenario_from_dict({"robot": {"urdf": BIPED}, "ground": {"frictoin": 0.5}})
    with pytest.raises(ht.ScenarioError, match=r"not a finite number"):
        ht.scenario_from_dict({"robot": {"urdf": BIPED}, "ground": {"friction": float("nan")}})
    with pytest.raises(ht.ScenarioError, match=r"^study.scn:\d+: \[run\] end"):
        ht.scenario_from_dict({"robot": {"urdf": BIPED}, "run": {"end": "soon"}}, source="study.scn")


def test_a_run_of_a_missing_robot_raises_before_any_output(tmp_path):
    scenario = ht.scenario_from_dict({"robot": {"urdf": str(tmp_path / "gone.urdf")}})
    with pytest.raises(ht.ModelError, match="gone.urdf"):
        ht.run_walk(scenario)
