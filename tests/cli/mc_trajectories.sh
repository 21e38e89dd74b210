# uavdyn mc --trajectories: the HDF5 layout (docs/scenario_format.md, "Monte Carlo: saved
# trajectories") read with h5py; run 2's saved samples equal bit for bit the log of a plain
# `uavdyn sim` of its draw and seed; every k-th sample and every m-th run; bad columns, paths and
# too-large files refused before any run; SIGINT leaves only FILE.partial marked incomplete.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

PY=
for p in python3 /usr/bin/python3; do
  if command -v "$p" >/dev/null && "$p" -c 'import h5py, numpy' 2>/dev/null; then PY=$p; break; fi
done

# Base seed 5: run 2's turbulence seed is 8685252407396964; a plain `uavdyn sim` flies it with that
# simulation.seed (any 64-bit seed of runs.csv can be given there).
cat >"$TMP/drop.yaml" <<'YAML'
vehicle:
  name: point mass
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.1, Izz: 0.1}
  reference: {area_m2: 0.01, span_m: 0.1, chord_m: 0.1}
  aerodynamics: {model: constant, C_D: 0.0}
earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.225}
turbulence:
  model: dryden
  direct: {L_u_m: 200, L_v_m: 200, L_w_m: 50, sigma_u_mps: 1.06, sigma_v_mps: 1.06, sigma_w_mps: 0.7}
  wingspan_m: 10
initial:
  position: {north_m: 0, east_m: 0, down_m: -20}
  velocity: {ned_mps: [10, 0, 0]}
simulation: {duration_s: 3, integrator: rk4, step_s: 0.01}
output: {rate_hz: 20}
monte_carlo:
  runs: 4
  seed: 5
  dispersions:
    - {path: initial.position.down_m, distribution: uniform, low: -40, high: -30}
YAML

run_cmd "$TMP/out" "$TMP/err" "$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/mc" --trajectories "$TMP/t.h5" \
  --trajectory-columns h_m,gust_u_mps,gust_w_mps,v_down_mps -q </dev/null
if grep -q 'built without HDF5' "$TMP/err"; then
  [[ $RC == 1 ]] || fail "without HDF5: exit $RC"
  echo "ok (built without HDF5: --trajectories refused)"
  exit 0
fi
[[ $RC == 0 ]] || fail "mc --trajectories exited $RC: $(cat "$TMP/err")"
[[ -f $TMP/t.h5 ]] || fail "no trajectory file"
ls "$TMP" | grep -q partial && fail "a .partial file was left: $(ls "$TMP")"

# Run 2 flown alone: its drawn height (runs.csv, shortest round-trip form) and its seed.
read -r seed down < <(awk -F, '$1 == "2" {print $2, $3}' "$TMP/mc/runs.csv")
[[ $seed == 8685252407396964 ]] || fail "run 2's seed is $seed"
sed -e "s/down_m: -20}/down_m: $down}/" -e "s/step_s: 0.01}/step_s: 0.01, seed: $seed}/" "$TMP/drop.yaml" >"$TMP/run2.yaml"
"$UAVDYN" sim "$TMP/run2.yaml" -o "$TMP/run2.csv" -q

# The file carries no creation or modification times: the same ensemble flown again a second
# later, on another number of threads, gives the same bytes.
sleep 1.1
"$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/mc_again" --trajectories "$TMP/t_again.h5" --threads 1 \
  --trajectory-columns h_m,gust_u_mps,gust_w_mps,v_down_mps -q </dev/null || fail "mc again"
cmp "$TMP/t.h5" "$TMP/t_again.h5" || fail "the same ensemble wrote a different trajectory file"

[[ -n $PY ]] || fail "no python3 with h5py and numpy (Debian: python3-h5py, scripts/install-deps.sh)"
"$PY" - "$TMP" <<'PY' || fail "the trajectory file disagrees with the layout or with uavdyn sim"
import csv, sys
import h5py, numpy as np
d = sys.argv[1]
with h5py.File(d + "/t.h5", "r") as f:
    assert f.attrs["format"] == "uavdyn-trajectories 1", dict(f.attrs)
    assert f.attrs["complete"] == 1 and f.attrs["first"] == 0 and f.attrs["runs_requested"] == 4
    assert f.attrs["every_sample"] == 1 and f.attrs["every_run"] == 1 and f.attrs["base_seed"] == 5
    t = f["trajectories"]
    cols = list(t.attrs["columns"])
    assert cols == ["time_s", "h_m", "gust_u_mps", "gust_w_mps", "v_down_mps"], cols
    assert t.dtype == np.float64 and t.shape[0] == 4 and t.shape[2] == 5, t.shape
    np.testing.assert_array_equal(f["run"][:], [0, 1, 2, 3])
    n = f["samples"][:]
    assert t.shape[1] == n.max()
    cube = t[:]
rows = [r for r in csv.DictReader(l for l in open(d + "/run2.csv") if not l.startswith("#"))]
sim = np.array([[float(r[c]) for c in cols] for r in rows])
assert n[2] == len(sim), (n[2], len(sim))
assert cube[2, : n[2]].tobytes() == sim.tobytes(), "run 2 differs from uavdyn sim"  # bit for bit
assert np.isnan(cube[2, n[2]:]).all()  # NaN past the run's end
for i in range(4):  # each run's last sample is its ground contact (runs.csv t_end_s)
    assert abs(cube[i, n[i] - 1, 1]) < 1e-6, cube[i, n[i] - 1]
assert np.std(cube[2, : n[2], 2]) > 0.01  # the turbulence is there
PY

# The file inside a new OUT_DIR (made before the file is opened).
"$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/inside" --runs 1 --trajectories "$TMP/inside/t.h5" -q
[[ -f $TMP/inside/t.h5 && -f $TMP/inside/runs.csv ]] || fail "--trajectories OUT_DIR/t.h5: $(ls -A "$TMP/inside")"

# Every 3rd sample of the runs with an even index, in the slice of runs 1 to 4: runs 2 and 4.
"$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/mc2" --first 1 --runs 4 --trajectories "$TMP/t2.h5" \
  --trajectory-columns h_m --trajectory-every 3 --trajectory-every-run 2 -q
"$PY" - "$TMP" <<'PY' || fail "every 3rd sample of every 2nd run"
import sys
import h5py, numpy as np
d = sys.argv[1]
with h5py.File(d + "/t.h5") as a, h5py.File(d + "/t2.h5") as b:
    np.testing.assert_array_equal(b["run"][:], [2, 4])
    assert b.attrs["every_sample"] == 3 and b.attrs["every_run"] == 2 and b.attrs["first"] == 1
    full = a["trajectories"][2, : a["samples"][2], :2]
    part = b["trajectories"][0, : b["samples"][0], :]
    assert part.tobytes() == full[::3].tobytes()  # the same run, every 3rd sample, in any slice
PY

# Refused before any run (no OUT_DIR left, no trajectory file): a bad column (usage error, with a
# suggestion), a directory, a missing folder, the scenario itself, runs.csv of OUT_DIR, a bad k.
expect_refused() {
  local want=$1 pattern=$2
  shift 2
  rm -rf "$TMP/r"
  run_cmd "$TMP/out" "$TMP/err" "$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/r" -q "$@" </dev/null
  [[ $RC == "$want" ]] || fail "$*: exit $RC, expected $want: $(cat "$TMP/err")"
  grep -q "^error:.*$pattern" "$TMP/err" || fail "$*: message $(cat "$TMP/err")"
  [[ ! -e $TMP/r ]] || fail "$*: OUT_DIR was made: $(ls -A "$TMP/r")"
}
expect_refused 2 "trajectories: column 'h_mm' is not a log column (did you mean 'h_m'?)" --trajectories "$TMP/x.h5" --trajectory-columns h_mm
[[ ! -e $TMP/x.h5 ]] || fail "bad column: a trajectory file was written"
mkdir -p "$TMP/folder"
expect_refused 1 "is a directory" --trajectories "$TMP/folder"
expect_refused 1 "No such file or directory" --trajectories "$TMP/missing/t.h5"
expect_refused 1 "drop.yaml" --trajectories "$TMP/drop.yaml"
expect_refused 2 "is OUT_DIR's runs.csv" --trajectories "$TMP/r/runs.csv"
expect_refused 2 "" --trajectories "$TMP/x.h5" --trajectory-every 0
expect_refused 2 "" --trajectories "$TMP/x.h5" --trajectory-every-run -1
# Too large: 10^6 runs x 62 samples x 6 columns x 8 bytes is 2.98e9 bytes > 2^30.
expect_refused 1 "more than the 1.074e+09 bytes a trajectory file may hold" --trajectories "$TMP/x.h5" \
  --runs 1000000 --trajectory-columns h_m,north_m,east_m,gust_u_mps,gust_w_mps
[[ ! -e $TMP/x.h5 ]] || fail "too large: a trajectory file was written"
head -1 "$TMP/drop.yaml" | grep -q '^vehicle:' || fail "the scenario was overwritten"

# SIGINT mid-ensemble: t.h5 is not written, t.h5.partial says complete = 0 and holds the runs that ended.
# 200 runs of 600,000 steps (60 s at 0.1 ms): about a minute in a Release build, so that the signal,
# at most 11 s after the start, comes mid-ensemble (at 0.5 ms a step the 200 runs took 11 s in
# session 15, and the signal came after the end).
sed -e 's/duration_s: 3,/duration_s: 60,/' -e 's/step_s: 0.01}/step_s: 0.0001}/' -e 's/runs: 4/runs: 200/' \
  -e 's/down_m: -20}/down_m: -20000}/' \
  -e 's/low: -40, high: -30/low: -20000, high: -19000/' "$TMP/drop.yaml" >"$TMP/long.yaml"
"$UAVDYN" mc "$TMP/long.yaml" -o "$TMP/mc3" --threads 1 --trajectories "$TMP/t3.h5" --trajectory-columns h_m -q \
  </dev/null 2>"$TMP/err3" &
pid=$!
for _ in $(seq 100); do sleep 0.1; [[ -f $TMP/mc3/runs.csv ]] && break; done  # the folder is made before the runs
sleep 1
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
[[ $rc == 130 ]] || fail "SIGINT: exit $rc, expected 130: $(cat "$TMP/err3")"
[[ ! -e $TMP/t3.h5 ]] || fail "SIGINT: t3.h5 looks complete"
[[ -f $TMP/t3.h5.partial ]] || fail "SIGINT: no t3.h5.partial: $(cat "$TMP/err3")"
grep -q 'trajectories so far are in .*t3.h5.partial (marked incomplete)' "$TMP/err3" || fail "SIGINT: $(cat "$TMP/err3")"
"$PY" - "$TMP" <<'PY' || fail "SIGINT: the partial trajectory file"
import json, sys
import h5py
d = sys.argv[1]
s = json.load(open(d + "/mc3/summary.json.partial"))
with h5py.File(d + "/t3.h5.partial") as f:
    assert f.attrs["complete"] == 0 and f.attrs["runs_requested"] == 200
    assert len(f["run"]) <= s["runs_ended"] < 200, (len(f["run"]), s["runs_ended"])
PY
echo ok
