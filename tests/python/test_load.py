"""polyform.load: files and dicts, and bad input as ValueError naming the JSON path."""
import json

import pytest

import polyform
from conftest import config


def test_loads_a_file_and_a_dict_alike():
    from_file = polyform.load(str(config("hexagon")))
    from_dict = polyform.load(json.loads(config("hexagon").read_text()))
    assert from_file.name == "hexagon"
    assert from_file.robots == 6
    assert from_file.model == "bullet"
    assert from_file.duration == 150.0
    assert from_file.to_dict() == from_dict.to_dict()


def test_accepts_a_path_object():
    assert polyform.load(config("obstacle")).name == polyform.load(str(config("obstacle"))).name


def test_to_dict_loads_back_to_the_same_experiment():
    e = polyform.load(config("failure"))
    assert polyform.load(e.to_dict()).to_dict() == e.to_dict()


def test_a_bad_value_in_a_file_names_the_file_and_the_json_path(tmp_path):
    doc = json.loads(config("obstacle").read_text())
    doc["obstacles"][0]["radius"] = -2
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(ValueError) as err:
        polyform.load(str(path))
    assert str(path) in str(err.value)
    assert "/obstacles/0/radius" in str(err.value)
    assert "-2" in str(err.value)


def test_a_bad_value_in_a_dict_names_the_json_path():
    with pytest.raises(ValueError, match=r"/obstacles/0/radius: expected a number > 0"):
        polyform.load({"obstacles": [{"centre": [0, 0], "radius": -2}]})


def test_an_unknown_key_names_its_path():
    with pytest.raises(ValueError, match=r"/law/k_f9"):
        polyform.load({"law": {"k_f9": 1.0}})


def test_a_missing_file_and_broken_json_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="cannot open file"):
        polyform.load(str(tmp_path / "absent.json"))
    broken = tmp_path / "broken.json"
    broken.write_text('{"sim": {"duration": }')
    with pytest.raises(ValueError, match="broken.json"):
        polyform.load(str(broken))


def test_a_dict_that_is_not_json_is_a_value_error_at_its_path():
    with pytest.raises(ValueError, match=r"/sim/duration: not JSON: nan"):
        polyform.load({"sim": {"duration": float("nan")}})
    with pytest.raises(ValueError, match=r"/obstacles/0: not JSON: a set"):
        polyform.load({"obstacles": [{1, 2}]})


def test_numpy_scalars_are_numbers():
    numpy = pytest.importorskip("numpy")
    e = polyform.load({"robots": {"count": numpy.int64(4)},
                       "sim": {"model": "point-mass", "duration": numpy.float64(5.5)}})
    assert e.to_dict()["robots"]["count"] == 4
    assert e.to_dict()["sim"]["duration"] == 5.5
    with pytest.raises(ValueError, match=r"/sim/duration: not JSON: inf"):
        polyform.load({"sim": {"duration": numpy.float64("inf")}})


def test_other_types_are_refused():
    with pytest.raises(TypeError, match="a file path or a dict"):
        polyform.load(42)


def test_a_bad_model_name_is_a_value_error():
    e = polyform.load({"sim": {"model": "point-mass"}})
    with pytest.raises(ValueError, match="model"):
        polyform.Simulation(e, model="rigid")


def test_an_unlimited_plan_on_the_robots_is_asked_for_by_name():
    with pytest.raises(ValueError, match="/plan/max_acceleration"):
        polyform.load({})
    points = polyform.load({"sim": {"model": "point-mass"}})
    with pytest.raises(ValueError, match="/plan/max_acceleration"):
        polyform.Simulation(points, model="bullet")
    by_name = polyform.load({"sim": {"model": "point-mass"}, "plan": {"max_acceleration": "unlimited"}})
    assert polyform.Simulation(by_name, model="bullet").model == "bullet"


def test_help_answers():
    import pydoc

    text = pydoc.render_doc(polyform.Simulation)
    for name in ("step", "positions", "velocities", "headings", "active", "sample", "set_goal", "fail", "GIL"):
        assert name in text, name
    assert "JSON path" in pydoc.render_doc(polyform.load)
    assert "metrics.json" in pydoc.render_doc(polyform.run)
