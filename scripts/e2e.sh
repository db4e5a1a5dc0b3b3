#!/usr/bin/env bash
# Runs the browser tests of the workbench page (tests/e2e/) against
# BUILD_DIR/satinflow (default build/), in Debian's Chromium.
# Screenshots go to test-artifacts/e2e/.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
if [ ! -x "$dir/satinflow" ]; then
  echo "e2e: no $dir/satinflow (build it first: bash scripts/build.sh $dir)" >&2
  exit 2
fi
if [ ! -x /usr/bin/chromium ]; then
  echo "e2e: no /usr/bin/chromium (bash scripts/setup.sh installs it)" >&2
  exit 2
fi
if [ ! -d tests/e2e/node_modules ] || [ tests/e2e/package-lock.json -nt tests/e2e/node_modules ]; then
  npm ci --prefix tests/e2e --no-audit --no-fund
  touch tests/e2e/node_modules
fi
SATINFLOW_BIN="$dir/satinflow" node --test tests/e2e/
