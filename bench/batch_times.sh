#!/usr/bin/env bash
# satinflow batch on a folder of N files (default 100: the MPEG-7 silhouettes
# and the letter B, copied round-robin): the median wall time of R runs
# (default 3) of `batch -j 1` and of `batch -j 2`, both with --force into
# folders of their own, and the speed-up -j 2 over -j 1 (target >= 1.8 on
# two cores). The two runs' outputs are compared byte for byte.
#
#   bash bench/batch_times.sh [--build-dir DIR] [--files N] [--repeat R] [--jobs J]
set -euo pipefail
cd "$(dirname "$0")/.."

build=build files=100 repeat=3 jobs=2
while [ $# -gt 0 ]; do
    case "$1" in
        --build-dir) build=$2; shift 2 ;;
        --files) files=$2; shift 2 ;;
        --repeat) repeat=$2; shift 2 ;;
        --jobs) jobs=$2; shift 2 ;;
        *) echo "usage: $0 [--build-dir DIR] [--files N] [--repeat R] [--jobs J]" >&2; exit 2 ;;
    esac
done
cli=$build/satinflow
[ -x "$cli" ] || { echo "no $cli: build first (cmake --build $build)" >&2; exit 2; }

sources=()
for f in ../shared/data/mpeg7/*.png samples/B.png ../shared/data/asolis/B.png; do
    [ -f "$f" ] && sources+=("$f")
done
[ ${#sources[@]} -gt 0 ] || { echo "no input images found" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/satinflow-batch-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/in"
for ((i = 0; i < files; ++i)); do
    src=${sources[i % ${#sources[@]}]}
    cp "$src" "$(printf '%s/in/%03d-%s' "$work" "$i" "$(basename "$src")")"
done

# Median of the numbers on standard input.
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# Wall time in ms of one batch run with -j $1.
run_once() {
    local t0 t1
    t0=$(date +%s%N)
    "$cli" batch "$work/in" -o "$work/out-j$1" -j "$1" --force >/dev/null
    t1=$(date +%s%N)
    echo $(((t1 - t0) / 1000000))
}

# How much of $jobs cores the machine gives right now: the wall time of one
# busy loop against $jobs of them side by side (1.00 on idle cores).
spin() { local n=0; while [ $n -lt 200000 ]; do n=$((n + 1)); done; }
ms_of() { local t0 t1; t0=$(date +%s%N); "$@"; t1=$(date +%s%N); echo $(((t1 - t0) / 1000000)); }
side_by_side() { local k; for ((k = 0; k < jobs; ++k)); do spin & done; wait; }
spin_ratio() { awk -v a="$(ms_of spin)" -v b="$(ms_of side_by_side)" 'BEGIN { printf "%.2f", b / a }'; }

echo "inputs: $files files from ${#sources[@]} images; cores: $(nproc); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "busy loops: $jobs side by side take $(spin_ratio)x the time of one (1.00 when $jobs cores are free)"
declare -A med
for j in 1 "$jobs"; do
    times=()
    for ((r = 0; r < repeat; ++r)); do times+=("$(run_once "$j")"); done
    med[$j]=$(printf '%s\n' "${times[@]}" | median)
    echo "batch -j $j: ${times[*]} ms; median ${med[$j]} ms"
done
if diff -r -q -x batch-report.json "$work/out-j1" "$work/out-j$jobs" >/dev/null; then
    same="byte-identical"
else
    same="DIFFERENT"
fi
speedup=$(awk -v a="${med[1]}" -v b="${med[$jobs]}" 'BEGIN { printf "%.2f", a / b }')
echo "speed-up -j $jobs over -j 1: ${speedup}x (target >= 1.8 for -j 2); outputs $same"
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); busy loops: $(spin_ratio)x"
[ "$same" = "byte-identical" ]
