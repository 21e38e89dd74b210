"""simulate(): the arrays and their names, the buffer handed over without a copy, controls, and
agreement with `uavdyn sim` on the NESC examples (same code, CSV numbers written in their shortest
round-trip form: equal bit for bit)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uavdyn
from conftest import NESC, run_cli

CASES = ["atmos_01_dropped_sphere.yaml", "atmos_03_tumbling_brick_damping.yaml",
         "atmos_08_dropped_sphere_wind_shear.yaml", "atmos_10_northward_cannonball.yaml",
         "atmos_13p1_f16_altitude_change.yaml"]  # the F-16 with its DAVE-ML law (key controller)


@pytest.mark.parametrize("case", CASES)
def test_simulate_equals_the_cli_csv(cli, tmp_path, case):
    out = tmp_path / "out.csv"
    r = run_cli(cli, "sim", str(NESC / case), "-o", str(out), "-q")
    assert r.returncode == 0, r.stderr
    from_cli = uavdyn.read_csv_log(out)
    res = uavdyn.simulate(NESC / case)
    assert res.column_names == from_cli.column_names
    assert res.data.shape == from_cli.data.shape
    assert np.array_equal(res.data, from_cli.data)
    assert (res.reason, res.message) == (from_cli.reason, from_cli.message)
    assert res.t_end_s == from_cli.t_end_s
    assert from_cli.steps is None and res.steps > 0


def test_arrays_names_and_dtypes():
    sc = uavdyn.load_scenario(NESC / "atmos_07_dropped_sphere_steady_wind.yaml")
    res = uavdyn.simulate(sc)
    assert list(res.column_names) == uavdyn.log_column_names(sc)
    assert list(res) == list(res.column_names) and len(res) == len(res.column_names)
    assert res.samples == 301 and res.data.shape == (301, len(res.column_names))
    for name, col in res.columns.items():
        assert col.shape == (301,) and col.dtype == np.float64, name
    assert res["time_s"][0] == 0.0 and res["time_s"][-1] == 30.0
    assert np.all(np.diff(res["h_m"]) < 0.0)  # falling
    assert res.ok and res.reason == "completed" and res.message == "reached the end time t = 30 s"
    with pytest.raises(KeyError, match="no column 'altitude'"):
        res["altitude"]
    with pytest.raises(ValueError):
        res["h_m"][0] = 1.0  # read-only


def test_the_log_is_one_buffer_handed_to_numpy_without_a_copy():
    res = uavdyn.simulate(NESC / "atmos_01_dropped_sphere.yaml")
    assert not res.data.flags.owndata  # owned by the C++ vector, through a capsule
    assert res.data.base is not None
    col = res["h_m"]
    assert np.shares_memory(col, res.data)
    assert col.strides == (8 * len(res.column_names),)  # a column view, not a copy


def test_constant_controls_and_a_control_function():
    d = uavdyn.load_scenario(NESC / "atmos_01_dropped_sphere.yaml")
    d.simulation.duration_s = 1.0
    held = uavdyn.simulate(d, controls=uavdyn.Controls(elevator_rad=math.radians(2.0), throttle=0.25))
    assert np.allclose(held["elevator_deg"], 2.0, rtol=1e-15) and np.all(held["throttle"] == 0.25)
    calls = []

    def schedule(t_s: float) -> uavdyn.Controls:
        calls.append(t_s)
        return uavdyn.Controls(throttle=0.0 if t_s < 0.5 else 1.0)

    varied = uavdyn.simulate(d, controls=schedule)
    assert len(calls) > 1 and min(calls) == 0.0
    assert varied["throttle"][0] == 0.0 and varied["throttle"][-1] == 1.0
    with pytest.raises(TypeError, match="must return a uavdyn.Controls"):
        uavdyn.simulate(d, controls=lambda t: 0.5)
    with pytest.raises(ZeroDivisionError):
        uavdyn.simulate(d, controls=lambda t: 1 / 0)
    with pytest.raises(TypeError, match="controls must be None"):
        uavdyn.simulate(d, controls=3)


def test_a_scenario_with_a_controller_refuses_other_controls():
    f16 = uavdyn.load_scenario(NESC / "atmos_13p1_f16_altitude_change.yaml")
    with pytest.raises(uavdyn.ConfigError, match="an autopilot, sensors or a controller"):
        uavdyn.simulate(f16, controls=uavdyn.Controls(throttle=0.5))


def test_a_numerical_stop_is_a_result_not_an_exception():
    sc = uavdyn.load_scenario(NESC / "atmos_01_dropped_sphere.yaml")
    sc.simulation.duration_s = 100.0  # the dragless sphere reaches the ground at about 43 s
    res = uavdyn.simulate(sc)
    assert res.reason == "ground" and res.ok
    assert "reached the ground" in res.message
    assert res.t_end_s == res["time_s"][-1] < 100.0
    assert abs(res["h_m"][-1]) < 1e-6


def test_read_csv_log_errors(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,h_m\n0,1\n")
    with pytest.raises(ValueError, match="no '# status: REASON: MESSAGE' line"):
        uavdyn.read_csv_log(bad)
    bad.write_text("time_s,h_m\n0,1,2\n# status: completed: ok\n")
    with pytest.raises(ValueError, match="3 values, the header names 2 columns"):
        uavdyn.read_csv_log(bad)
    with pytest.raises(FileNotFoundError):
        uavdyn.read_csv_log(tmp_path / "missing.csv")
