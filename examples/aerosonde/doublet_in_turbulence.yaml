# The Aerosonde (data/airframes/aerosonde.yaml, mavsim 2020 parameters with the motor model) for
# 60 s from wings-level flight at 25 m/s and 300 m, in moderate Dryden turbulence, with a 2 deg
# elevator doublet at 5 s. Without an autopilot the Aerosonde's unstable spiral mode (published
# eigenvalue +0.0894 1/s: the bank doubles every 8 s) turns the turbulence's upsets into a
# descending spiral: with seed 2026, 42 deg of bank at most and 45 m of height lost by 60 s (each
# seed's turbulence gives its own spiral). The start is
# uavdyn's trim at Va = 25 m/s, straight and level (initial.trim; the controls below are offsets
# from the trim's commands), in the book's constant density 1.2682 kg/m^3 and gravity 9.81 m/s^2.
# It is the trim that Beard & McLain's mavsim publishes, corrected for that trim's residual
# (alpha 0.050107 rad instead of 0.050011: tests/reference/test_beard_mclain_trim.cpp).
#   uavdyn sim examples/aerosonde/doublet_in_turbulence.yaml -o aerosonde.csv
vehicle: aerosonde
earth:
  model: flat
  origin: {lat_deg: 36.6, lon_deg: -121.9, h_m: 0}
gravity:
  model: constant
  g_mps2: 9.81
atmosphere:
  model: constant
  density_kgpm3: 1.2682
turbulence:
  model: dryden
  severity: moderate          # MIL-F-8785C: W20 = 30 kt at low altitude
initial:
  trim: {airspeed_mps: 25, h_m: 300, yaw_deg: 0}
controls:
  events:
    - {type: doublet, channel: elevator, start_s: 5, duration_s: 2, amplitude_deg: 2}
simulation:
  duration_s: 60
  integrator: rk4
  step_s: 0.01
  seed: 2026
  stop: {at_ground: true, min_h_m: 0}
output:
  rate_hz: 20
