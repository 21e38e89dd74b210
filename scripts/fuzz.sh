#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`, clang-14 with ASan and UBSan) and runs them over
# their seed corpora (docs/fuzzing.md).
#
#   scripts/fuzz.sh [-t SECONDS | -r RUNS] [-s SECONDS] [-o OUT_DIR] [-j JOBS] [-f] [-n] [TARGET...]
#
#   -t SECONDS  run each target for this long (default 60)
#   -r RUNS     run each target for this many executions instead (e.g. 1000000)
#   -s SECONDS  the most one input may take before it counts as a hang (default 1; CI gives 10,
#               because on a shared machine an input of 20 ms has passed 1 s of wall time)
#   -o OUT_DIR  where crashes, slow inputs and the grown corpora go (default: a new folder under
#               ${TMPDIR:-/tmp}, outside the repository); the seed corpora fuzz/corpus/ are read only
#   -j JOBS     how many targets run at the same time (default 1)
#   -f          fork mode (-fork=1): a child process fuzzes, and a timeout is saved as timeout-*
#               and reported but does not end the run (on a loaded machine an input of 20 ms can
#               pass 1 s of wall time); rerun each saved timeout alone to tell a hang from a stall
#   -n          do not build (use build/fuzz as it is)
#   TARGET      scenario, airframe, control_table, geodesy_lines, csv_log (default: all)
#
# Each input may take at most 1 s (-s) and 2 GB (-rss_limit_mb=2048); leaks are errors
# (detect_leaks=1). Prints each target's executions, exec/s, coverage (cov, ft) and corpus size from
# libFuzzer's final stats; exits 1 when any target found a crash, a hang or a leak (or, in fork
# mode, saved a timeout), the reproducer saved as OUT_DIR/<target>/crash-* (or leak-*, timeout-*,
# oom-*).
set -euo pipefail
cd "$(dirname "$0")/.."

all_targets=(scenario airframe control_table geodesy_lines csv_log)
seconds=60
runs=""
out=""
jobs=1
build=1
fork=()
per_input=1
while getopts "t:r:s:o:j:fnh" opt; do
  case $opt in
    t) seconds=$OPTARG ;;
    r) runs=$OPTARG ;;
    s) per_input=$OPTARG ;;
    o) out=$OPTARG ;;
    j) jobs=$OPTARG ;;
    f) fork=(-fork=1 -ignore_timeouts=1) ;;
    n) build=0 ;;
    *) sed -n '2,24p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "error: unknown target '$t' (one of ${all_targets[*]})" >&2; exit 2; }
done
[ -n "$out" ] || out=$(mktemp -d "${TMPDIR:-/tmp}/uavdyn-fuzz.XXXXXX")

if [ $build = 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
fi

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

# Runs one target; its log is OUT_DIR/<target>/fuzz.log.
run_target() {
  local t=$1 dir=$out/$1
  mkdir -p "$dir/corpus"
  local limit=(-max_total_time="$seconds")
  [ -z "$runs" ] || limit=(-runs="$runs")
  local dict=()
  [ ! -f "fuzz/dict/$t.dict" ] || dict=(-dict="fuzz/dict/$t.dict")
  # The first corpus folder receives the new inputs; the seeds are only read.
  build/fuzz/fuzz/fuzz_"$t" "${fork[@]}" "${limit[@]}" "${dict[@]}" -timeout="$per_input" -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$dir/" "$dir/corpus" "fuzz/corpus/$t" >"$dir/fuzz.log" 2>&1
}

# Prints the summary line of one target from its log.
summary() {
  local t=$1 log=$out/$1/fuzz.log status=ok
  local execs cov ft corpus rate
  if [ ${#fork[@]} -gt 0 ]; then  # the parent's lines: "#N: cov: C ft: F corp: K exec/s E ..."
    local last
    last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -n1)
    execs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
    rate=$(grep -oE 'exec/s [0-9]+' <<<"$last" | cut -d' ' -f2)
    corpus=$(grep -oE 'corp: [0-9]+' <<<"$last" | cut -d' ' -f2)
  else
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
    corpus=$(grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -n1 | cut -d' ' -f2)
  fi
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n1 | cut -d' ' -f2)
  local timeouts
  timeouts=$(compgen -G "$out/$t/timeout-*" | wc -l || true)
  if compgen -G "$out/$t/crash-*" >/dev/null || compgen -G "$out/$t/leak-*" >/dev/null ||
     compgen -G "$out/$t/oom-*" >/dev/null || grep -q 'ERROR: AddressSanitizer\|ERROR: LeakSanitizer\|runtime error:' "$log" ||
     { [ ${#fork[@]} -eq 0 ] && grep -q 'ERROR: libFuzzer' "$log"; }; then
    status=FAILED
  elif [ "$timeouts" -gt 0 ]; then
    status=TIMEOUT  # fork mode: rerun them alone (build/fuzz/fuzz/fuzz_$t FILE)
  fi
  printf '%-14s %-7s execs %-10s exec/s %-7s cov %-6s ft %-6s corpus %-12s timeouts %s\n' "$t" "$status" \
    "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corpus:-?}" "$timeouts"
  [ $status = ok ]
}

pids=()
for t in "${targets[@]}"; do
  run_target "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || true
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || true; done

echo "== fuzz results (logs and artifacts in $out)"
failed=0
for t in "${targets[@]}"; do
  summary "$t" || failed=1
done
exit $failed
