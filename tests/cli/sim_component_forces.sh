# uavdyn sim logs the thrust, torque and rotor speed of each propulsion unit always, and the force
# and moment of each component (aerodynamics, each propeller, gravity) on request: with the flag
# --component-forces or the key output.component_forces: true. The gravity columns at t = 0 are
# the Aerosonde's weight in body axes, m g (-sin(theta), 0, cos(theta)) for wings level (11 kg,
# 9.81 m/s^2, theta = 2.86542 deg); a discrete gust adds its penetration state gust0_x_m, and the
# gust columns then hold its 1-cosine shape.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

# The bundled Aerosonde for 1 s, wings level at 25 m/s near mavsim's published trim, in a power-law
# wind shear.
cat >"$TMP/short.yaml" <<'YAML'
vehicle: aerosonde
earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.2682}
wind:
  steady_ned_mps: [2, 1, 0]
  shear: {model: power_law, reference_h_m: 10, exponent: 0.142857}
initial:
  position: {north_m: 0, east_m: 0, down_m: -300}
  velocity: {airspeed_mps: 25, alpha_deg: 2.86542}
  euler_deg: {roll: 0, pitch: 2.86542, yaw: 0}
controls: {elevator_deg: -7.14925, throttle: 0.676752}
simulation: {duration_s: 1, integrator: rk4, step_s: 0.01}
output:
  rate_hz: 20
YAML

has_col() { [[ ,$1, == *,$2,* ]]; }
component_cols="Fx_aero_N Fy_aero_N Fz_aero_N Mx_aero_Nm My_aero_Nm Mz_aero_Nm Fx_prop_N Fy_prop_N Fz_prop_N Mx_prop_Nm My_prop_Nm Mz_prop_Nm Fx_gravity_N Fy_gravity_N Fz_gravity_N"

# Without the option: propulsion columns, no component columns.
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/short.yaml" -o "$TMP/plain.csv" -q
expect_rc 0 "sim without --component-forces"
header=$(head -n 1 "$TMP/plain.csv")
for col in thrust_prop_N torque_prop_Nm rotor_speed_prop_radps gust_u_mps wind_north_mps; do
  has_col "$header" "$col" || fail "header lacks $col: $header"
done
for col in $component_cols; do
  ! has_col "$header" "$col" || fail "header has $col without --component-forces"
done

# With the flag.
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/short.yaml" -o "$TMP/forces.csv" -q --component-forces
expect_rc 0 "sim --component-forces"
header=$(head -n 1 "$TMP/forces.csv")
for col in $component_cols thrust_prop_N; do
  has_col "$header" "$col" || fail "--component-forces: header lacks $col"
done
[[ $header == *",Fx_gravity_N,Fy_gravity_N,Fz_gravity_N" ]] || fail "the gravity columns are not last: $header"
# No column name twice.
dups=$(tr ',' '\n' <<<"$header" | sort | uniq -d)
[[ -z $dups ]] || fail "duplicate columns: $dups"

# Gravity at t = 0 against m g in B, and the propeller force against its thrust (axis +x_B).
awk -F, -v m=11.0 -v g=9.81 '
  function abs(x) { return x < 0 ? -x : x }
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 2 {
    th = 2.86542 * atan2(0, -1) / 180
    want_x = -m * g * sin(th); want_z = m * g * cos(th)
    if (abs($c["Fx_gravity_N"] - want_x) > 1e-6 || abs($c["Fy_gravity_N"]) > 1e-6 || abs($c["Fz_gravity_N"] - want_z) > 1e-6) {
      printf "FAIL: gravity at t = 0: %s %s %s, want %.9f 0 %.9f\n", $c["Fx_gravity_N"], $c["Fy_gravity_N"], $c["Fz_gravity_N"], want_x, want_z > "/dev/stderr"; exit 1 }
    if (abs($c["Fx_prop_N"] - $c["thrust_prop_N"]) > 1e-6 * (1 + abs($c["thrust_prop_N"]))) {
      printf "FAIL: Fx_prop_N %s != thrust_prop_N %s\n", $c["Fx_prop_N"], $c["thrust_prop_N"] > "/dev/stderr"; exit 1 }
    if (!($c["thrust_prop_N"] > 0 && $c["rotor_speed_prop_radps"] > 0)) {
      printf "FAIL: no thrust at trim throttle\n" > "/dev/stderr"; exit 1 }
    ok = 1
  }
  END { if (!ok) { print "FAIL: no first row" > "/dev/stderr"; exit 1 } }' "$TMP/forces.csv"

# The same columns from the scenario key; with a gust, its penetration state is logged.
cat "$TMP/short.yaml" - >"$TMP/keyed.yaml" <<'YAML'
  component_forces: true
gust: {start_time_s: 0.2, length_m: 10, amplitude_mps: [0, 0, 2]}
YAML
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/keyed.yaml" -o "$TMP/keyed.csv" -q
expect_rc 0 "sim with output.component_forces: true"
keyed=$(head -n 1 "$TMP/keyed.csv")
for col in $component_cols gust0_x_m; do
  has_col "$keyed" "$col" || fail "output.component_forces: header lacks $col"
done
# Every row: the gust's w against the rise-and-hold shape at the logged penetration x (d = 10 m,
# V_m = 2 m/s), and the wind against the power law 2 (z / 10)^0.142857 north, 1 (...) east.
awk -F, '
  function abs(x) { return x < 0 ? -x : x }
  /^#/ { next }
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  {
    x = $c["gust0_x_m"]; pi = atan2(0, -1)
    want = x < 0 ? 0 : (x <= 10 ? 1 - cos(pi * x / 10) : 2)
    if (abs($c["gust_w_mps"] - want) > 1e-9) { printf "FAIL: t = %s: gust_w_mps %s, want %.12f at x = %s\n", $1, $c["gust_w_mps"], want, x > "/dev/stderr"; exit 1 }
    if ($1 < 0.2 && x != 0) { printf "FAIL: t = %s: the gust began before 0.2 s\n", $1 > "/dev/stderr"; exit 1 }
    f = exp(0.142857 * log($c["h_m"] / 10))
    if (abs($c["wind_north_mps"] - 2 * f) > 1e-9 || abs($c["wind_east_mps"] - f) > 1e-9) {
      printf "FAIL: t = %s: wind %s %s at h = %s, want %.12f %.12f\n", $1, $c["wind_north_mps"], $c["wind_east_mps"], $c["h_m"], 2 * f, f > "/dev/stderr"; exit 1 }
    if (x > 10) past = 1
    rows++
  }
  END { if (rows != 21 || !past) { printf "FAIL: %d rows, through the gust: %d\n", rows, past > "/dev/stderr"; exit 1 } }' "$TMP/keyed.csv"

# A bad value of the key names its line.
sed -e 's/  component_forces: true/  component_forces: maybe/' "$TMP/keyed.yaml" >"$TMP/bad.yaml"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/bad.yaml" -o "$TMP/bad.csv"
expect_rc 1 "bad output.component_forces"
grep -qE "^error: $TMP/bad.yaml:[0-9]+: output.component_forces = maybe: expected true or false" "$TMP/err.txt" ||
  { cat "$TMP/err.txt" >&2; fail "bad output.component_forces: message"; }
echo "ok"
