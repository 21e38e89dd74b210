#!/usr/bin/env python3
"""A PID attitude-hold autopilot for the Aerosonde, written in Python and flown through the step
API, in moderate Dryden turbulence.

The scenario is examples/aerosonde/doublet_in_turbulence.yaml (the bundled Aerosonde, trimmed
at 25 m/s and 300 m, seeded turbulence). Left alone, its unstable spiral mode turns the gusts'
upsets into a descending spiral (the scenario file expects some 50 deg of bank and 150 m of height
lost by 60 s). The loop below closes, at every 0.01 s RK4 step, three classic loops about the trim
commands (Beard & McLain, "Small Unmanned Aircraft", ch. 6, in their sign conventions: positive
aileron rolls right, C_ell_delta_a > 0; positive elevator pitches nose down, C_m_delta_e < 0):

    aileron  = aileron_trim  + KP_ROLL (0 - roll) - KD_ROLL p              wings level
    elevator = elevator_trim - KP_PITCH (pitch_trim - pitch) + KD_PITCH q  pitch hold
    throttle = throttle_trim + KP_V (25 - V_a) + KI_V integral(25 - V_a)   airspeed hold (0..1)

Checks: open loop, the bank exceeds 30 deg; closed loop, it stays below 10 deg, the height within
60 m of the start and the airspeed within 3 m/s of 25 m/s after the first 5 s. The gains are
hand-tuned, not designed; a proper autopilot (from the transfer functions, with trim) belongs to a
later issue.

    PYTHONPATH=build/release/python python3 examples/python/aerosonde_attitude_hold.py [--plot out.png]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import uavdyn

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "examples" / "aerosonde" / "doublet_in_turbulence.yaml"
KP_ROLL, KD_ROLL = 0.5, 0.05      # rad/rad, rad/(rad/s)
KP_PITCH, KD_PITCH = 1.0, 0.1     # rad/rad, rad/(rad/s)
KP_V, KI_V = 0.05, 0.01           # 1/(m/s), 1/m
AIRSPEED_CMD_MPS = 25.0
DURATION_S = 60.0


def fly(scenario: uavdyn.Scenario, autopilot: bool) -> tuple[uavdyn.Stepper, dict[str, float]]:
    sim = uavdyn.Stepper(scenario)  # step_s from the scenario: 0.01 s
    trim = sim.controls             # the scenario's commands at t = 0: the trim
    u = uavdyn.Controls(elevator_rad=trim.elevator_rad, aileron_rad=trim.aileron_rad,
                        rudder_rad=trim.rudder_rad, throttle=trim.throttle)
    h0 = sim.flight_condition.h_m
    pitch_trim_rad = sim.flight_condition.calc_euler().pitch_rad  # the scenario starts from its trim
    airspeed_error_integral = 0.0
    worst = {"bank_deg": 0.0, "height_change_m": 0.0, "airspeed_error_mps": 0.0}
    sim.record()
    while sim.t_s < DURATION_S - 1e-9 and sim.step():
        fc = sim.flight_condition
        e = fc.calc_euler()
        w = fc.w_IB_B_radps
        worst["bank_deg"] = max(worst["bank_deg"], abs(math.degrees(e.roll_rad)))
        worst["height_change_m"] = max(worst["height_change_m"], abs(fc.h_m - h0))
        airspeed_error = AIRSPEED_CMD_MPS - fc.airspeed_mps
        if sim.t_s > 5.0:
            worst["airspeed_error_mps"] = max(worst["airspeed_error_mps"], abs(airspeed_error))
        if autopilot:
            airspeed_error_integral += airspeed_error * sim.step_s
            u.aileron_rad = trim.aileron_rad + KP_ROLL * (0.0 - e.roll_rad) - KD_ROLL * w[0]
            u.elevator_rad = trim.elevator_rad - KP_PITCH * (pitch_trim_rad - e.pitch_rad) + KD_PITCH * w[1]
            u.throttle = min(1.0, max(0.0, trim.throttle + KP_V * airspeed_error + KI_V * airspeed_error_integral))
            sim.set_controls(u)
        if sim.steps % 5 == 0:
            sim.record()  # 20 Hz log
    return sim, worst


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plot", help="write the closed-loop run's time histories and trajectory (PNG)")
    args = parser.parse_args(argv)

    scenario = uavdyn.load_scenario(SCENARIO)
    free, free_worst = fly(scenario, autopilot=False)
    held, held_worst = fly(scenario, autopilot=True)
    for name, sim, worst in (("open loop", free, free_worst), ("autopilot", held, held_worst)):
        print(f"{name:10}: t = {sim.t_s:.2f} s, max |bank| {worst['bank_deg']:6.2f} deg, "
              f"max |h - h0| {worst['height_change_m']:6.1f} m, max |V_a - 25| after 5 s "
              f"{worst['airspeed_error_mps']:5.2f} m/s{', ' + sim.message if sim.stopped else ''}")
    assert not held.stopped and held.t_s == DURATION_S, held.message
    assert free_worst["bank_deg"] > 30.0, "the open-loop spiral did not develop"
    assert held_worst["bank_deg"] < 10.0, held_worst
    assert held_worst["height_change_m"] < 60.0, held_worst
    assert held_worst["airspeed_error_mps"] < 3.0, held_worst
    log = held.log()
    assert np.all(np.abs(log["aileron_deg"]) <= 30.0)  # within the airframe's deflection limits
    if args.plot:
        from uavdyn.plot import save_run_plot

        save_run_plot(log, args.plot, title="Aerosonde in moderate turbulence, PID attitude hold in Python")
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
