# uavdyn sim on bad input: each error names the file, the line and the key, exits non-zero, and
# leaves no output file behind.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

base="$SRC/examples/nesc/atmos_06_dropped_sphere_ellipsoidal.yaml"
mkdir -p "$TMP/vehicles"
cp "$SRC/examples/nesc/vehicles/"*.yaml "$TMP/vehicles/"

# expect_config_error NAME SED_SCRIPT TEXT: edits the scenario with SED_SCRIPT, runs sim, and
# expects exit 1, an 'error: FILE:LINE:' message containing TEXT, and no CSV.
expect_config_error() {
  local name=$1 script=$2 text=$3
  sed -e "$script" "$base" >"$TMP/$name.yaml"
  run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/$name.yaml" -o "$TMP/$name.csv"
  expect_rc 1 "$name"
  grep -qE "^error: $TMP/$name.yaml:[0-9]+: " "$TMP/err.txt" || { cat "$TMP/err.txt" >&2; fail "$name: no file:line"; }
  contains "$TMP/err.txt" "$text" "$name"
  compgen -G "$TMP/$name.csv*" >/dev/null && fail "$name left an output file"; true
}

expect_config_error misspelt 's/duration_s:/duraton_s:/' "unknown key 'duraton_s' in simulation (did you mean 'duration_s'?)"
expect_config_error negative_step 's/step_s: .*/step_s: -1/' "simulation.step_s = -1: must be finite and > 0"
expect_config_error nan_duration 's/duration_s: .*/duration_s: .nan/' "simulation.duration_s"
expect_config_error wrong_type 's/duration_s: .*/duration_s: thirty/' "simulation.duration_s"
expect_config_error bad_enum 's/integrator: dp45/integrator: euler/' "integrator"
expect_config_error missing_key '/duration_s:/d' "missing required key 'simulation.duration_s'"

# A vehicle with a negative mass: the error names the vehicle file, its line and the key.
sed -e 's/^mass_kg: .*/mass_kg: -1/' "$SRC/examples/nesc/vehicles/sphere.yaml" >"$TMP/vehicles/sphere.yaml"
cp "$base" "$TMP/neg_mass.yaml"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/neg_mass.yaml" -o "$TMP/neg_mass.csv"
expect_rc 1 "negative mass"
contains "$TMP/err.txt" "sphere.yaml:" "negative mass"
contains "$TMP/err.txt" "mass_kg = -1: must be finite and > 0" "negative mass"
[[ ! -e $TMP/neg_mass.csv ]] || fail "negative mass left an output file"

# Malformed YAML.
printf 'simulation: [unclosed\n' >"$TMP/malformed.yaml"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/malformed.yaml" -o "$TMP/m.csv"
expect_rc 1 "malformed"
contains "$TMP/err.txt" "malformed YAML" "malformed"

# A missing scenario file is a usage error; an output file that cannot be written is a runtime error.
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/none.yaml" -o "$TMP/x.csv"
expect_rc 2 "missing scenario"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$base" -o "$TMP/no/such/dir/x.csv"
expect_rc 1 "unwritable output"
contains "$TMP/err.txt" "cannot write the output file" "unwritable output"
contains "$TMP/err.txt" "No such file or directory" "unwritable output"
# A single huge RK4 step "completed" with an absurd state: now refused before the run, with the mode
# that limits the step (the Aerosonde's actuators, time constant 0.02 s: RK4 is stable below
# 2.785 x 0.02 = 0.0557 s).
sed -e 's/step_s: .*/step_s: 10/' -e 's/rate_hz: .*/rate_hz: 0.01/' \
  "$SRC/examples/aerosonde/doublet_in_turbulence.yaml" >"$TMP/huge_step.yaml"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/huge_step.yaml" -o "$TMP/huge_step.csv"
expect_rc 1 "huge step"
contains "$TMP/err.txt" "simulation.step_s = 10: too large for RK4 with this model" "huge step"
contains "$TMP/err.txt" "the largest stable step is 0.0557 s" "huge step"
compgen -G "$TMP/huge_step.csv*" >/dev/null && fail "huge step left an output file"
# Turbulence with the adaptive integrator: an error at the integrator's line, before the run.
sed -e 's/integrator: rk4/integrator: dp45/' "$SRC/examples/aerosonde/doublet_in_turbulence.yaml" >"$TMP/dp45_turb.yaml"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/dp45_turb.yaml" -o "$TMP/dp45_turb.csv"
expect_rc 1 "turbulence with dp45"
grep -qE "^error: $TMP/dp45_turb.yaml:[0-9]+: simulation.integrator = dp45: turbulence needs the fixed-step rk4" \
  "$TMP/err.txt" || { cat "$TMP/err.txt" >&2; fail "turbulence with dp45: no file:line"; }
# An old key of initial.trim names the new one (one spelling: yaw, not heading).
sed -e 's/yaw_deg: 0/heading_deg: 0/' "$SRC/examples/aerosonde/doublet_in_turbulence.yaml" >"$TMP/old_key.yaml"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$TMP/old_key.yaml" --no-output
expect_rc 1 "old key"
contains "$TMP/err.txt" "unknown key 'heading_deg' in initial.trim (renamed: use 'yaw_deg')" "old key"
# --settings-json: the resolved settings, without flying.
run_cmd "$TMP/settings.json" "$TMP/err.txt" "$UAVDYN" sim "$SRC/examples/aerosonde/doublet_in_turbulence.yaml" \
  --settings-json
expect_rc 0 "settings json"
/usr/bin/python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
t = j['initial']['trim']
assert list(j)[:3] == ['file', 'vehicle', 'earth'], list(j)
assert t['h_m'] == 300 and t['yaw_rad'] == 0 and t['radius_m'] is None and t['held']['airspeed_mps'] == 25, t
assert j['turbulence'] is True and j['simulation']['integrator'] in ('rk4', 'dp45'), j
assert j['loop'] == {'autopilot': None, 'mission': None, 'sensors': False} and j['controller'] is None, j
" "$TMP/settings.json" || { cat "$TMP/settings.json" >&2; fail "settings json"; }
# The loop's sections and a DAVE-ML controller, as the files write them.
run_cmd "$TMP/mission.json" "$TMP/err.txt" "$UAVDYN" sim "$SRC/examples/aerosonde/waypoint_mission.yaml" --settings-json
expect_rc 0 "settings json, mission"
run_cmd "$TMP/f16.json" "$TMP/err.txt" "$UAVDYN" sim "$SRC/examples/nesc/atmos_13p1_f16_altitude_change.yaml" \
  --settings-json
expect_rc 0 "settings json, controller"
/usr/bin/python3 -c "
import json, sys
m = json.load(open(sys.argv[1]))['loop']
assert m['autopilot'] == {'input': 'truth'} and m['sensors'] is True, m
assert m['mission'] == {'waypoints': 5, 'command_schedule': False, 'airspeed_mps': 25}, m
c = json.load(open(sys.argv[2]))['controller']
assert c['file'].endswith('vehicles/F16_S119/F16_control.dml') and c['period_s'] == 0, c
assert c['set']['altitudeMslCommand'] == 10013 and c['set']['autopilotOn_disc'] == 1 and len(c['set']) == 10, c
assert c['commands'] == [{'t_s': 5, 'variable': 'altitudeMslCommand', 'value': 10113, 'change': False}], c
assert c['trim'] == {'inputs': ['trimmedPilotControl_throttle', 'trimmedPilotControl_long']}, c
" "$TMP/mission.json" "$TMP/f16.json" || { cat "$TMP/mission.json" "$TMP/f16.json" >&2; fail "settings json, loop"; }
# No output named at all.
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" sim "$base"
expect_rc 2 "no output"
echo "ok"
