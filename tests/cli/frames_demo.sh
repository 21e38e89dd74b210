# frames-demo runs on its built-in scenario and on the bundled examples/frames/demo.txt, gives the
# same report for both, and its numbers agree with values computed here from the scenario.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

demo=$SRC/examples/frames/demo.txt
[[ -f $demo ]] || fail "missing $demo"

run_cmd "$TMP/builtin.txt" "$TMP/err.txt" "$UAVDYN" frames-demo
expect_rc 0 "frames-demo"
[[ ! -s $TMP/err.txt ]] || fail "frames-demo wrote to stderr: $(cat "$TMP/err.txt")"
run_cmd "$TMP/file.txt" "$TMP/err.txt" "$UAVDYN" frames-demo "$demo"
expect_rc 0 "frames-demo $demo"
# same report apart from the first line, which names the source
diff <(tail -n +2 "$TMP/builtin.txt") <(tail -n +2 "$TMP/file.txt") >&2 ||
  fail "the built-in scenario differs from $demo"

report=$TMP/file.txt
for text in p_EoNo_E p_EoP_E p_NoP_N "round trip" "airspeed V_a" alpha beta "course chi" \
  "crab" "flight-path angle gamma"; do
  contains "$report" "$text" "frames-demo report"
done

# every waypoint of the file is in the report
awk '$1 == "waypoint" { print $2 }' "$demo" | while read -r name; do
  grep -q "^  $name: " "$report" || fail "waypoint $name missing from the report"
done
# the waypoint at the origin is NED (0, 0, 0)
grep -A2 "^  origin: " "$report" | grep -qF "p_NoP_N = (0.000, 0.000, 0.000) m" ||
  fail "the waypoint at the origin is not at NED (0, 0, 0)"
# round-trip errors below 1e-6 m
awk '/round trip:/ { for (i = 1; i <= NF; i++) if ($i ~ /e[-+][0-9]+$/ && $i + 0 > 1e-6) { print; bad = 1 } }
     END { exit bad }' "$report" || fail "round-trip error above 1e-6 m"

# airspeed = |v_NB_N - v_NA_N| and ground speed = |v_NB_N|, from the file's numbers
want=$(awk '$1 == "ground_velocity_mps" { gn = $2; ge = $3; gd = $4 }
            $1 == "wind_mps" { wn = $2; we = $3; wd = $4 }
            END { printf "%.3f %.3f", sqrt((gn - wn)^2 + (ge - we)^2 + (gd - wd)^2), sqrt(gn^2 + ge^2 + gd^2) }' "$demo")
read -r want_va want_vg <<<"$want"
contains "$report" "airspeed V_a = $want_va m/s" "frames-demo airspeed"
contains "$report" "ground speed $want_vg m/s" "frames-demo ground speed"

# the ECEF of each waypoint agrees with geo2ecef to the printed 1 mm
awk '$1 == "waypoint" { print $3, $4, $5 }' "$demo" | "$UAVDYN" geo2ecef |
  awk '{ printf "(%.3f, %.3f, %.3f)\n", $1, $2, $3 }' >"$TMP/ecef_want.txt"
grep -o "p_EoP_E = ([^)]*)" "$report" | sed 's/p_EoP_E = //' >"$TMP/ecef_got.txt"
diff "$TMP/ecef_got.txt" "$TMP/ecef_want.txt" >&2 || fail "frames-demo ECEF differs from geo2ecef"

# a missing file is a usage error (exit 2), as for sim
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" frames-demo "$TMP/no-such-file.txt"
expect_rc 2 "frames-demo on a missing file"
contains "$TMP/err.txt" "error: frames-demo: file: $TMP/no-such-file.txt: file not found" "frames-demo on a missing file"
# bad scenarios: exit 1 with "error:" naming the file and line
grep -v '^wind_mps' "$demo" >"$TMP/no_wind.txt"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" frames-demo "$TMP/no_wind.txt"
expect_rc 1 "frames-demo without wind"
contains "$TMP/err.txt" "error: $TMP/no_wind.txt: wind_mps missing" "frames-demo without wind"
{ cat "$demo"; echo "origin 91 0 0"; } >"$TMP/bad_origin.txt"
line=$(wc -l <"$TMP/bad_origin.txt")
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" frames-demo "$TMP/bad_origin.txt"
expect_rc 1 "frames-demo with a bad origin"
contains "$TMP/err.txt" "error: $TMP/bad_origin.txt:$line: origin: latitude 91" "frames-demo with a bad origin"
{ cat "$demo"; echo "speed_kt 3"; } >"$TMP/bad_key.txt"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" frames-demo "$TMP/bad_key.txt"
expect_rc 1 "frames-demo with an unknown key"
contains "$TMP/err.txt" "unknown key 'speed_kt'" "frames-demo with an unknown key"
echo "ok"
