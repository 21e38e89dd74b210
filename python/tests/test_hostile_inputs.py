"""Hostile input through every Python function that takes numbers (issue 13, class 3, "wrong
results reported as good"): None, NaN, +-inf, booleans and strings, wrong shapes, a zero or scaled
quaternion, a non-orthogonal or improper DCM, out-of-range geodetic positions, bad controls, steps,
states and times. Each must raise (TypeError for a wrong type, ValueError, mostly ConfigError, for a
wrong value) with a message that names the argument, the value and the rule; none may return numbers
or the identity. The rules are the CLI's and the scenario reader's (their tests: tests/cli/*.sh),
so that the same input fails the same way in both."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uavdyn
from test_scenarios import BALL, with_

NAN, INF = math.nan, math.inf
Q_UNIT = [1.0, 0.0, 0.0, 0.0]
R_UNIT = np.eye(3)


def raises(exc, pattern):
    return pytest.raises(exc, match=pattern)


# ---- type errors: None, booleans, strings, objects never become numbers ------------------------

NOT_NUMBERS = [None, "1.5", True, [1.0, None], 1 + 2j, object()]


@pytest.mark.parametrize("bad", NOT_NUMBERS, ids=repr)
@pytest.mark.parametrize("call, name", [
    (lambda v: uavdyn.geodetic_to_ecef(v, 0.0, 0.0), "lat_deg"),
    (lambda v: uavdyn.geodetic_to_ecef(0.0, v, 0.0), "lon_deg"),
    (lambda v: uavdyn.geodetic_to_ecef(0.0, 0.0, v), "h_m"),
    (lambda v: uavdyn.euler_to_quaternion(v, 0.0, 0.0), "roll_rad"),
    (lambda v: uavdyn.euler_to_dcm(0.0, v, 0.0), "pitch_rad"),
    (lambda v: uavdyn.euler_to_dcm(0.0, 0.0, v), "yaw_rad"),
    (lambda v: uavdyn.geodetic_to_ned(v, 0.0, 0.0, origin_lat_deg=0.0, origin_lon_deg=0.0, origin_h_m=0.0),
     "lat_deg"),
    (lambda v: uavdyn.geodetic_to_ned(0.0, 0.0, 0.0, origin_lat_deg=v, origin_lon_deg=0.0, origin_h_m=0.0),
     "origin_lat_deg"),
    (lambda v: uavdyn.ned_to_geodetic([0.0, 0.0, 0.0], origin_lat_deg=0.0, origin_lon_deg=v, origin_h_m=0.0),
     "origin_lon_deg"),
    (lambda v: uavdyn.ned_to_geodetic([0.0, 0.0, 0.0], origin_lat_deg=0.0, origin_lon_deg=0.0, origin_h_m=v),
     "origin_h_m"),
    (lambda v: uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], yaw_rad=v), "yaw_rad"),
])
def test_a_value_that_is_not_a_number_is_a_type_error_naming_the_argument(call, name, bad):
    with raises(TypeError, name):
        call(bad)


@pytest.mark.parametrize("call, name", [
    (lambda: uavdyn.quaternion_to_dcm(None), "q_NB"),
    (lambda: uavdyn.quaternion_to_euler([1.0, 0.0, None, 0.0]), "q_NB"),
    (lambda: uavdyn.dcm_to_quaternion(None), "R_NB"),
    (lambda: uavdyn.dcm_to_euler([[1, 0, 0], [0, 1, 0], [0, 0, "1"]]), "R_NB"),
    (lambda: uavdyn.ecef_to_geodetic(None), "p_EoP_E_m"),
    (lambda: uavdyn.ecef_to_geodetic([6378137.0, None, 0.0]), "p_EoP_E_m"),
    (lambda: uavdyn.ned_to_geodetic(None, origin_lat_deg=0.0, origin_lon_deg=0.0, origin_h_m=0.0), "p_NoP_N_m"),
    (lambda: uavdyn.wind_triangle(None, [0.0, 0.0, 0.0], yaw_rad=0.0), "v_NB_N_mps"),
    (lambda: uavdyn.wind_triangle([10.0, 0.0, 0.0], [None, 0.0, 0.0], yaw_rad=0.0), "v_NA_N_mps"),
    (lambda: uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], q_NB=[1.0, None, 0.0, 0.0]), "q_NB"),
    (lambda: uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], R_NB=[[None] * 3] * 3), "R_NB"),
])
def test_none_inside_an_array_is_a_type_error_not_nan(call, name):
    with raises(TypeError, name):
        call()


def test_a_ragged_array_is_a_value_error_naming_the_argument():
    with raises(ValueError, "q_NB must be a rectangular array"):
        uavdyn.quaternion_to_dcm([[1.0, 0.0, 0.0, 0.0], [1.0, 0.0]])


# ---- rotations ----------------------------------------------------------------------------------

@pytest.mark.parametrize("q, rule", [
    ([0.0, 0.0, 0.0, 0.0], r"must be a unit quaternion, \| \|q\| - 1 \| <= 1e-06 \(norm 0\)"),
    ([2.0, 0.0, 0.0, 0.0], r"must be a unit quaternion.*\(norm 2\)"),
    ([1.0, 1.0, 1.0, 1.0], r"must be a unit quaternion.*\(norm 2\)"),
    ([0.5, 0.0, 0.0, 0.0], r"must be a unit quaternion.*\(norm 0\.5\)"),
    ([1e-300, 0.0, 0.0, 0.0], "must be a unit quaternion"),
    ([NAN, 0.0, 0.0, 0.0], "must be finite"),
    ([INF, 0.0, 0.0, 0.0], "must be finite"),
    ([1.0, 0.0, -INF, 0.0], "must be finite"),
])
@pytest.mark.parametrize("convert", [uavdyn.quaternion_to_dcm, uavdyn.quaternion_to_euler,
                                     lambda q: uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], q_NB=q)],
                         ids=["quaternion_to_dcm", "quaternion_to_euler", "wind_triangle"])
def test_a_zero_non_unit_or_non_finite_quaternion_is_rejected(convert, q, rule):
    with raises(uavdyn.ConfigError, r"^q_NB = \[.*\]: " + rule):
        convert(q)


def test_the_quaternion_message_names_the_row_and_the_value():
    q = np.array([Q_UNIT, Q_UNIT, [0.0, 0.0, 0.0, 0.0]])
    with raises(uavdyn.ConfigError, r"^q_NB\[2\] = \[0, 0, 0, 0\]: must be a unit quaternion, "
                                    r"\| \|q\| - 1 \| <= 1e-06 \(norm 0\)$"):
        uavdyn.quaternion_to_dcm(q)
    assert issubclass(uavdyn.ConfigError, ValueError)


def test_a_quaternion_within_the_tolerance_is_normalized():
    q = uavdyn.euler_to_quaternion(0.1, 0.2, 0.3)
    near = q * (1.0 + 5e-7)
    assert np.allclose(uavdyn.quaternion_to_dcm(near), uavdyn.quaternion_to_dcm(q), rtol=0, atol=1e-15)
    assert np.allclose(uavdyn.quaternion_to_euler(near), uavdyn.quaternion_to_euler(q), rtol=0, atol=1e-15)


@pytest.mark.parametrize("R, rule", [
    (np.zeros((3, 3)), r"must be orthonormal, \|R\^T R - I\| <= 1e-06 \(largest deviation 1\)"),
    (2.0 * np.eye(3), r"must be orthonormal.*\(largest deviation 3\)"),
    (np.ones((3, 3)), "must be orthonormal"),
    (np.eye(3) + 1e-3, "must be orthonormal"),
    (np.diag([1.0, 1.0, -1.0]), r"must be a proper rotation, det = \+1 \(det -1: a reflection\)"),
    (-np.eye(3), r"must be a proper rotation.*\(det -1"),
    (np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]), "must be a proper rotation"),
    (np.full((3, 3), NAN), "must be finite"),
    (np.where(np.eye(3) == 1, INF, 0.0), "must be finite"),
])
@pytest.mark.parametrize("convert", [uavdyn.dcm_to_quaternion, uavdyn.dcm_to_euler,
                                     lambda R: uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], R_NB=R)],
                         ids=["dcm_to_quaternion", "dcm_to_euler", "wind_triangle"])
def test_a_non_orthogonal_improper_or_non_finite_dcm_is_rejected(convert, R, rule):
    with raises(uavdyn.ConfigError, r"^R_NB = \[\[.*\]\]: " + rule):
        convert(R)


def test_a_dcm_within_the_tolerance_is_accepted():
    R = uavdyn.euler_to_dcm(0.1, 0.2, 0.3)
    assert np.allclose(uavdyn.dcm_to_quaternion(R + 1e-8), uavdyn.dcm_to_quaternion(R), atol=1e-7)


@pytest.mark.parametrize("angles, name, rule", [
    ((NAN, 0.0, 0.0), "roll_rad", "must be finite"),
    ((0.0, 0.0, INF), "yaw_rad", "must be finite"),
    ((-INF, 0.0, 0.0), "roll_rad", "must be finite"),
    ((0.0, NAN, 0.0), "pitch_rad", r"must be finite and in \[-pi/2, pi/2\]"),
    ((0.0, 2.0, 0.0), "pitch_rad", r"must be finite and in \[-pi/2, pi/2\]"),
    ((0.0, -30.0, 0.0), "pitch_rad", r"must be finite and in \[-pi/2, pi/2\]"),  # degrees given as rad
])
@pytest.mark.parametrize("convert", [uavdyn.euler_to_quaternion, uavdyn.euler_to_dcm,
                                     lambda r, p, y: uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0],
                                                                          roll_rad=r, pitch_rad=p, yaw_rad=y)],
                         ids=["euler_to_quaternion", "euler_to_dcm", "wind_triangle"])
def test_non_finite_euler_angles_and_a_pitch_beyond_90_deg_are_rejected(convert, angles, name, rule):
    with raises(uavdyn.ConfigError, f"^{name} = .*: {rule}"):
        convert(*angles)


def test_a_pitch_of_exactly_90_deg_is_good():
    assert uavdyn.euler_to_dcm(0.0, math.pi / 2, 0.0).shape == (3, 3)
    assert uavdyn.euler_to_quaternion(0.0, -math.pi / 2, 0.0).shape == (4,)


def test_wrong_shapes_are_value_errors():
    with raises(ValueError, r"q_NB must have shape \(\.\.\., 4\)"):
        uavdyn.quaternion_to_dcm([1.0, 0.0, 0.0])
    with raises(ValueError, r"R_NB must have shape \(\.\.\., 3, 3\)"):
        uavdyn.dcm_to_euler(np.eye(2))
    with raises(ValueError, r"p_EoP_E_m must have shape"):
        uavdyn.ecef_to_geodetic([1.0, 2.0])
    with raises(ValueError, "cannot be broadcast"):
        uavdyn.euler_to_dcm([0.0, 0.1], [0.0, 0.1, 0.2], 0.0)
    with raises(ValueError, r"R_NB must have shape"):
        uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], R_NB=np.eye(4))


# ---- geodetic, ECEF, NED: the CLI's ranges ----------------------------------------------------

@pytest.mark.parametrize("lat, lon, h, name, rule", [
    (NAN, 0.0, 0.0, "lat_deg", "must be finite"),
    (INF, 0.0, 0.0, "lat_deg", "must be finite"),
    (95.0, 0.0, 0.0, "lat_deg", r"must be in \[-90, 90\]"),
    (-90.5, 0.0, 0.0, "lat_deg", r"must be in \[-90, 90\]"),
    (0.0, NAN, 0.0, "lon_deg", "must be finite"),
    (0.0, -INF, 0.0, "lon_deg", "must be finite"),
    (0.0, 600.0, 0.0, "lon_deg", r"must be in \[-540, 540\]"),
    (0.0, 0.0, NAN, "h_m", "must be finite"),
    (0.0, 0.0, INF, "h_m", "must be finite"),
    (0.0, 0.0, -20000.0, "h_m", r"must be in \[-10000, 1000000\] m"),
    (0.0, 0.0, 2e6, "h_m", r"must be in \[-10000, 1000000\] m"),
])
def test_geodetic_positions_follow_the_cli_ranges(lat, lon, h, name, rule):
    with raises(uavdyn.ConfigError, f"^{name} = .*: {rule}"):
        uavdyn.geodetic_to_ecef(lat, lon, h)
    with raises(uavdyn.ConfigError, f"^{name} = .*: {rule}"):
        uavdyn.geodetic_to_ned(lat, lon, h, origin_lat_deg=0.0, origin_lon_deg=0.0, origin_h_m=0.0)
    with raises(uavdyn.ConfigError, f"^origin_{name} = .*"):
        uavdyn.geodetic_to_ned(0.0, 0.0, 0.0, origin_lat_deg=lat, origin_lon_deg=lon, origin_h_m=h)
    with raises(uavdyn.ConfigError, f"^origin_{name} = .*"):
        uavdyn.ned_to_geodetic([0.0, 0.0, 0.0], origin_lat_deg=lat, origin_lon_deg=lon, origin_h_m=h)


def test_the_ends_of_the_geodetic_ranges_are_good():
    p = uavdyn.geodetic_to_ecef([-90.0, 90.0, 0.0], [-540.0, 540.0, 0.0], [-10000.0, 1e6, 0.0])
    assert np.isfinite(p).all()


def test_a_bad_row_is_named_by_its_index():
    with raises(uavdyn.ConfigError, r"^h_m\[1\] = nan: must be finite$"):
        uavdyn.geodetic_to_ecef([0.0, 0.0], [0.0, 0.0], [0.0, NAN])


@pytest.mark.parametrize("p, rule", [
    ([NAN, 0.0, 0.0], r"^p_EoP_E_m = \[nan, 0, 0\]: must be finite$"),
    ([6378137.0, INF, 0.0], "must be finite"),
    ([0.0, 0.0, 0.0], r"^p_EoP_E_m = \[0, 0, 0\]: the result h_m = -6356752.* must be in \[-10000, 1000000\] m"),
    ([1e9, 0.0, 0.0], r"the result h_m = .* must be in \[-10000, 1000000\] m"),
])
def test_ecef_positions_must_be_finite_and_give_a_height_in_range(p, rule):
    with raises(uavdyn.ConfigError, rule):
        uavdyn.ecef_to_geodetic(p)


@pytest.mark.parametrize("p, rule", [
    ([NAN, 0.0, 0.0], r"^p_NoP_N_m = \[nan, 0, 0\]: must be finite$"),
    ([0.0, 0.0, -INF], "must be finite"),
    ([0.0, 0.0, -2e6], r"^p_NoP_N_m = .*: the result h_m = .* must be in \[-10000, 1000000\] m"),
])
def test_ned_positions_must_be_finite_and_give_a_height_in_range(p, rule):
    with raises(uavdyn.ConfigError, rule):
        uavdyn.ned_to_geodetic(p, origin_lat_deg=0.0, origin_lon_deg=0.0, origin_h_m=0.0)


@pytest.mark.parametrize("v_g, v_w, name", [
    ([NAN, 0.0, 0.0], [0.0, 0.0, 0.0], "v_NB_N_mps"),
    ([10.0, 0.0, 0.0], [0.0, INF, 0.0], "v_NA_N_mps"),
])
def test_wind_triangle_velocities_must_be_finite(v_g, v_w, name):
    with raises(uavdyn.ConfigError, rf"^{name} = \[.*\]: must be finite$"):
        uavdyn.wind_triangle(v_g, v_w, R_NB=R_UNIT)


def test_the_low_level_module_checks_values_too():
    # uavdyn._uavdyn is reachable: its functions apply the same rules as the package's.
    with raises(uavdyn.ConfigError, "must be a unit quaternion"):
        uavdyn._uavdyn.quaternion_to_dcm(np.zeros((1, 4)))
    with raises(uavdyn.ConfigError, "must be orthonormal"):
        uavdyn._uavdyn.wind_triangle(np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 3, 3)))
    with raises(uavdyn.ConfigError, "lat_deg = nan: must be finite"):
        uavdyn._uavdyn.geodetic_to_ecef(np.array([NAN]), np.zeros(1), np.zeros(1))


# ---- Controls and EulerAngles -------------------------------------------------------------------

@pytest.mark.parametrize("kw, rule", [
    ({"throttle": NAN}, r"^Controls\.throttle = nan: must be finite and in \[0, 1\]$"),
    ({"throttle": 2.0}, r"^Controls\.throttle = 2: must be finite and in \[0, 1\]$"),
    ({"throttle": -1.0}, r"^Controls\.throttle = -1: must be finite and in \[0, 1\]$"),
    ({"throttle": INF}, r"^Controls\.throttle = inf"),
    ({"elevator_rad": NAN}, r"^Controls\.elevator_rad = nan: must be finite$"),
    ({"aileron_rad": INF}, r"^Controls\.aileron_rad = inf: must be finite$"),
    ({"rudder_rad": -INF}, r"^Controls\.rudder_rad = -inf: must be finite$"),
    ({"flaps_rad": NAN}, r"^Controls\.flaps_rad = nan: must be finite$"),
])
def test_controls_reject_bad_commands_on_construction_and_on_assignment(kw, rule):
    with raises(uavdyn.ConfigError, rule):
        uavdyn.Controls(**kw)
    u = uavdyn.Controls(throttle=0.5)
    (key, value), = kw.items()
    with raises(uavdyn.ConfigError, rule):
        setattr(u, key, value)
    assert u == uavdyn.Controls(throttle=0.5)  # unchanged


def test_controls_take_no_none():
    with pytest.raises(TypeError):
        uavdyn.Controls(throttle=None)
    u = uavdyn.Controls()
    with pytest.raises(TypeError):
        u.elevator_rad = None


@pytest.mark.parametrize("kw, rule", [
    ({"roll_rad": NAN}, r"^EulerAngles\.roll_rad = nan: must be finite$"),
    ({"yaw_rad": INF}, r"^EulerAngles\.yaw_rad = inf: must be finite$"),
    ({"pitch_rad": 2.0}, r"^EulerAngles\.pitch_rad = 2: must be finite and in \[-pi/2, pi/2\]"),
    ({"pitch_rad": NAN}, r"^EulerAngles\.pitch_rad = nan: must be finite and in \[-pi/2, pi/2\]"),
])
def test_euler_angles_reject_bad_values(kw, rule):
    with raises(uavdyn.ConfigError, rule):
        uavdyn.EulerAngles(**kw)
    e = uavdyn.EulerAngles()
    (key, value), = kw.items()
    with raises(uavdyn.ConfigError, rule):
        setattr(e, key, value)
    assert (e.roll_rad, e.pitch_rad, e.yaw_rad) == (0.0, 0.0, 0.0)


# ---- the Stepper ---------------------------------------------------------------------------------

@pytest.fixture()
def stepper() -> uavdyn.Stepper:
    return uavdyn.Stepper(BALL, step_s=0.01)


@pytest.mark.parametrize("step_s, rule", [
    (NAN, r"^stepper\.step_s = nan: must be finite and > 0$"),
    (0.0, r"^stepper\.step_s = 0: must be finite and > 0$"),
    (-0.01, r"^stepper\.step_s = -0\.01: must be finite and > 0$"),
    (INF, r"^stepper\.step_s = inf: must be finite and > 0$"),
    (1e-9, r"^stepper\.step_s = 1e-09: must be in \[1e-06, 10\] s$"),
    (1e6, r"^stepper\.step_s = 1000000: must be in \[1e-06, 10\] s$"),
])
def test_the_stepper_rejects_bad_and_absurd_steps(step_s, rule):
    with raises(uavdyn.ConfigError, rule):
        uavdyn.Stepper(BALL, step_s=step_s)
    sc = uavdyn.scenario_from_dict(BALL)
    sc.simulation.step_s = step_s  # the scenario's step goes through the same rule
    with raises(uavdyn.ConfigError, rule):
        uavdyn.Stepper(sc)


@pytest.mark.parametrize("step_s", [None, "0.01", True])
def test_the_stepper_step_must_be_a_number(step_s):
    if step_s is None:
        assert uavdyn.Stepper(BALL, step_s=step_s).step_s == 0.01  # None: the scenario's step
    else:
        with raises(TypeError, "step_s must be a real number"):
            uavdyn.Stepper(BALL, step_s=step_s)


def test_the_stepper_rejects_a_nan_throttle(stepper):
    # The example: a NaN throttle through the step API never reaches a step.
    with raises(uavdyn.ConfigError, r"throttle = nan: must be finite and in \[0, 1\]"):
        stepper.set_controls(uavdyn.Controls(throttle=NAN))
    with raises(uavdyn.ConfigError, r"throttle = 2"):
        stepper.controls = uavdyn.Controls(throttle=2.0)
    with pytest.raises(TypeError):
        stepper.set_controls(None)
    assert stepper.controls == uavdyn.Controls()
    assert stepper.step() and np.isfinite(stepper.state).all()


def test_a_surface_command_beyond_the_actuator_limit_is_saturated(root):
    # The aerosonde of the bundled scenario limits its elevator to +-45 deg or less; a command of
    # 3 rad (172 deg) is accepted and saturated, as the scenario's own commands are.
    sim = uavdyn.Stepper(root / "examples" / "aerosonde" / "doublet_in_turbulence.yaml")
    u = sim.controls
    u.elevator_rad = 3.0
    sim.set_controls(u)
    sim.step()
    effective = sim.flight_condition.deflections.elevator_rad
    assert math.isfinite(effective) and abs(effective) < 3.0 and sim.controls.elevator_rad == 3.0


@pytest.mark.parametrize("entry, value, rule", [
    (4, NAN, r"^stepper: state\[4\] \(v_mps\) = nan: must be finite$"),
    (0, INF, r"^stepper: state\[0\] \(north_m\) = inf: must be finite$"),
    (12, -INF, r"^stepper: state\[12\] \(r_radps\) = -inf: must be finite$"),
])
def test_a_reset_state_must_be_finite_and_names_the_entry(stepper, entry, value, rule):
    x = stepper.initial_state
    x[entry] = value
    with raises(uavdyn.ConfigError, rule):
        stepper.reset(x)


@pytest.mark.parametrize("q, rule", [
    ([0.0, 0.0, 0.0, 0.0], r"^stepper: state\[6\.\.9\] \(qw, qx, qy, qz\) = \[0, 0, 0, 0\]: must be a unit "
                           r"quaternion, \| \|q\| - 1 \| <= 1e-06 \(norm 0\)$"),
    ([2.0, 0.0, 0.0, 0.0], r"must be a unit quaternion.*\(norm 2\)"),
])
def test_a_reset_state_needs_a_unit_quaternion(stepper, q, rule):
    x = stepper.initial_state
    x[6:10] = q
    with raises(uavdyn.ConfigError, rule):
        stepper.reset(x)


def test_a_reset_with_none_or_a_bad_time_is_rejected_and_keeps_the_run(stepper):
    stepper.step(3)
    t, x = stepper.t_s, stepper.state
    bad = stepper.initial_state.tolist()
    bad[1] = None
    with raises(TypeError, "state must be numeric"):
        stepper.reset(bad)
    with raises(uavdyn.ConfigError, r"^stepper: t0_s = nan: must be finite"):
        stepper.reset(t_s=NAN)
    with raises(uavdyn.ConfigError, r"^stepper: t0_s = inf: must be finite"):
        stepper.reset(t_s=INF)
    with raises(uavdyn.ConfigError, r"^stepper: t0_s = 1e\+20: must be finite and in \[-1000000000, 1000000000\] s$"):
        stepper.reset(t_s=1e20)
    with raises(TypeError, "t_s must be a real number"):
        stepper.reset(t_s=None)
    with raises(ValueError, r"state must have shape \(N,\)"):
        stepper.reset(np.zeros((13, 1)))
    assert stepper.t_s == t and np.array_equal(stepper.state, x) and stepper.steps == 3


def test_step_counts_must_be_sane(stepper):
    with raises(ValueError, "n = 0: must be >= 1"):
        stepper.step(0)
    with raises(ValueError, "n = -5: must be >= 1"):
        stepper.step(-5)
    with raises(ValueError, r"n = 10000000000: must be <= 1000000000"):
        stepper.step(10**10)
    with pytest.raises(TypeError):
        stepper.step(2.5)
    with pytest.raises(TypeError):
        stepper.step(None)
    assert stepper.steps == 0


def test_a_start_outside_the_atmosphere_is_flagged_not_reported_as_good():
    high = with_(BALL, "initial.position", {"north_m": 0.0, "east_m": 0.0, "down_m": -200_000.0})
    sim = uavdyn.Stepper(high)
    assert sim.stopped and sim.reason == "atmosphere_range"
    assert "outside the atmosphere model's valid range" in sim.message
    assert not sim.step() and sim.steps == 0


# ---- simulate, Model, trim, linearize ----------------------------------------------------------

def test_simulate_rejects_bad_constant_and_scheduled_controls():
    with raises(uavdyn.ConfigError, r"throttle = nan: must be finite and in \[0, 1\]"):
        uavdyn.simulate(BALL, controls=uavdyn.Controls(throttle=NAN))
    with pytest.raises(TypeError):
        uavdyn.simulate(BALL, controls=0.5)
    with pytest.raises(TypeError):
        uavdyn.simulate(BALL, controls=lambda t: None)


@pytest.mark.parametrize("kw, exc, pattern", [
    ({"airspeed_mps": None}, TypeError, "airspeed_mps must be a real number"),
    ({"airspeed_mps": "25"}, TypeError, "airspeed_mps must be a real number"),
    ({"airspeed_mps": NAN}, uavdyn.ConfigError, "airspeed_mps = nan"),
    ({"airspeed_mps": INF}, uavdyn.ConfigError, "airspeed_mps = inf"),
    ({"airspeed_mps": -5.0}, uavdyn.ConfigError, "airspeed_mps = -5: must be > 0"),
    ({"gamma_deg": NAN}, uavdyn.ConfigError, "gamma_rad = nan: must be finite"),
    ({"gamma_deg": None}, TypeError, "gamma_deg must be a real number"),
    ({"radius_m": NAN}, uavdyn.ConfigError, "radius_m = nan"),
    ({"radius_m": 0.0}, uavdyn.ConfigError, "radius_m = 0"),
    ({"h_m": INF}, uavdyn.ConfigError, "h_m and yaw_rad must be finite"),
    ({"h_m": True}, TypeError, "h_m must be a real number"),
    ({"yaw_deg": NAN}, uavdyn.ConfigError, "h_m and yaw_rad must be finite"),
    ({"fix": {"throttle": None}}, TypeError, r"fix\['throttle'\] must be a real number"),
    ({"fix": {"throttle": NAN}, "free": ["gamma_deg"]}, uavdyn.ConfigError, "throttle = nan: must be finite"),
    ({"fix": [("throttle", 0.5)]}, TypeError, "fix must be a dict"),
    ({"free": {"gamma_deg": NAN}, "fix": {"throttle": 0.5}}, uavdyn.ConfigError, "gamma_rad = nan: must be finite"),
    ({"free": {"gamma_deg": "1"}, "fix": {"throttle": 0.5}}, TypeError, r"free\['gamma_deg'\] must be a real number"),
    ({"tolerance": NAN}, uavdyn.ConfigError, "tolerance = nan: must be finite and > 0"),
    ({"tolerance": 0.0}, uavdyn.ConfigError, "tolerance = 0: must be finite and > 0"),
    ({"tolerance": 1e6}, uavdyn.ConfigError, r"tolerance = 1000000: must be <= 1"),
    ({"max_iterations": 0}, uavdyn.ConfigError, r"max_iterations = 0: must be in \[1, 1000000\]"),
    ({"max_iterations": 10**12}, uavdyn.ConfigError, r"max_iterations = 1000000000000: must be in \[1, 1000000\]"),
    ({"max_iterations": 2.5}, ValueError, "max_iterations = 2.5: must be a whole number"),
    ({"max_iterations": NAN}, ValueError, "max_iterations = nan: must be a whole number"),
    ({"max_iterations": None}, TypeError, "max_iterations must be an integer"),
    ({"hold": None}, TypeError, "hold must be"),
])
def test_trim_keyword_arguments_are_checked(model, kw, exc, pattern):
    with raises(exc, pattern):
        uavdyn.trim(model, **kw)


@pytest.mark.parametrize("kw, pattern", [
    ({"density_kgpm3": NAN}, "density_kgpm3 = nan"),
    ({"density_kgpm3": 0.0}, "density_kgpm3 = 0"),
    ({"gravity_mps2": INF}, "gravity_mps2 = inf"),
    ({"wind_ned_mps": [0.0, NAN, 0.0]}, r"wind_ned_mps\[1\] = nan: must be finite"),
    ({"wind_ned_mps": [1.0, 2.0]}, "wind_ned_mps: must be 3 numbers"),
    ({"lat_deg": 95.0}, "lat_deg"),
    ({"lat_deg": NAN}, "lat_deg"),
    ({"lon_deg": INF}, "lon_deg = inf: must be finite"),
])
def test_model_options_are_checked(kw, pattern):
    with raises(uavdyn.ConfigError, pattern):
        uavdyn.Model.from_airframe("aerosonde", **kw)


def test_model_calc_derivative_checks_state_controls_and_time(model, trimmed):
    x, u = trimmed.state, trimmed.controls
    assert np.isfinite(model.calc_derivative(x, u)).all()
    bad = x.copy()
    bad[3] = NAN
    with raises(uavdyn.ConfigError, r"^state\[3\] \(u_mps\) = nan: must be finite$"):
        model.calc_derivative(bad, u)
    bad = x.copy()
    bad[6:10] = 0.0
    with raises(uavdyn.ConfigError, r"^state\[6\.\.9\] \(qw, qx, qy, qz\) = \[0, 0, 0, 0\]: must be a unit quaternion"):
        model.calc_derivative(bad, u)
    with raises(uavdyn.ConfigError, "t_s = nan: must be finite"):
        model.calc_derivative(x, u, t_s=NAN)
    with raises(uavdyn.ConfigError, "the state has 12 entries, the model needs 16"):
        model.calc_derivative(x[:12], u)


def test_linearize_checks_state_and_controls(model, trimmed):
    x, u = trimmed.state, trimmed.controls
    bad = x.copy()
    bad[6:10] *= 3.0
    with raises(uavdyn.ConfigError, r"must be a unit quaternion.*\(norm 3[.0-9]*\)"):
        uavdyn.linearize(model, bad, u)
    bad = x.tolist()
    bad[0] = None
    with raises(TypeError, "state must be numeric"):
        uavdyn.linearize(model, bad, u)
    with raises(TypeError, "controls must be a uavdyn.Controls"):
        uavdyn.linearize(model, x, 0.5)
    with raises(uavdyn.ConfigError, r"^state\[10\] \(p_radps\) = inf: must be finite$"):
        uavdyn.linearize(model, np.where(np.arange(x.size) == 10, INF, x), u)


# ---- scenario_from_dict: the loader's rules, one message per bad value ------------------------

@pytest.mark.parametrize("key, value, pattern", [
    ("simulation.step_s", NAN, r"simulation\.step_s = \.nan"),
    ("simulation.step_s", INF, r"simulation\.step_s = \.inf"),
    ("simulation.step_s", None, r"simulation\.step_s"),
    ("simulation.step_s", True, r"simulation\.step_s"),
    ("simulation.duration_s", -1.0, r"simulation\.duration_s = -1"),
    ("initial.position", {"lat_deg": 95.0, "lon_deg": 0.0, "h_m": 100.0}, "lat_deg"),
    ("initial.velocity", {"ned_mps": [10.0, NAN, 0.0]}, "ned_mps"),
    ("initial.velocity", {"ned_mps": [10.0, None, 0.0]}, "ned_mps"),
    ("vehicle.mass_kg", -INF, "mass_kg"),
])
def test_scenario_dict_values_are_checked_by_the_loader(key, value, pattern):
    with raises(uavdyn.ConfigError, pattern):
        uavdyn.scenario_from_dict(with_(BALL, key, value))


def test_scenario_dict_values_with_no_yaml_form_are_type_errors():
    with raises(TypeError, r"simulation\.step_s: cannot write a complex"):
        uavdyn.scenario_from_dict(with_(BALL, "simulation.step_s", 1 + 2j))
