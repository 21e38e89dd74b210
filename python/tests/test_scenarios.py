"""Scenarios from files and from dicts: the Scenario object, ConfigError messages (file:line:key),
the YAML text of a dict, and the settings that Python may change."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest

import uavdyn
from conftest import NESC

# A flat-Earth scenario with an inline vehicle; line numbers of scenario_to_yaml's text below.
BALL = {
    "vehicle": {
        "name": "test ball",
        "mass_kg": 2.0,
        "inertia_kgm2": {"Ixx": 0.1, "Iyy": 0.2, "Izz": 0.25},
        "reference": {"area_m2": 0.5, "span_m": 2.0, "chord_m": 0.25},
        "aerodynamics": {"model": "constant", "C_D": 0.05},
    },
    "earth": {"model": "flat"},
    "gravity": {"model": "constant"},
    "atmosphere": {"model": "us1976"},
    "initial": {
        "position": {"north_m": 0.0, "east_m": 0.0, "down_m": -100.0},
        "velocity": {"ned_mps": np.array([10.0, 0.0, 0.0])},
    },
    "simulation": {"duration_s": 2.0, "integrator": "rk4", "step_s": 0.01},
}


def with_(d: dict, path: str, value) -> dict:
    """A deep copy of d with the dotted key set (or removed when value is ...)."""
    out = copy.deepcopy(d)
    *parents, last = path.split(".")
    node = out
    for p in parents:
        node = node[p]
    if value is ...:
        del node[last]
    else:
        node[last] = value
    return out


def line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


def test_load_scenario_takes_str_and_path_objects():
    a = uavdyn.load_scenario(str(NESC / "atmos_07_dropped_sphere_steady_wind.yaml"))
    b = uavdyn.load_scenario(NESC / "atmos_07_dropped_sphere_steady_wind.yaml")
    assert a.file == b.file == str(NESC / "atmos_07_dropped_sphere_steady_wind.yaml")
    assert a.vehicle.name == "NESC sphere"
    assert a.vehicle.file == str(NESC / "vehicles" / "sphere.yaml")
    assert a.vehicle.mass_kg == pytest.approx(14.5939029372, rel=1e-15)
    assert a.vehicle.I_Bo_B_kgm2.shape == (3, 3)
    assert a.earth_model == "ellipsoidal"
    assert (a.origin_lat_deg, a.origin_lon_deg, a.origin_h_m) == (0.0, 0.0, 9144.0)
    s = a.simulation
    assert (s.duration_s, s.integrator, s.step_s, s.rtol, s.atol) == (30.0, "dp45", 0.1, 1e-10, 1e-10)
    assert s.output_interval_s == pytest.approx(0.1) and s.stop_at_ground and s.ground_height_m == 0.0


def test_a_file_error_is_a_config_error_and_a_value_error_naming_file_line_and_key(tmp_path):
    text = uavdyn.scenario_to_yaml(with_(BALL, "simulation.step_s", -1))
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(uavdyn.ConfigError) as e:
        uavdyn.load_scenario(bad)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == f"{bad}:{line_of(text, 'step_s')}: simulation.step_s = -1: must be finite and > 0"
    with pytest.raises(ValueError, match=r"nope\.yaml: file not found$"):
        uavdyn.load_scenario(tmp_path / "nope.yaml")


def test_scenario_from_dict_gives_the_loader_s_messages_with_the_dict_s_name():
    text = uavdyn.scenario_to_yaml(with_(BALL, "simulation.duraton_s", 3))
    with pytest.raises(uavdyn.ConfigError) as e:
        uavdyn.scenario_from_dict(with_(BALL, "simulation.duraton_s", 3))
    assert str(e.value) == (f"<dict>:{line_of(text, 'duraton_s')}: unknown key 'duraton_s' in simulation "
                            "(did you mean 'duration_s'?)")
    with pytest.raises(uavdyn.ConfigError, match=r"^mission:\d+: vehicle\.mass_kg = -1\.5: must be finite and > 0$"):
        uavdyn.scenario_from_dict(with_(BALL, "vehicle.mass_kg", -1.5), name="mission")
    with pytest.raises(uavdyn.ConfigError, match=r"missing required key 'simulation\.duration_s'"):
        uavdyn.scenario_from_dict(with_(BALL, "simulation.duration_s", ...))
    with pytest.raises(uavdyn.ConfigError, match=r"simulation\.step_s = \.nan: must be finite"):
        uavdyn.scenario_from_dict(with_(BALL, "simulation.step_s", math.nan))
    with pytest.raises(uavdyn.ConfigError, match=r'expected a number, got the quoted string "10"'):
        uavdyn.scenario_from_dict(with_(BALL, "simulation.duration_s", "10"))
    with pytest.raises(uavdyn.ConfigError, match=r"initial\.velocity\.ned_mps: expected a list of 3 numbers"):
        uavdyn.scenario_from_dict(with_(BALL, "initial.velocity.ned_mps", [1.0, 2.0]))
    with pytest.raises(TypeError, match=r"simulation\.duration_s: cannot write a object"):
        uavdyn.scenario_from_dict(with_(BALL, "simulation.duration_s", object()))


def test_the_yaml_text_of_a_dict():
    text = uavdyn.scenario_to_yaml(BALL)
    assert "  ned_mps: [10.0, 0.0, 0.0]\n" in text  # a NumPy array as a flow list
    assert '  name: "test ball"\n' in text
    assert "  model: \"flat\"\n" in text
    assert uavdyn.scenario_to_yaml({"a": {"b": True, "c": 1e-10, "d": 3}}) == "a:\n  b: true\n  c: 1e-10\n  d: 3\n"


def test_a_dict_and_the_file_with_its_text_give_the_same_run(tmp_path):
    f = tmp_path / "ball.yaml"
    f.write_text(uavdyn.scenario_to_yaml(BALL))
    a = uavdyn.simulate(uavdyn.load_scenario(f))
    b = uavdyn.simulate(BALL)  # simulate() takes a dict too
    assert np.array_equal(a.data, b.data)
    assert b.reason == "completed"


def test_a_vehicle_file_is_relative_to_the_folder_of_the_name():
    d = with_(BALL, "vehicle", "vehicles/sphere.yaml")
    s = uavdyn.scenario_from_dict(d, name=NESC / "from_python.yaml")
    assert s.vehicle.name == "NESC sphere" and s.file == str(NESC / "from_python.yaml")
    with pytest.raises(uavdyn.ConfigError, match=r"^<dict>:1: vehicle = vehicles/sphere\.yaml: vehicle file"):
        uavdyn.scenario_from_dict(d)


def test_simulation_settings_are_changed_in_place_and_copies_are_independent():
    s = uavdyn.scenario_from_dict(BALL)
    t = copy.copy(s)
    t.simulation.duration_s = 0.5
    t.simulation.integrator = "dp45"
    assert s.simulation.duration_s == 2.0 and s.simulation.integrator == "rk4"
    assert (t.simulation.duration_s, t.simulation.integrator) == (0.5, "dp45")
    assert uavdyn.simulate(t)["time_s"][-1] == 0.5
    with pytest.raises(uavdyn.ConfigError, match="^integrator = rk5: must be one of rk4, dp45$"):
        t.simulation.integrator = "rk5"
    t.simulation.step_s = 0.0
    with pytest.raises(uavdyn.ConfigError, match=r"step_s = 0: must be finite and > 0"):
        t.simulation.validate()
    with pytest.raises(uavdyn.ConfigError, match=r"step_s = 0: must be finite and > 0"):
        uavdyn.simulate(t)
    with pytest.raises(AttributeError):
        s.file = "other.yaml"  # read-only


def test_state_and_column_names():
    s = uavdyn.scenario_from_dict(BALL)
    assert uavdyn.state_names(s)[:3] == ["north_m", "east_m", "down_m"]
    assert uavdyn.state_names(uavdyn.load_scenario(NESC / "atmos_01_dropped_sphere.yaml"))[:3] == [
        "x_ecef_m", "y_ecef_m", "z_ecef_m"]
    cols = uavdyn.log_column_names(s)
    assert cols[:4] == ["time_s", "lat_deg", "lon_deg", "h_m"] and "wind_down_mps" in cols
    assert Path(uavdyn.__file__).parent.name == "uavdyn"
