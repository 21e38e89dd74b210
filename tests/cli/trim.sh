# uavdyn trim: the table, the JSON fields, custom trims, and the failures (exit 1, the reason on
# stderr). The published numbers themselves are checked in tests/reference/test_beard_mclain_trim.cpp.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

BOOK=(--density-kgpm3 1.2682 --gravity-mps2 9.81)

# json_check FILE PYTHON_EXPR LABEL: fails unless the expression holds for j = the JSON object.
json_check() {
  /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1" ||
    { cat "$1" >&2; fail "$3: $2"; }
}

run_cmd "$TMP/t.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde --airspeed-mps 25 "${BOOK[@]}"
expect_rc 0 "table"
contains "$TMP/t.txt" "converged: trimmed" "table"
contains "$TMP/t.txt" "u_dot_mps2" "table residuals"

run_cmd "$TMP/t.json" "$TMP/err.txt" "$UAVDYN" trim aerosonde --airspeed-mps 25 "${BOOK[@]}" --json
expect_rc 0 "json"
for key in converged alpha_rad beta_rad roll_rad pitch_rad yaw_rad h_m elevator_rad aileron_rad rudder_rad throttle \
           residual_norm iterations message state state_names; do
  json_check "$TMP/t.json" "'$key' in j" "json has $key"
done
json_check "$TMP/t.json" "j['converged'] and j['residual_norm'] < 1e-9" "json converged"
json_check "$TMP/t.json" "len(j['state']) == len(j['state_names']) and j['state_names'][:3] == ['north_m','east_m','down_m']" "json state"
# Level flight: pitch = alpha; the published trim's alpha is 0.050011 (ours 1e-4 above it, see the reference test).
json_check "$TMP/t.json" "abs(j['pitch_rad'] - j['alpha_rad']) < 1e-12 and abs(j['alpha_rad'] - 0.05001) < 2e-4" "json level"

# A climbing left turn in a wind, coordinated: beta held at 0.
run_cmd "$TMP/turn.json" "$TMP/err.txt" "$UAVDYN" trim aerosonde --airspeed-mps 22 --gamma-deg 3 --radius-m -200 \
  --wind-ned-mps 3 -2 0 --yaw-deg 45 --h-m 250 --json
expect_rc 0 "turn"
json_check "$TMP/turn.json" "j['converged'] and j['beta_rad'] == 0 and j['roll_rad'] < -0.1 and j['radius_m'] == -200" "turn"
json_check "$TMP/turn.json" "abs(j['yaw_rad'] - 0.7853981633974483) < 1e-15 and j['h_m'] == 250" "turn yaw and height"

# Custom: throttle fixed, gamma free.
run_cmd "$TMP/c.json" "$TMP/err.txt" "$UAVDYN" trim aerosonde --airspeed-mps 25 "${BOOK[@]}" --fix throttle=0.8 \
  --free gamma_deg --json
expect_rc 0 "custom"
json_check "$TMP/c.json" "j['converged'] and j['gamma_rad'] > 0.05 and j['throttle'] == 0.8" "custom climbs"

# Failures: exit 1 with the reason; the JSON still comes, with converged false.
run_cmd "$TMP/f.json" "$TMP/err.txt" "$UAVDYN" trim aerosonde --airspeed-mps 8 "${BOOK[@]}" --json
expect_rc 1 "stall"
contains "$TMP/err.txt" "error: the trim did not converge: below the stall speed" "stall"
json_check "$TMP/f.json" "not j['converged']" "stall json"
run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde --airspeed-mps 25 --gamma-deg 30 "${BOOK[@]}"
expect_rc 1 "climb"
contains "$TMP/err.txt" "throttle saturated at its upper limit 1" "climb"
contains "$TMP/f.txt" "NOT CONVERGED" "climb table"

# Bad input.
run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde --fix thrust=1
expect_rc 1 "bad fix"
contains "$TMP/err.txt" "--fix thrust: unknown trim variable 'thrust'" "bad fix"
run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde --fix throttle=0.5
expect_rc 1 "five free"
contains "$TMP/err.txt" "exactly 6 must be" "five free"
run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim no-such-airframe
expect_rc 1 "missing airframe"
contains "$TMP/err.txt" "no-such-airframe" "missing airframe"
run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde --density-kgpm3 -1
expect_rc 1 "bad density"
contains "$TMP/err.txt" "density_kgpm3 = -1: must be finite and > 0" "bad density"

# The old spellings are refused, naming the new ones (usage errors, exit 2; a variable: exit 1).
for pair in "--altitude-m:--h-m" "--heading-deg:--yaw-deg"; do
  old=${pair%%:*} new=${pair#*:}
  run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde "$old" 10
  expect_rc 2 "old $old"
  contains "$TMP/err.txt" "trim: unknown option '$old' (renamed: use '$new')" "old $old"
done
run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" trim aerosonde --fix phi_deg=5
expect_rc 1 "old phi_deg"
contains "$TMP/err.txt" "--fix phi_deg: unknown trim variable 'phi_deg' (renamed: use 'roll_deg')" "old phi_deg"
echo "trim: ok"
