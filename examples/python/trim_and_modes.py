#!/usr/bin/env python3
"""Trim the Aerosonde in straight and level flight, linearize it there and print its modes; save
the pole map.

The bundled Aerosonde (Beard & McLain's "Small Unmanned Aircraft", appendix E) flies at 25 m/s,
100 m, in their constant atmosphere (rho = 1.2682 kg/m^3, g = 9.81 m/s^2), the same model as
`uavdyn linearize aerosonde --density-kgpm3 1.2682 --gravity-mps2 9.81`. uavdyn.trim solves the
trim; uavdyn.linear_analysis linearizes the model in its Euler form, splits off the longitudinal
and lateral-directional models and names their modes (short period, phugoid, roll subsidence,
Dutch roll, spiral).

Checks, each against something the trim and the modes did not compute themselves:
- the equations of motion at the trimmed state (Model.calc_derivative): every body acceleration
  below 1e-8 (m/s^2, rad/s^2), the height constant and the ground speed equal to the airspeed
  (calm air);
- the modes' eigenvalues are those NumPy's LAPACK finds for the same A matrices;
- the phugoid's natural frequency is within 15 % of Lanchester's approximation
  wn = sqrt(2) g / Va (which neglects the drag), and the short period is the fastest
  longitudinal mode, well damped (0.2 < zeta < 1).

    PYTHONPATH=build/release/python python3 examples/python/trim_and_modes.py [--plot poles.png]
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

import uavdyn

AIRSPEED_MPS = 25.0
DENSITY_KGPM3 = 1.2682
GRAVITY_MPS2 = 9.81


def check_equilibrium(model: uavdyn.Model, trim: uavdyn.TrimResult) -> None:
    xdot = dict(zip(model.state_names, model.calc_derivative(trim.state, trim.controls)))
    # The state derivative's entries for u, v, w and p, q, r are the body accelerations.
    accelerations = [xdot[n] for n in ("u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps")]
    assert max(abs(a) for a in accelerations) < 1e-8, accelerations
    assert abs(xdot["down_m"]) < 1e-9, xdot["down_m"]  # level: the height stays
    ground_speed = math.hypot(xdot["north_m"], xdot["east_m"], xdot["down_m"])
    assert abs(ground_speed - AIRSPEED_MPS) < 1e-9, ground_speed


def check_eigenvalues(analysis: uavdyn.LinearAnalysis) -> None:
    ours = []
    for m in analysis.modes:
        ours += [m.eigenvalue, m.eigenvalue.conjugate()] if m.eigenvalue.imag > 0 else [m.eigenvalue]
    lapack = np.concatenate([np.linalg.eigvals(analysis.longitudinal.A), np.linalg.eigvals(analysis.lateral.A)])
    scale = max(abs(x) for x in lapack)
    for lam in ours:  # each of ours is one of LAPACK's (the neutral modes' tiny ones are reported as 0)
        assert np.min(np.abs(lapack - lam)) < 1e-8 * scale, (lam, lapack)
    assert len(ours) == len(lapack)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plot", help="write the pole map with the trim (PNG)")
    args = parser.parse_args(argv)

    model = uavdyn.Model.from_airframe("aerosonde", density_kgpm3=DENSITY_KGPM3, gravity_mps2=GRAVITY_MPS2)
    trim = uavdyn.trim(model, airspeed_mps=AIRSPEED_MPS, h_m=100.0)
    assert trim.converged, trim.message
    print(f"trim: {trim.message}")
    for name in ("alpha_rad", "pitch_rad", "elevator_rad", "aileron_rad", "rudder_rad"):
        print(f"  {name[:-4]:<9} {math.degrees(getattr(trim, name)):9.4f} deg")
    print(f"  throttle  {trim.throttle:9.4f}")

    analysis = uavdyn.linear_analysis(trim)
    print(f"\n{'mode':<16} {'eigenvalue':>24} {'wn (rad/s)':>10} {'zeta':>7} {'t_half/dbl (s)':>14}")
    for m in analysis.modes:
        lam = f"{m.eigenvalue.real:.4g} {'+-' if m.eigenvalue.imag else '  '} {abs(m.eigenvalue.imag):.4g}j"
        print(f"{m.name:<16} {lam:>24} {m.wn_radps:10.4g} {m.zeta:7.3f} {m.time_to_half_or_double_s:14.4g}"
              f"{'' if m.stable else '  unstable: time to double'}")

    check_equilibrium(model, trim)
    check_eigenvalues(analysis)
    phugoid, short_period = analysis.mode("phugoid"), analysis.mode("short_period")
    lanchester = math.sqrt(2.0) * GRAVITY_MPS2 / AIRSPEED_MPS
    assert abs(phugoid.wn_radps / lanchester - 1.0) < 0.15, (phugoid.wn_radps, lanchester)
    assert short_period.wn_radps > 5.0 * phugoid.wn_radps and 0.2 < short_period.zeta < 1.0
    print(f"\nphugoid wn {phugoid.wn_radps:.4f} rad/s, Lanchester sqrt(2) g / Va = {lanchester:.4f} rad/s")

    if args.plot:
        from uavdyn.plot import save_modes_plot

        print(f"wrote {save_modes_plot(analysis, args.plot, title='Aerosonde at 25 m/s, straight and level')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
