# uavdyn autopilot: the designed gains and loops (text and JSON); an unknown airframe and a
# negative airspeed exit 1 with the reason. The numbers themselves are checked in
# tests/unit/autopilot (each loop closed on its transfer function).
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

json_check() {
  /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1" ||
    { head -c 2000 "$1" >&2; fail "$3: $2"; }
}

run_cmd "$TMP/a.txt" "$TMP/err.txt" "$UAVDYN" autopilot aerosonde --airspeed-mps 25 --density-kgpm3 1.2682 \
  --gravity-mps2 9.81
expect_rc 0 "table"
contains "$TMP/a.txt" "autopilot design for aerosonde at Va = 25 m/s" "table"
contains "$TMP/a.txt" "airspeed_throttle" "table"
contains "$TMP/a.txt" "pitch_kp" "table"

run_cmd "$TMP/a.json" "$TMP/err.txt" "$UAVDYN" autopilot aerosonde --airspeed-mps 25 --roll-omega-n-radps 12 \
  --course-separation 8 --json
expect_rc 0 "json"
json_check "$TMP/a.json" "all(k in j for k in ('trim','transfer_functions','design'))" "parts"
json_check "$TMP/a.json" "[l['loop'] for l in j['design']['loops']] == ['roll','course','sideslip','pitch','altitude','airspeed_pitch','airspeed_throttle']" "loops"
# The asked-for roll frequency and the course loop's 12 / 8 rad/s, and kp = wn^2 / a_phi2.
json_check "$TMP/a.json" "j['design']['loops'][0]['omega_n_radps'] == 12 and abs(j['design']['loops'][1]['omega_n_radps'] - 1.5) < 1e-12" "frequencies"
json_check "$TMP/a.json" "abs(j['design']['gains']['roll_kp'] - 144 / j['transfer_functions']['a_phi2']) < 1e-12" "roll_kp"
json_check "$TMP/a.json" "all(l['max_pole_real_per_s'] < 0 for l in j['design']['loops'])" "stable"

# The TECS part of the record, flown with autopilot.longitudinal = tecs (docs/models.md, "TECS"):
# the spec's defaults omega = 1 rad/s, zeta = 0.707, and the design's rules from the record's own
# a_V2 and K_theta_DC: b_T = a_V2 / g0 (g0 = 9.80665), b_B = 2 K_theta_DC; throttle kp = 1 / b_T,
# ki = 2 omega / b_T; pitch kp = 1 / b_B, ki = 2 omega / b_B; k_h = k_V = omega / (4 zeta^2); the
# height response's omega_n = omega / (2 zeta) and its 2 % settling time
# -ln(0.02 sqrt(1 - zeta^2)) / (zeta omega_n). Relative 1e-12: the same formulas, rounding apart.
close() { echo "abs(($1) - ($2)) <= 1e-12 * abs($2)"; }
T="j['design']['tecs']"
G="j['design']['gains']"
json_check "$TMP/a.json" "$T['omega_radps'] == 1.0 and $T['zeta'] == 0.707" "tecs spec"
json_check "$TMP/a.json" "$(close "$T['energy_gain']" "j['transfer_functions']['a_V2'] / 9.80665")" "tecs energy gain"
json_check "$TMP/a.json" "$(close "$T['balance_gain']" "2 * j['design']['K_theta_DC']")" "tecs balance gain"
json_check "$TMP/a.json" "$(close "$G['tecs_throttle_kp']" "1 / $T['energy_gain']") and $(close "$G['tecs_throttle_ki']" "2 / $T['energy_gain']")" "tecs throttle gains"
json_check "$TMP/a.json" "$(close "$G['tecs_pitch_kp']" "1 / $T['balance_gain']") and $(close "$G['tecs_pitch_ki']" "2 / $T['balance_gain']")" "tecs pitch gains"
json_check "$TMP/a.json" "$(close "$G['tecs_height_k']" "1 / (4 * 0.707 ** 2)") and $G['tecs_airspeed_k'] == $G['tecs_height_k'] and $G['tecs_airspeed_rate_tau_s'] == 0.1" "tecs outer gains"
json_check "$TMP/a.json" "$(close "$T['omega_n_radps']" "1 / (2 * 0.707)")" "tecs omega_n"
json_check "$TMP/a.json" "$(close "$T['settling_time_s']" "-__import__('math').log(0.02 * (1 - 0.707 ** 2) ** 0.5) / (0.707 * $T['omega_n_radps'])")" "tecs settling time"

# The Zagi has no rudder: no sideslip loop.
run_cmd "$TMP/z.json" "$TMP/err.txt" "$UAVDYN" autopilot zagi --airspeed-mps 15 --json
expect_rc 0 "zagi"
json_check "$TMP/z.json" "j['design']['sideslip_designed'] is False and 'sideslip' not in [l['loop'] for l in j['design']['loops']]" "zagi"

run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" autopilot aerosond --airspeed-mps 25
expect_rc 1 "unknown airframe"
contains "$TMP/err.txt" "error: aerosond: no file aerosond and no bundled airframe named 'aerosond' (did you mean 'aerosonde'?" "unknown airframe"

run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" autopilot aerosonde --airspeed-mps -5
expect_rc 1 "negative airspeed"
contains "$TMP/err.txt" "error: trim: airspeed_mps = -5: must be > 0" "negative airspeed"

run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" autopilot aerosonde --airspeed-mps 25 --course-separation 1
expect_rc 1 "separation"
contains "$TMP/err.txt" "error: autopilot design: spec.course_separation = 1: must be finite and >= 2" "separation"

run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" autopilot aerosonde --airspeed-mps 8
expect_rc 1 "stall"
contains "$TMP/err.txt" "error: the trim did not converge, nothing to design at: below the stall speed" "stall"
echo "autopilot: ok"
