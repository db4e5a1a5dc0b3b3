#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang, ASan + UBSan) and runs each
# for a while with its committed corpus and dictionary (docs/fuzzing.md).
#
#   scripts/fuzz.sh [--seconds N] [--harness NAME]... [--build-dir DIR] [--parallel P] [--keep | --work DIR]
#                   [--keep-going]
#   scripts/fuzz.sh --replay [--harness NAME]... [--build-dir DIR]
#
# --seconds N   time per harness (default 60)
# --harness H   only these harnesses (repeatable, or comma-separated)
# --build-dir D the fuzz build (default build-fuzz)
# --parallel P  harnesses run at once, each on one core (default 1)
# --keep        keep the grown corpus (its path is printed) instead of removing it
# --work DIR    grow the corpus in DIR/corpus/<harness> (made from the committed
#               one when missing, kept afterwards): a long campaign in pieces
# --keep-going  go on after a finding (libFuzzer's fork mode), to collect them all
# --replay      run every committed corpus file once and stop (fast, for CI)
#
# New corpus entries go to a temporary copy, never into fuzz/corpus; crashes,
# leaks, timeouts and out-of-memory inputs go to test-artifacts/fuzz/, with a
# log per harness. Prints executions, executions a second and findings per
# harness; exits 1 when any harness found something.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=60 build=build-fuzz parallel=1 replay=0 keep=0 work= keep_going=0
harnesses=()
all=(fuzz_image fuzz_svg fuzz_design_json fuzz_text fuzz_server)
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --harness) IFS=, read -r -a more <<< "$2"; harnesses+=("${more[@]}"); shift 2 ;;
    --build-dir) build=$2; shift 2 ;;
    --parallel) parallel=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    --work) work=$2; keep=1; shift 2 ;;
    --replay) replay=1; shift ;;
    --keep-going) keep_going=1; shift ;;
    -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${all[@]}")
for h in "${harnesses[@]}"; do
  [[ " ${all[*]} " == *" $h "* ]] || { echo "fuzz.sh: no harness $h (${all[*]})" >&2; exit 2; }
done

# Per harness: the largest input (bytes) and its dictionary.
max_len() {
  case "$1" in
    fuzz_design_json) echo 16384 ;;
    fuzz_text) echo 8192 ;;
    *) echo 6144 ;;
  esac
}
dict() {
  case "$1" in
    fuzz_image) echo fuzz/png.dict ;;
    fuzz_svg) echo fuzz/svg.dict ;;
    fuzz_design_json) echo fuzz/json.dict ;;
    fuzz_server) echo fuzz/server.dict ;;
    *) echo "" ;;
  esac
}

bash scripts/setup.sh --fuzz
cxx=$(command -v clang++-14 || command -v clang++)
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSATINFLOW_FUZZ=ON \
  -DSATINFLOW_TESTS=OFF -DSATINFLOW_BENCH=OFF >/dev/null
cmake --build "$build" -j "${SATINFLOW_FUZZ_JOBS:-$(nproc)}" --target "${harnesses[@]}"
echo "fuzz.sh: build took $(( $(date +%s) - start )) s"

artifacts=test-artifacts/fuzz
mkdir -p "$artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0}
limits=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048)

if [ -n "$work" ]; then
  mkdir -p "$work"
  work=$(cd "$work" && pwd)
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/satinflow-fuzz.XXXXXX")
fi
[ "$keep" = 1 ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work/tmp"
export TMPDIR=$work/tmp  # fuzz_text writes its fonts here

# Runs one harness; its summary line goes to $work/<harness>.result.
run_one() {
  local h=$1 bin=$build/fuzz/$1 log=$artifacts/$1.log rc=0
  local -a args=("${limits[@]}" -artifact_prefix="$artifacts/$h-" -print_final_stats=1)
  local d; d=$(dict "$h")
  [ -n "$d" ] && args+=(-dict="$d")
  touch "$work/$h.start"
  if [ "$replay" = 1 ]; then
    # Each committed input once, whole (no -max_len cut).
    "$bin" "${args[@]}" fuzz/corpus/"$h"/* > "$log" 2>&1 || rc=$?
  else
    if [ ! -d "$work/corpus/$h" ]; then
      mkdir -p "$work/corpus/$h"
      cp fuzz/corpus/"$h"/* "$work/corpus/$h"/
    fi
    [ "$keep_going" = 1 ] && args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
    "$bin" "${args[@]}" -max_len="$(max_len "$h")" -max_total_time="$seconds" \
      "$work/corpus/$h" > "$log" 2>&1 || rc=$?
  fi
  local runs rate found
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  if [ "$replay" = 1 ]; then runs=$(grep -c '^Executed ' "$log" || true); rate=-; fi
  if [ "$keep_going" = 1 ] && [ "$replay" = 0 ]; then
    # Fork mode prints no final stats: its last "#N: cov: ..." line counts the runs.
    runs=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -1)
    [ -n "$runs" ] && rate=$(( runs / seconds ))
    rc=0
  fi
  found=$(find "$artifacts" -maxdepth 1 -newer "$work/$h.start" -name "$h-*" \
    \( -name "*crash-*" -o -name "*leak-*" -o -name "*timeout-*" -o -name "*oom-*" \) | wc -l)
  [ "$rc" -ne 0 ] && [ "$found" -eq 0 ] && found=1  # a failure libFuzzer wrote no input for
  printf '%-18s %12s %10s %8s\n' "$h" "${runs:-?}" "${rate:-?}" "$found" > "$work/$h.result"
}

for h in "${harnesses[@]}"; do
  run_one "$h" &
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
done
wait

printf '%-18s %12s %10s %8s\n' harness executions exec/s findings
failed=0
for h in "${harnesses[@]}"; do
  cat "$work/$h.result"
  [ "$(awk '{print $4}' "$work/$h.result")" = 0 ] || failed=1
done
[ "$keep" = 1 ] && [ "$replay" = 0 ] && echo "fuzz.sh: grown corpus in $work/corpus"
if [ "$failed" = 1 ]; then
  # What each finding was, in the output itself (a CI log keeps nothing
  # else): the sanitizer's or libFuzzer's report and the input, in base64.
  for h in "${harnesses[@]}"; do
    [ "$(awk '{print $4}' "$work/$h.result")" = 0 ] && continue
    echo "---- $h: the end of $artifacts/$h.log" >&2
    tail -n 80 "$artifacts/$h.log" >&2
    find "$artifacts" -maxdepth 1 -newer "$work/$h.start" -name "$h-*" \
      \( -name "*crash-*" -o -name "*leak-*" -o -name "*timeout-*" -o -name "*oom-*" \) | sort | while read -r f; do
      echo "---- $f ($(wc -c < "$f") bytes), base64:" >&2
      head -c 16384 "$f" | base64 -w 0 >&2
      echo >&2
    done
  done
  echo "fuzz.sh: findings in $artifacts/ (logs: $artifacts/<harness>.log)" >&2
  exit 1
fi
