# uavdyn linearize: the JSON's matrices with their names and the named modes; a failed trim
# exits 1. The numbers themselves are checked against the published ones in tests/unit/analysis.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

json_check() {
  /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1" ||
    { head -c 2000 "$1" >&2; fail "$3: $2"; }
}

run_cmd "$TMP/l.json" "$TMP/err.txt" "$UAVDYN" linearize aerosonde --airspeed-mps 25 --density-kgpm3 1.2682 \
  --gravity-mps2 9.81 --json
expect_rc 0 "json"
for part in full longitudinal lateral; do
  json_check "$TMP/l.json" "all(k in j['$part'] for k in ('A','B','state_names','input_names'))" "$part keys"
  json_check "$TMP/l.json" "len(j['$part']['A']) == len(j['$part']['state_names']) == len(j['$part']['B'])" "$part shape"
  json_check "$TMP/l.json" "all(len(r) == len(j['$part']['input_names']) for r in j['$part']['B'])" "$part B columns"
done
json_check "$TMP/l.json" "j['longitudinal']['state_names'] == ['u_mps','w_mps','q_radps','pitch_rad','h_m']" "lon names"
json_check "$TMP/l.json" "j['lateral']['input_names'] == ['aileron_rad','rudder_rad']" "lat inputs"
json_check "$TMP/l.json" "{'short_period','phugoid','roll_subsidence','spiral','dutch_roll'} <= {m['name'] for m in j['modes']}" "named modes"
json_check "$TMP/l.json" "all(k in m for m in j['modes'] for k in ('name','eigenvalue_re','eigenvalue_im','wn_radps','zeta','time_constant_s'))" "mode fields"
# The published short period: wn 11.01 rad/s, zeta 0.443.
json_check "$TMP/l.json" "[m for m in j['modes'] if m['name'] == 'short_period'][0]['wn_radps'] > 10.9" "short period"

run_cmd "$TMP/l.txt" "$TMP/err.txt" "$UAVDYN" linearize zagi --airspeed-mps 15
expect_rc 0 "table"
contains "$TMP/l.txt" "== modes ==" "table"
contains "$TMP/l.txt" "dutch_roll" "table"

run_cmd "$TMP/f.txt" "$TMP/err.txt" "$UAVDYN" linearize aerosonde --airspeed-mps 8
expect_rc 1 "stall"
contains "$TMP/err.txt" "error: the trim did not converge, nothing to linearize about: below the stall speed" "stall"
echo "linearize: ok"
