# uavdyn verify: the table of every shipped reference check (each passes on this build), --json,
# --list, a CASE filter (id, short name, group), an unknown name (usage error 2, did-you-mean), a
# missing or corrupt digest (exit 1, the file and line on stderr, the check's row ERROR), and a
# perturbed reference value (exit 1, FAIL), each on a copy of the data laid out as installed
# (UAVDYN_DATA_DIR/verify/{nesc,reference}). The comparisons themselves are tested in
# tests/reference/test_nesc.cpp and tests/unit/verify/.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"
unset UAVDYN_DATA_DIR

json_check() {
  /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1" ||
    { head -c 3000 "$1" >&2; fail "$3: $2"; }
}

# Every check, from the source tree: one row each, all pass, exit 0.
run_cmd "$TMP/all.txt" "$TMP/err.txt" "$UAVDYN" verify
expect_rc 0 "all checks"
contains "$TMP/all.txt" "verify data (source tree): $SRC/examples/nesc, $SRC/tests/data" "data origin"
grep -qE '^check +reference +worst +tolerance +result +worst quantity$' "$TMP/all.txt" || { cat "$TMP/all.txt" >&2; fail "header"; }
for id in nesc.Atmos_01 nesc.Atmos_05 nesc.Atmos_10 nesc.Atmos_11 nesc.Atmos_13p4 nesc.Atmos_16 atmosphere.us1976_pdas geodesy.wgs84_geographiclib \
  beard_mclain.mavsim_chap4; do
  grep -qE "^$id +.* pass +" "$TMP/all.txt" || { cat "$TMP/all.txt" >&2; fail "a passing row for $id"; }
done
[[ $(grep -cE ' pass +' "$TMP/all.txt") -eq 21 ]] || { cat "$TMP/all.txt" >&2; fail "21 passing rows"; }
# The F-16's closed-loop cases report their known differences (excused, with a reason in the table).
grep -qE '^nesc.Atmos_13p1 +.* pass +.*, [0-9]+ excused\)$' "$TMP/all.txt" || { cat "$TMP/all.txt" >&2; fail "excused count"; }
grep -qE '^nesc.Atmos_11 +.*excused' "$TMP/all.txt" && { cat "$TMP/all.txt" >&2; fail "case 11 excuses nothing"; }
grep -qE '^21 of 21 checks passed \([0-9.]+ s\)$' "$TMP/all.txt" || { cat "$TMP/all.txt" >&2; fail "summary"; }

# --list: the checks without running them.
run_cmd "$TMP/list.txt" "$TMP/err.txt" "$UAVDYN" verify --list
expect_rc 0 "list"
[[ $(wc -l <"$TMP/list.txt") -eq 21 ]] || { cat "$TMP/list.txt" >&2; fail "21 checks listed"; }
contains "$TMP/list.txt" "NESC Atmos_09: eastward cannonball" "list title"

# A filter: a group, a short name (any case) and an id, in the order of the list, each once.
run_cmd "$TMP/f.json" "$TMP/err.txt" "$UAVDYN" verify --json geodesy atmos_02 nesc.Atmos_02 atmosphere
expect_rc 0 "filter"
json_check "$TMP/f.json" "[c['id'] for c in j['checks']] == ['nesc.Atmos_02', 'atmosphere.us1976_pdas', 'geodesy.wgs84_geographiclib']" "filtered ids"
json_check "$TMP/f.json" "j['passed'] is True and j['failed'] == [] and j['data_origin'] == 'source tree'" "json summary"
json_check "$TMP/f.json" "all(set(c) == {'id','reference','quantity','worst','tolerance','compared','failed','excused','passed','error'} for c in j['checks'])" "json fields"
json_check "$TMP/f.json" "all(c['passed'] and c['error'] is None and 0 <= c['worst'] <= c['tolerance'] and c['compared'] > 100 for c in j['checks'])" "json values"

# An unknown name: a usage error with the closest name and the list.
run_cmd "$TMP/o.txt" "$TMP/err.txt" "$UAVDYN" verify Atmos_1
expect_rc 2 "unknown case"
contains "$TMP/err.txt" "error: verify: unknown check 'Atmos_1' (did you mean 'Atmos_01'?); groups: nesc, atmosphere, geodesy, beard_mclain; checks: nesc.Atmos_01," "unknown case"
[[ ! -s $TMP/o.txt ]] || fail "unknown case: nothing on stdout"
run_cmd "$TMP/o.txt" "$TMP/err.txt" "$UAVDYN" verify $'geo\x1b[2Jdesy'
expect_rc 2 "control bytes"
contains "$TMP/err.txt" "unknown check 'geo\\x1b[2Jdesy'" "control bytes escaped"

# A copy of the data laid out as installed, named by UAVDYN_DATA_DIR.
make_copy() {
  rm -rf "$TMP/data"
  mkdir -p "$TMP/data/verify/reference/nesc"
  cp -r "$SRC/examples/nesc" "$TMP/data/verify/nesc"
  cp "$SRC"/tests/data/nesc/Atmos_*_samples.csv "$TMP/data/verify/reference/nesc/"
  cp "$SRC"/tests/data/{us_standard_atmosphere_1976,geodesy_wgs84_geographiclib,beard_mclain_mavsim_chap4}.csv \
    "$TMP/data/verify/reference/"
}
make_copy
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify geodesy Atmos_01
expect_rc 0 "the copy"
contains "$TMP/o.txt" "verify data (UAVDYN_DATA_DIR): $TMP/data/verify/nesc, $TMP/data/verify/reference" "the copy is used"

# A perturbed value: geodesy row 3 (line 5) of the table moved by 1 mm in x, and one tool's
# altitude of Atmos_01 at t = 30 s moved by 1 ft: both checks FAIL, exit 1 (the moved x fails
# the position and the latitude computed back from it: 2 outside).
geo=$TMP/data/verify/reference/geodesy_wgs84_geographiclib.csv
sed -i '5s/^\(-90.000000,0.000000,0.000,\)0.000000000,/\10.001000000,/' "$geo"
grep -q '^-90.000000,0.000000,0.000,0.001000000,' "$geo" || fail "the geodesy table was not perturbed"
atmos=$TMP/data/verify/reference/nesc/Atmos_01_samples.csv
/usr/bin/python3 - "$atmos" <<'PY'
import sys
path = sys.argv[1]
lines = open(path).read().split("\n")
for i, line in enumerate(lines):
    f = line.split(",")
    if len(f) > 7 and f[0] == "30" and f[1] == "altitudeMsl_ft":
        f[7:] = [str(float(v) + 1.0) if v else v for v in f[7:]]
        f[4], f[5] = str(float(f[4]) + 1.0), str(float(f[5]) + 1.0)
        lines[i] = ",".join(f)
        break
else:
    sys.exit("no altitude row at t = 30 s")
open(path, "w").write("\n".join(lines))
PY
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify geodesy Atmos_01 atmosphere
expect_rc 1 "perturbed values"
grep -qE '^geodesy.wgs84_geographiclib .* 0.001 +1e-08 FAIL +ECEF position \(m\) of \(-90.000000, 0.000000, 0.000 m\) \(142 compared, 2 outside\)$' "$TMP/o.txt" ||
  { cat "$TMP/o.txt" >&2; fail "perturbed geodesy row"; }
grep -qE '^nesc.Atmos_01 .* FAIL +altitudeMsl_ft at t = 30 s \(140 compared, 1 outside\)$' "$TMP/o.txt" ||
  { cat "$TMP/o.txt" >&2; fail "perturbed NESC row"; }
grep -qE '^atmosphere.us1976_pdas .* pass ' "$TMP/o.txt" || { cat "$TMP/o.txt" >&2; fail "the other check still passes"; }
contains "$TMP/o.txt" "1 of 3 checks passed" "perturbed summary"
run_cmd "$TMP/o.json" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify --json geodesy Atmos_01
expect_rc 1 "perturbed json"
json_check "$TMP/o.json" "j['passed'] is False and j['failed'] == ['nesc.Atmos_01', 'geodesy.wgs84_geographiclib']" "perturbed json"

# A corrupt digest: the file and the line on stderr, the row ERROR, exit 1; the other checks run.
make_copy
sed -i '7s/^\([^,]*,[^,]*,[^,]*,\)[^,]*/\1abc/' "$TMP/data/verify/reference/nesc/Atmos_03_samples.csv"
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify Atmos_03 geodesy
expect_rc 1 "corrupt digest"
contains "$TMP/err.txt" "error: nesc.Atmos_03: $TMP/data/verify/reference/nesc/Atmos_03_samples.csv:7: mean = 'abc': not a finite number" "corrupt digest message"
grep -qE '^nesc.Atmos_03 .* ERROR ' "$TMP/o.txt" || { cat "$TMP/o.txt" >&2; fail "corrupt digest row"; }
grep -qE '^geodesy.wgs84_geographiclib .* pass ' "$TMP/o.txt" || { cat "$TMP/o.txt" >&2; fail "geodesy after a corrupt digest"; }
# A row cut short, and a NaN.
printf '1,2,3\n' >>"$TMP/data/verify/reference/geodesy_wgs84_geographiclib.csv"
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify geodesy
expect_rc 1 "short row"
contains "$TMP/err.txt" "geodesy_wgs84_geographiclib.csv:39: 3 fields, the header has 6" "short row"
make_copy
sed -i '3s/^0.000000,/nan,/' "$TMP/data/verify/reference/geodesy_wgs84_geographiclib.csv"
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify geodesy
expect_rc 1 "nan"
contains "$TMP/err.txt" "geodesy_wgs84_geographiclib.csv:3: lat_deg = 'nan': not a finite number" "nan"

# A missing digest, and a folder in the place of one.
make_copy
rm "$TMP/data/verify/reference/beard_mclain_mavsim_chap4.csv"
mkdir "$TMP/data/verify/reference/us_standard_atmosphere_1976.csv.d"
rm "$TMP/data/verify/reference/us_standard_atmosphere_1976.csv"
mv "$TMP/data/verify/reference/us_standard_atmosphere_1976.csv.d" "$TMP/data/verify/reference/us_standard_atmosphere_1976.csv"
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify beard_mclain atmosphere
expect_rc 1 "missing digest"
contains "$TMP/err.txt" "error: beard_mclain.mavsim_chap4: $TMP/data/verify/reference/beard_mclain_mavsim_chap4.csv: cannot be read (file not found)" "missing digest"
contains "$TMP/err.txt" "error: atmosphere.us1976_pdas: $TMP/data/verify/reference/us_standard_atmosphere_1976.csv: cannot be read (not a regular file)" "folder digest"
contains "$TMP/o.txt" "0 of 2 checks passed" "missing summary"
# A missing scenario of the NESC data.
make_copy
rm "$TMP/data/verify/nesc/atmos_04_dropped_sphere_round_nonrotating.yaml"
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/data" "$UAVDYN" verify Atmos_04
expect_rc 1 "missing scenario"
contains "$TMP/err.txt" "error: nesc.Atmos_04: " "missing scenario"
contains "$TMP/err.txt" "atmos_04_dropped_sphere_round_nonrotating.yaml" "missing scenario names it"

# UAVDYN_DATA_DIR without a verify folder: the next place (here the source tree), as for airframes.
run_cmd "$TMP/o.txt" "$TMP/err.txt" env UAVDYN_DATA_DIR="$TMP/nowhere" "$UAVDYN" verify geodesy
expect_rc 0 "fall through"
contains "$TMP/o.txt" "verify data (source tree)" "fall through"
echo "verify: ok"
