"""The closed loop's parts from Python (python/bind_loop.cpp): the Autopilot and Guidance of a
scenario, their value types, Stepper.navigation(), and a loop closed in Python around a Stepper
against the scenario's own loop flown by simulate()."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uavdyn
from conftest import NESC, ROOT

MISSION = ROOT / "examples" / "aerosonde" / "waypoint_mission.yaml"


@pytest.fixture(scope="module")
def mission() -> uavdyn.Scenario:
    return uavdyn.load_scenario(MISSION)


def test_the_designed_gains_follow_the_books_rules_at_the_trim(mission):
    ap = uavdyn.Autopilot(mission)
    assert ap.period_s == pytest.approx(0.01, rel=1e-15) and ap.rate_hz == 100.0
    assert ap.lateral == "yaw_damper"
    # Independent of the C++ design: the trim's coefficients from Python's trim of the same model
    # and the formulas of Beard & McLain sec. 6.1 with the spec's defaults (roll 20 rad/s, 0.707;
    # docs/scenario_format.md). The trims meet the same residual tolerance (1e-9), so the
    # coefficients, and the gains, agree to about 1e-7 relative.
    start = uavdyn.Stepper(mission).flight_condition
    tf = uavdyn.calc_transfer_function_coefficients(
        uavdyn.trim(uavdyn.Model.from_scenario(mission), airspeed_mps=start.airspeed_mps, h_m=start.h_m))
    wn, zeta = 20.0, 0.707
    assert ap.gains["roll_kp"] == pytest.approx(wn**2 / tf.a_phi2, rel=1e-6)
    assert ap.gains["roll_kd"] == pytest.approx((2 * zeta * wn - tf.a_phi1) / tf.a_phi2, rel=1e-6)
    assert ap.gains["roll_ki"] == 0.0
    assert ap.design is not None and ap.design["gains"] == ap.gains
    roll = next(loop for loop in ap.design["loops"] if loop["loop"] == "roll")
    assert roll["omega_n_radps"] == pytest.approx(wn) and roll["zeta"] == pytest.approx(zeta)
    assert ap.output_names == ["phi_c_deg", "theta_c_deg", "chi_c_deg", "h_c_m", "airspeed_c_mps", "altitude_zone"]


def test_the_guidance_on_the_first_leg_is_the_books_vector_field(mission):
    g = uavdyn.Guidance(mission)
    assert np.array_equal(g.waypoints_ned_m, [[0, 0, -100], [1000, 0, -100], [1000, 800, -100], [0, 800, -100],
                                              [0, 0, -100]])
    assert g.turn_radius_m == 150.0 and g.origin_height_m == 0.0
    # 20 m east of the northbound first leg and 10 m low: B&M eq. 10.8 with the default gains
    # chi_inf = 50 deg, k_path = 0.01 1/m: chi_c = -chi_inf (2 / pi) atan(k_path e_py), e_py = 20 m.
    inp = uavdyn.GuidanceInput(t_s=0.0, p_N_m=[100.0, 20.0, -90.0], chi_rad=0.0, groundspeed_mps=25.0,
                               airspeed_mps=25.0)
    g.reset(inp)
    out = g.update(inp)
    assert out.cross_track_m == pytest.approx(20.0, abs=1e-12)
    assert out.course_rad == pytest.approx(-math.radians(50.0) * 2 / math.pi * math.atan(0.01 * 20.0), abs=1e-12)
    assert (out.height_m, out.airspeed_mps, out.roll_ff_rad) == (100.0, 25.0, 0.0)
    assert out.altitude_error_m == pytest.approx(-10.0, abs=1e-12)
    assert (out.leg, out.segment) == (0, 0)
    cmd = out.commands()
    assert (cmd.course_rad, cmd.height_m, cmd.airspeed_mps, cmd.roll_ff_rad) == (
        out.course_rad, out.height_m, out.airspeed_mps, out.roll_ff_rad)
    assert g.outputs() == {"cross_track_m": out.cross_track_m, "altitude_error_m": out.altitude_error_m,
                           "leg": 0.0, "segment": 0.0, "phase": 0.0}


def test_navigation_is_the_true_state(mission):
    sim = uavdyn.Stepper(mission)
    sim.step(7)
    ap, g = sim.navigation()
    fc = sim.flight_condition
    e = fc.calc_euler()
    v = fc.v_NB_N_mps
    assert (ap.t_s, g.t_s) == (sim.t_s, sim.t_s)
    assert (ap.phi_rad, ap.theta_rad, ap.psi_rad) == (e.roll_rad, e.pitch_rad, e.yaw_rad)
    assert ap.chi_rad == g.chi_rad == math.atan2(v[1], v[0])
    assert ap.groundspeed_mps == g.groundspeed_mps == math.hypot(v[0], v[1])
    assert (ap.p_radps, ap.q_radps, ap.r_radps) == tuple(fc.w_IB_B_radps)
    assert ap.h_m == fc.h_m and ap.airspeed_mps == g.airspeed_mps == fc.airspeed_mps and ap.beta_rad == fc.beta_rad
    assert np.array_equal(g.p_N_m, fc.p_NoBo_N_m) and np.array_equal(g.wind_N_mps, fc.v_NA_N_mps)


AUTOPILOT_INPUT_FIELDS = ("t_s", "phi_rad", "theta_rad", "psi_rad", "chi_rad", "p_radps", "q_radps", "r_radps", "h_m",
                          "airspeed_mps", "beta_rad", "groundspeed_mps", "h_dot_mps")


def test_the_climb_rate_reaches_tecs_from_python(tmp_path):
    text = MISSION.read_text()
    assert "autopilot:\n  rate_hz: 100\n" in text
    path = tmp_path / "tecs_mission.yaml"
    path.write_text(text.replace("autopilot:\n  rate_hz: 100\n", "autopilot:\n  rate_hz: 100\n  longitudinal: tecs\n"))
    sc = uavdyn.load_scenario(path)
    sim = uavdyn.Stepper(sc)
    sim.step(50)
    ap, _ = sim.navigation()
    assert ap.h_dot_mps == -sim.flight_condition.v_NB_N_mps[2] != 0.0
    copy = uavdyn.AutopilotInput(**{name: getattr(ap, name) for name in AUTOPILOT_INPUT_FIELDS})
    assert copy.h_dot_mps == ap.h_dot_mps
    cmd = uavdyn.AutopilotCommands(course_rad=ap.chi_rad, height_m=ap.h_m + 20.0, airspeed_mps=25.0)

    def controls(inputs: uavdyn.AutopilotInput) -> uavdyn.Controls:
        autopilot = uavdyn.Autopilot(sc)
        autopilot.reset(ap, sim.controls)
        return autopilot.update(inputs, cmd)

    # TECS reads the climb rate given in Python: the copy's controls are the navigation's, and
    # another climb rate (the energy rate E_dot = h_dot / Va + ...) moves the pitch and throttle.
    assert controls(copy) == controls(ap)
    copy.h_dot_mps = ap.h_dot_mps + 1.0
    other = controls(copy)
    same = controls(ap)
    assert (other.elevator_rad, other.throttle) != (same.elevator_rad, same.throttle)
    with pytest.raises(uavdyn.ConfigError, match=r"AutopilotInput.h_dot_mps = nan: must be finite"):
        uavdyn.AutopilotInput(h_dot_mps=float("nan"))
    with pytest.raises(uavdyn.ConfigError, match=r"AutopilotInput.h_dot_mps = inf: must be finite"):
        copy.h_dot_mps = math.inf
    assert copy.h_dot_mps == ap.h_dot_mps + 1.0


def fly_bundled_loop_in_python(scenario: uavdyn.Scenario, steps: int):
    """The scenario's own loop (autopilot at 100 Hz = every RK4 step) closed in Python, logged as
    uavdyn sim logs (the state at each output time with the loop's outputs of the last sample)."""
    sim, guidance, autopilot = uavdyn.Stepper(scenario), uavdyn.Guidance(scenario), uavdyn.Autopilot(scenario)
    ap, g = sim.navigation()
    guidance.reset(g)
    guidance.update(g)
    autopilot.reset(ap, sim.controls)
    loop_rows = []
    every = round(scenario.simulation.output_interval_s / sim.step_s)
    for k in range(steps + 1):
        if k % every == 0:
            sim.record()
            loop_rows.append(list(guidance.outputs().values()) + list(autopilot.outputs().values()))
        if k == steps:
            break
        ap, g = sim.navigation()
        sim.set_controls(autopilot.update(ap, guidance.update(g).commands()))
        sim.step()
    return sim.log(), np.array(loop_rows), guidance.output_names + autopilot.output_names


def test_the_bundled_loop_closed_in_python_flies_as_simulate(mission):
    sc = uavdyn.load_scenario(MISSION)
    sc.simulation.duration_s = 20.0
    ref = uavdyn.simulate(sc)  # the loop in C++ (FlightLoop), as `uavdyn sim`
    log, loop, names = fly_bundled_loop_in_python(sc, 2000)
    assert log.samples == ref.samples == 201
    # The same parts in the same order on the same RK4 steps: the two drivers differ by rounding
    # only (about 1e-15 per step, seen to grow to 2e-13 m in 20 s); a sample taken one step late,
    # or the commands of the wrong sample, moves the path by millimetres or more.
    for name in ("h_m", "north_m", "east_m", "roll_deg", "pitch_deg", "airspeed_mps", "throttle", "aileron_deg"):
        assert np.max(np.abs(log[name] - ref[name])) < 1e-9, name
    for i, name in enumerate(names):
        assert np.max(np.abs(loop[:, i] - ref[name])) < 1e-9, name


def test_bad_inputs_are_config_errors_naming_them(mission):
    with pytest.raises(uavdyn.ConfigError, match=r"AutopilotInput.phi_rad = nan: must be finite"):
        uavdyn.AutopilotInput(phi_rad=float("nan"))
    a = uavdyn.AutopilotInput(h_m=100.0)
    with pytest.raises(uavdyn.ConfigError, match=r"AutopilotInput.airspeed_mps = inf: must be finite"):
        a.airspeed_mps = math.inf
    assert a.airspeed_mps == 0.0 and a.h_m == 100.0
    with pytest.raises(uavdyn.ConfigError, match=r"AutopilotCommands.height_m = nan: must be finite"):
        uavdyn.AutopilotCommands(height_m=float("nan"))
    with pytest.raises(uavdyn.ConfigError, match=r"GuidanceInput.p_N_m: must have shape \(3,\), got \(2,\)"):
        uavdyn.GuidanceInput(p_N_m=[1.0, 2.0])
    g = uavdyn.GuidanceInput()
    with pytest.raises(uavdyn.ConfigError, match=r"GuidanceInput.wind_N_mps = \[0, nan, 0\]: must be finite"):
        g.wind_N_mps = [0.0, float("nan"), 0.0]
    assert np.array_equal(g.wind_N_mps, [0.0, 0.0, 0.0])
    sphere = NESC / "atmos_01_dropped_sphere.yaml"
    with pytest.raises(uavdyn.ConfigError, match=r"atmos_01_dropped_sphere.yaml: autopilot: the scenario has no "
                                                 r"autopilot section"):
        uavdyn.Autopilot(sphere)
    with pytest.raises(uavdyn.ConfigError, match=r"mission: the scenario has no mission section"):
        uavdyn.Guidance(sphere)
    with pytest.raises(TypeError):
        uavdyn.Autopilot(mission).update(uavdyn.AutopilotInput(), None)


def test_simulate_of_a_closed_loop_scenario_has_the_loops_columns(mission):
    sc = uavdyn.load_scenario(MISSION)
    sc.simulation.duration_s = 2.0
    res = uavdyn.simulate(sc)
    cols = set(res.column_names)
    assert {"cross_track_m", "altitude_error_m", "leg", "segment", "phase", "phi_c_deg", "theta_c_deg", "chi_c_deg",
            "h_c_m", "airspeed_c_mps", "altitude_zone"} <= cols
    assert {"accel_x_mps2", "gyro_x_dps", "baro_height_m", "ias_mps", "gps_n_m", "gps_course_deg"} <= cols
    assert np.all(res["h_c_m"] == 100.0) and np.all(res["leg"] == 0.0)
    with pytest.raises(uavdyn.ConfigError, match=r"waypoint_mission.yaml: controls: the scenario has an autopilot, "
                                                 r"sensors or a controller.*give controls=None"):
        uavdyn.simulate(sc, controls=uavdyn.Controls(throttle=0.5))
    with pytest.raises(uavdyn.ConfigError, match=r"controls: the scenario has an autopilot"):
        uavdyn.simulate(sc, controls=lambda t_s: uavdyn.Controls())
