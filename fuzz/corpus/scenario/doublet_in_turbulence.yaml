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
  severity: moderate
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
