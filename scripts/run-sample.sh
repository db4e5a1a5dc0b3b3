#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job on the bundled sample.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh build
out=${1:-out/sample}
./build/satinflow skeleton samples/B.png -o "$out"
./build/satinflow digitize samples/B.png -o "$out"
echo "outputs in $out/"
