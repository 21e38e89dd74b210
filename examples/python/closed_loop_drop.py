#!/usr/bin/env python3
"""A loop closed in Python through the step API: a brick with a drag chute dropped from 1500 m.

The vehicle is the NESC brick's mass, inertia and rate damping (examples/nesc/vehicles/brick.yaml)
with a chute's drag, C_D = 1.2 on its reference area, released tumbling (10, 20, 30 deg/s) over a
flat Earth in the U.S. Standard Atmosphere. A
Python loop takes one RK4 step of 0.01 s at a time with uavdyn.Stepper, reads the air data and the
flight condition after every step, and decides:

- the commands of the next step: an elevator doublet of +-5 deg from 2 s to 4 s and throttle 0.5
  from 6 s (a "gust of controls"). The NESC vehicles have constant aerodynamics that ignore the
  controls (aerosonde_attitude_hold.py flies a vehicle whose controls act), so the commands show in
  the log's elevator_deg and throttle columns and leave the trajectory unchanged, which the example
  checks;
- when to stop: once the descent has settled (|dV/dt| < 0.02 m/s^2), the loop ends the run and
  compares the airspeed with the terminal velocity V_t = sqrt(2 m g / (rho S C_D)) at the density the
  flight condition reports (drag balances weight; the brick falls straight, so V_a is the descent
  rate). The two agree within 0.5 %.

    PYTHONPATH=build/release/python python3 examples/python/closed_loop_drop.py [--plot out.png]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import uavdyn

ROOT = Path(__file__).resolve().parents[2]
CD_CHUTE = 1.2
STEP_S = 0.01

SCENARIO = {
    "vehicle": "vehicles/brick.yaml",  # relative to the folder of the scenario's name, below
    "earth": {"model": "flat", "origin": {"lat_deg": 37.0, "lon_deg": -122.0, "h_m": 0.0}},
    "gravity": {"model": "constant"},
    "atmosphere": {"model": "us1976"},
    "initial": {
        "position": {"north_m": 0.0, "east_m": 0.0, "down_m": -1500.0},
        "velocity": {"ned_mps": [0.0, 0.0, 0.0]},
        "body_rates_dps": {"p": 10.0, "q": 20.0, "r": 30.0},  # tumbling, damped by C_ell_p, C_m_q, C_n_r
    },
    "simulation": {"duration_s": 120.0, "integrator": "rk4", "step_s": STEP_S},
}


def commands(t_s: float) -> uavdyn.Controls:
    """The open-loop part of the commands: an elevator doublet, then a throttle step."""
    elevator = math.radians(5.0) if 2.0 <= t_s < 3.0 else -math.radians(5.0) if 3.0 <= t_s < 4.0 else 0.0
    return uavdyn.Controls(elevator_rad=elevator, throttle=0.5 if t_s >= 6.0 else 0.0)


def chute_scenario() -> uavdyn.Scenario:
    """The brick of the NESC vehicle file with the chute's drag, as an inline vehicle."""
    brick = uavdyn.load_scenario(ROOT / "examples/nesc/atmos_03_tumbling_brick_damping.yaml").vehicle
    d = dict(SCENARIO)
    inertia = brick.I_Bo_B_kgm2
    d["vehicle"] = {
        "name": "NESC brick with a drag chute",
        "source": "examples/nesc/vehicles/brick.yaml, C_D raised to 1.2 (a chute)",
        "mass_kg": brick.mass_kg,
        "inertia_kgm2": {"Ixx": inertia[0, 0], "Iyy": inertia[1, 1], "Izz": inertia[2, 2]},
        "reference": {"area_m2": 0.0206449135488000, "span_m": 0.101598984, "chord_m": 0.203201016},
        "aerodynamics": {"model": "constant", "C_D": CD_CHUTE, "C_ell_p": -1.0, "C_m_q": -1.0, "C_n_r": -1.0},
    }
    return uavdyn.scenario_from_dict(d, name=ROOT / "examples/nesc/closed_loop_drop.yaml")


def fly(scenario: uavdyn.Scenario, with_commands: bool) -> tuple[uavdyn.Stepper, float]:
    sim = uavdyn.Stepper(scenario, step_s=STEP_S)
    sim.record()
    v_prev = sim.air_data.airspeed_mps
    settled_for = 0.0
    while sim.step():  # False once the brick reaches the ground
        va = sim.air_data.airspeed_mps
        accel = (va - v_prev) / STEP_S
        v_prev = va
        settled_for = settled_for + STEP_S if abs(accel) < 0.02 else 0.0
        if with_commands:
            sim.set_controls(commands(sim.t_s))
        if sim.steps % 10 == 0:
            sim.record()  # 10 Hz log
        if settled_for >= 1.0:  # the loop's own stop rule: terminal velocity reached
            sim.record()
            break
    return sim, settled_for


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plot", help="write the run's time histories and trajectory (PNG)")
    args = parser.parse_args(argv)

    scenario = chute_scenario()
    sim, settled_for = fly(scenario, with_commands=True)
    log = sim.log()
    fc = sim.flight_condition
    mass = scenario.vehicle.mass_kg
    area = 0.0206449135488000
    v_terminal = math.sqrt(2.0 * mass * fc.local_gravity_mps2 / (fc.density_kgpm3 * area * CD_CHUTE))
    print(f"{scenario.vehicle.name}: {sim.steps} steps of {sim.step_s} s to t = {sim.t_s:.2f} s, "
          f"h = {fc.h_m:.1f} m ({sim.reason or 'stopped by the loop: descent settled'})")
    print(f"airspeed {fc.airspeed_mps:.3f} m/s, terminal velocity sqrt(2 m g / (rho S C_D)) = {v_terminal:.3f} m/s "
          f"at rho = {fc.density_kgpm3:.4f} kg/m^3")
    assert settled_for >= 1.0, "the descent did not settle before the ground"
    assert abs(fc.airspeed_mps / v_terminal - 1.0) < 5e-3, (fc.airspeed_mps, v_terminal)

    # The commands reached the model (effective deflections in the log) ...
    assert np.isclose(log["elevator_deg"].max(), 5.0) and np.isclose(log["elevator_deg"].min(), -5.0)
    assert log["throttle"][-1] == 0.5
    # ... and the brick's constant aerodynamics ignore them: the same steps without commands give
    # the same states bit for bit.
    quiet, _ = fly(scenario, with_commands=False)
    assert np.array_equal(quiet.state, sim.state), "the commands changed the trajectory"
    print("commands: elevator doublet +-5 deg at 2-4 s, throttle 0.5 from 6 s (logged; no effect on the brick)")
    print(f"log: {log.samples} rows x {len(log.column_names)} columns")

    if args.plot:
        from uavdyn.plot import save_run_plot

        save_run_plot(log, args.plot, title="Brick with a drag chute, flown with uavdyn.Stepper")
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
