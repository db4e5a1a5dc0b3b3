#!/bin/bash
# The skeleton of a commit against the working tree's, timed in one process.
#
#   bench/paired/paired_times.sh BASE_REV [FILE]...     (PAIRS=200 by default)
#
# On a machine whose speed drifts, two builds timed one after the other catch
# it in different states; here both trees' libraries are linked into one
# program (each built with its namespace renamed), which runs them in turns
# on the same decoded image and prints, per stage, the ratio of the working
# tree's times to the base's (fastest run, first quartile, median). Without
# FILE: the synthetic shape at 512^2 (written by the working tree's
# satinflow_stage_times, when build/ has it) and MPEG-7 deer-1.
# Builds into build-paired/ (the base tree's library once per commit).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
base=${1:?usage: bench/paired/paired_times.sh BASE_REV [FILE]...}
shift
pairs=${PAIRS:-200}
out="$root/build-paired"
rev=$(git -C "$root" rev-parse --short "$base")
mkdir -p "$out"

library() {  # TREE BUILD_DIR NAME
    cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-Dsatinflow=$3" \
        -DSATINFLOW_TESTS=OFF -DSATINFLOW_BENCH=OFF > "$2.log" 2>&1
    cmake --build "$2" -j"$(nproc)" --target satinflow >> "$2.log" 2>&1 || { tail -20 "$2.log"; exit 1; }
}
if [ ! -f "$out/lib-$rev/libsatinflow.a" ]; then
    rm -rf "$out/tree-$rev" && mkdir -p "$out/tree-$rev"
    git -C "$root" archive "$base" | tar -x -C "$out/tree-$rev"
    library "$out/tree-$rev" "$out/lib-$rev" sf_a
fi
library "$root" "$out/lib-work" sf_b

flags="-O2 -std=c++20 -pthread $(pkg-config --cflags libpng cairo freetype2 harfbuzz librsvg-2.0)"
c++ $flags -Dsatinflow=sf_a -DSIDE=sf_a -I"$out/tree-$rev/include" -I"$out/tree-$rev/src" \
    -c "$root/bench/paired/side.cpp" -o "$out/side-a.o"
c++ $flags -Dsatinflow=sf_b -DSIDE=sf_b -I"$root/include" -I"$root/src" -c "$root/bench/paired/side.cpp" -o "$out/side-b.o"
c++ $flags -c "$root/bench/paired/driver.cpp" -o "$out/driver.o"
c++ -pthread "$out/driver.o" "$out/side-a.o" "$out/side-b.o" "$out/lib-$rev/libsatinflow.a" "$out/lib-work/libsatinflow.a" \
    -o "$out/paired_times" $(pkg-config --libs libpng cairo freetype2 harfbuzz fontconfig librsvg-2.0)

files=("$@")
if [ ${#files[@]} -eq 0 ]; then
    if [ -x "$root/build/bench/satinflow_stage_times" ]; then
        "$root/build/bench/satinflow_stage_times" --write-synthetic "$out" --synthetic 512 > /dev/null
        files+=("$out/synthetic-512.png")
    fi
    files+=("$root/../shared/data/mpeg7/deer-1.png")
fi
echo "base $rev, working tree $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ' with changes')"
"$out/paired_times" "$pairs" "${files[@]}"
