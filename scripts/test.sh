#!/usr/bin/env bash
# Sets everything up, builds, and runs the whole test suite twice: a release
# build (with the browser tests of the workbench), then a build with
# AddressSanitizer and UndefinedBehaviorSanitizer; then a short fuzz pass.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)
bash scripts/build.sh build
ctest --test-dir build --output-on-failure -j "$jobs"
# The workbench page in Chromium (screenshots in test-artifacts/e2e/).
bash scripts/e2e.sh build
bash scripts/build.sh build-asan -DSATINFLOW_SANITIZE=ON -DSATINFLOW_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"
# A short fuzz pass: every harness from its committed corpus for 30 s, two
# at a time (findings in test-artifacts/fuzz/; docs/fuzzing.md).
bash scripts/fuzz.sh --seconds 30 --parallel 2
