# uavdyn mc across MPI ranks (added to CTest only when the CLI is built with MPI): runs.csv and
# summary.json of `mpirun -n 2` and of `mpirun -n 3` (uneven blocks, --first) are byte for byte
# those of one threaded process, except the three timing keys of summary.json (wall_s,
# runs_per_s, aircraft_steps_per_s), and so is the --trajectories HDF5 file; a bad scenario is one
# message and a nonzero exit; SIGTERM on one rank leaves the results so far, marked incomplete.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

MPIEXEC=${UAVDYN_MPIEXEC:-mpirun}
command -v "$MPIEXEC" >/dev/null || fail "no $MPIEXEC (apt-get install openmpi-bin)"
# One machine, no network needed: shared memory and self only (docs/mpi.md). Open MPI's
# single-copy (CMA) transfer needs ptrace rights that containers often lack: plain copies.
export OMPI_MCA_btl=self,vader
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1
# Open MPI looks for ssh or rsh at start-up even for ranks on this machine only; a fresh Debian
# without openssh-client would fail there. No remote daemon is started, so the agent is never run.
export OMPI_MCA_plm_rsh_agent=false
mpi() { # mpi R ARGS...: R ranks of uavdyn on this machine (as root: --allow-run-as-root)
  local r=$1
  shift
  # Under the sanitizer preset, LeakSanitizer reports Open MPI's own allocations that MPI_Finalize
  # does not free (most in its dlopened components, unnamed in the report, so a suppression file
  # cannot name them): leak detection is off for the ranks only; the rest of the suite, the
  # threaded runs below included, keeps it.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    timeout 60 "$MPIEXEC" -n "$r" --allow-run-as-root --oversubscribe "$UAVDYN" "$@"
}

cat >"$TMP/drop.yaml" <<'YAML'
vehicle:
  name: point mass
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.1, Izz: 0.1}
  reference: {area_m2: 0.01, span_m: 0.1, chord_m: 0.1}
  aerodynamics: {model: constant, C_D: 0.02}
earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.225}
initial:
  position: {north_m: 0, east_m: 0, down_m: -20}
  velocity: {ned_mps: [10, 0, 0]}
simulation: {duration_s: 3, integrator: rk4, step_s: 0.01}
output: {rate_hz: 10}
monte_carlo:
  runs: 9
  seed: 11
  dispersions:
    - {path: initial.position.down_m, distribution: uniform, low: -40, high: -5}
    - {path: "initial.velocity.ned_mps[1]", distribution: normal, mean: 0, sigma: 2}
YAML

# summary.json without its timing lines (the only keys that may differ between runs).
untimed() { grep -v -E '^  "(wall_s|runs_per_s|aircraft_steps_per_s)": ' "$1"; }
same_output() { # same_output ONE_PROCESS_DIR MPI_DIR
  cmp "$1/runs.csv" "$2/runs.csv" || fail "runs.csv of $2 differs from $1: $(diff "$1/runs.csv" "$2/runs.csv" | head -5)"
  diff <(untimed "$1/summary.json") <(untimed "$2/summary.json") ||
    fail "summary.json of $2 differs from $1 beyond wall_s, runs_per_s, aircraft_steps_per_s"
  [[ $(diff "$1/summary.json" "$2/summary.json" | grep -c '^[<>]') -le 6 ]] ||
    fail "more than the three timing lines differ"
}

# 2 ranks of 1 thread against one process of 2 threads (summary's threads: 2 in both).
"$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/one" --threads 2 --quiet
run_cmd "$TMP/out" "$TMP/err" mpi 2 mc "$TMP/drop.yaml" -o "$TMP/two" --threads 1 --quiet </dev/null
[[ $RC == 0 ]] || fail "mpirun -n 2 exited $RC: $(cat "$TMP/err")"
[[ $(grep -c -v '^#' "$TMP/two/runs.csv") == 10 ]] || fail "expected a header and 9 rows"
tail -1 "$TMP/two/runs.csv" | grep -q '^# status: complete: 9 runs$' || fail "status: $(tail -1 "$TMP/two/runs.csv")"
same_output "$TMP/one" "$TMP/two"

# Uneven blocks (7 runs on 3 ranks: 2, 2, 3) from --first 2, against 3 threads in one process.
"$UAVDYN" mc "$TMP/drop.yaml" -o "$TMP/one3" --first 2 --runs 7 --threads 3 --quiet
run_cmd "$TMP/out" "$TMP/err" mpi 3 mc "$TMP/drop.yaml" -o "$TMP/three" --first 2 --runs 7 --threads 1 --quiet </dev/null
[[ $RC == 0 ]] || fail "mpirun -n 3 exited $RC: $(cat "$TMP/err")"
same_output "$TMP/one3" "$TMP/three"

# Saved trajectories (--trajectories): rank 0 writes the HDF5 file of one process byte for byte
# (the file carries no times, so files made at different moments compare), with saved runs on
# both sides of the ranks' block boundary (every 2nd run of 9: 0, 2 | 4, 6, 8); a bad column is
# one message and exit 2 before any run.
traj() { # traj DIR FILE ARGS...: the trajectory options of these cases
  local d=$1 f=$2
  shift 2
  echo "$@" -o "$d" --trajectories "$f" --trajectory-columns h_m,v_down_mps --trajectory-every 2 \
    --trajectory-every-run 2 --quiet
}
# shellcheck disable=SC2046
run_cmd "$TMP/out" "$TMP/err" "$UAVDYN" mc "$TMP/drop.yaml" $(traj "$TMP/onet" "$TMP/one.h5" --threads 2) </dev/null
if grep -q 'built without HDF5' "$TMP/err"; then
  echo "(built without HDF5: no trajectory case)"
else
  [[ $RC == 0 ]] || fail "one process with --trajectories exited $RC: $(cat "$TMP/err")"
  # shellcheck disable=SC2046
  run_cmd "$TMP/out" "$TMP/err" mpi 2 mc "$TMP/drop.yaml" $(traj "$TMP/twot" "$TMP/two.h5" --threads 1) </dev/null
  [[ $RC == 0 ]] || fail "mpirun -n 2 with --trajectories exited $RC: $(cat "$TMP/err")"
  cmp "$TMP/one.h5" "$TMP/two.h5" || fail "the trajectory file of 2 ranks differs from one process's"
  same_output "$TMP/onet" "$TMP/twot"
  # What the file holds, read independently of uavdyn (when h5py is there): runs 0, 2, 4, 6, 8.
  if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
    /usr/bin/python3 - "$TMP/two.h5" <<'PY' || fail "the 2-rank trajectory file's content"
import sys
import h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    assert list(f["run"][:]) == [0, 2, 4, 6, 8], f["run"][:]
    assert f.attrs["first"] == 0 and f.attrs["runs_requested"] == 9 and f.attrs["complete"] == 1
    assert [str(c) for c in f["trajectories"].attrs["columns"]] == ["time_s", "h_m", "v_down_mps"]
    t, n = f["trajectories"][:], f["samples"][:]
    assert t.shape == (5, n.max(), 3) and (n >= 3).all(), (t.shape, n)
    for i in range(5):  # every 2nd sample of the 10 Hz log: 0.2 s apart until the ground contact
        np.testing.assert_allclose(t[i, : n[i] - 1, 0], 0.2 * np.arange(n[i] - 1), rtol=0, atol=1e-12)
PY
  fi
  run_cmd "$TMP/out" "$TMP/err" mpi 2 mc "$TMP/drop.yaml" -o "$TMP/badt" --trajectories "$TMP/bad.h5" \
    --trajectory-columns h_mm --quiet </dev/null
  [[ $RC == 2 ]] || fail "a bad trajectory column exited $RC under mpirun"
  [[ $(grep -c "^error: trajectories: column 'h_mm' is not a log column (did you mean 'h_m'?)" "$TMP/err") == 1 ]] ||
    fail "expected the column error once: $(cat "$TMP/err")"
  [[ ! -e $TMP/badt && ! -e $TMP/bad.h5 ]] || fail "a bad trajectory column left outputs"
fi

# A bad scenario: the usual message once (rank 0), a nonzero exit, no output folder.
sed 's/distribution: uniform/distribution: unifrm/' "$TMP/drop.yaml" >"$TMP/bad.yaml"
run_cmd "$TMP/out" "$TMP/err" mpi 2 mc "$TMP/bad.yaml" -o "$TMP/bad" </dev/null
[[ $RC != 0 ]] || fail "a bad scenario exited 0"
[[ $(grep -c '^error: .*bad.yaml:[0-9]*: monte_carlo.dispersions\[0\].distribution = unifrm' "$TMP/err") == 1 ]] ||
  fail "expected the error once: $(cat "$TMP/err")"
[[ ! -e $TMP/bad ]] || fail "a bad scenario made its output folder"

# SIGTERM on one rank alone stops both ranks; rank 0 writes what ended, marked incomplete.
mpi 2 mc "$TMP/drop.yaml" -o "$TMP/stop" --runs 100000 --threads 1 --quiet >"$TMP/out" 2>"$TMP/err" &
launcher=$!
ranks=""
for _ in $(seq 100); do
  ranks=$(pgrep -f "^$UAVDYN mc $TMP/drop.yaml -o $TMP/stop " || true)
  [[ $(wc -w <<<"$ranks") == 2 ]] && break
  sleep 0.1
done
[[ $(wc -w <<<"$ranks") == 2 ]] || fail "did not find the 2 ranks"
# Rank 0 makes the folder after a collective that both ranks reach with their handlers in place
# (under the sanitizer MPI_Init alone can take longer than a fixed sleep).
for _ in $(seq 300); do [[ -d $TMP/stop ]] && break; sleep 0.1; done
[[ -d $TMP/stop ]] || fail "the ranks did not start the runs in 30 s"
sleep 0.5
kill -TERM "$(sort -n <<<"$ranks" | tail -1)"
RC=0
wait $launcher || RC=$?
[[ $RC != 0 ]] || fail "a stopped ensemble exited 0"
[[ -f $TMP/stop/runs.csv.partial && -f $TMP/stop/summary.json.partial ]] || fail "no partial results: $(cat "$TMP/err")"
grep -q '^# status: incomplete: [0-9]* of 100000 runs ended$' "$TMP/stop/runs.csv.partial" ||
  fail "status: $(tail -1 "$TMP/stop/runs.csv.partial")"
grep -q '"complete": false' "$TMP/stop/summary.json.partial" || fail "summary not marked incomplete"
echo "ok"
