#!/usr/bin/env python3
"""The Aerosonde's response to an elevator doublet, from its trim, in calm air, with its plot.

The scenario (built here as a dict) starts from the trim at 25 m/s, straight and level at 300 m
(``initial: {trim: ...}``), in Beard & McLain's constant air and gravity, and applies a 2 deg
elevator doublet (+2 deg for 1 s, then -2 deg for 1 s) at 5 s. The example checks what flight
mechanics predicts:

- before the doublet the trim holds: the pitch rate stays at 0 (to 1e-9 rad/s);
- the elevator deflection follows the doublet about the trim deflection (the servo's 0.02 s lag
  has settled by the middle of each half);
- a trailing-edge-down elevator (C_m_delta_e < 0) pitches the nose down first: the first peak of
  q after 5 s is negative;
- the short period (published wn 11 rad/s, zeta 0.44: a time constant of 0.21 s) dies out within
  2 s of the doublet's end, leaving the slow phugoid (0.5 rad/s): 2 s after the doublet |q| is
  below a fifth of its peak.

    PYTHONPATH=build/release/python python3 examples/python/doublet_response.py [--plot out.png]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import uavdyn

AMPLITUDE_DEG = 2.0
START_S, DURATION_S = 5.0, 2.0

SCENARIO = {
    "vehicle": "aerosonde",
    "earth": {"model": "flat", "origin": {"lat_deg": 36.6, "lon_deg": -121.9, "h_m": 0.0}},
    "gravity": {"model": "constant", "g_mps2": 9.81},
    "atmosphere": {"model": "constant", "density_kgpm3": 1.2682},
    "initial": {"trim": {"airspeed_mps": 25.0, "h_m": 300.0}},
    "controls": {"events": [{"type": "doublet", "channel": "elevator", "start_s": START_S,
                             "duration_s": DURATION_S, "amplitude_deg": AMPLITUDE_DEG}]},
    "simulation": {"duration_s": 20.0, "integrator": "rk4", "step_s": 0.01},
    "output": {"rate_hz": 50},
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", help="write the run's time histories and trajectory (PNG)")
    args = parser.parse_args()

    run = uavdyn.simulate(SCENARIO)
    assert run.ok, run.message
    t, q, elevator = run["time_s"], run["q_dps"], run["elevator_deg"]
    trim_elevator = elevator[0]

    before = t < START_S
    assert np.max(np.abs(q[before])) < 1e-9 * 180 / math.pi, "the trim does not hold"
    for t_mid, sign in ((START_S + 0.25 * DURATION_S, 1.0), (START_S + 0.75 * DURATION_S, -1.0)):
        k = int(np.argmin(np.abs(t - t_mid)))
        assert abs(elevator[k] - trim_elevator - sign * AMPLITUDE_DEG) < 1e-6, (t_mid, elevator[k])
    after = t >= START_S
    first_peak = q[after][int(np.argmax(np.abs(q[after]) > 0.5 * np.max(np.abs(q[after]))))]
    assert first_peak < 0.0, "a trailing-edge-down elevator must pitch the nose down first"
    peak = np.max(np.abs(q[after]))
    settled = t >= START_S + DURATION_S + 2.0
    assert np.max(np.abs(q[settled])) < 0.2 * peak, "the short period should have died out"

    print(f"trim elevator {trim_elevator:.4f} deg; peak pitch rate {peak:.2f} deg/s; "
          f"2 s after the doublet |q| < {np.max(np.abs(q[settled])):.3f} deg/s (the phugoid)")
    if args.plot:
        from uavdyn import plot  # matplotlib, only when plotting

        path = plot.save_run_plot(run, args.plot, title="Aerosonde: 2 deg elevator doublet from trim")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
