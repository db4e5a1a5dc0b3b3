#!/usr/bin/env bash
# Installs the Debian packages satinflow needs to build and test (skips what is there);
# with --fuzz, those of the fuzz build too; with --bench, the peers and tools
# the scripts in bench/ run (SciPy, scikit-image, OpenCV, potrace, wrk).
set -euo pipefail
packages=(build-essential cmake pkg-config libpng-dev nlohmann-json3-dev libcli11-dev
          libgtest-dev libgmock-dev libbenchmark-dev libfreetype-dev fonts-liberation
          python3-jsonschema inkscape libcairo2-dev libharfbuzz-dev libfontconfig-dev librsvg2-dev
          libcpp-httplib-dev chromium)
# Node and npm for the browser tests (tests/e2e), only where node is missing.
command -v node >/dev/null 2>&1 || packages+=(nodejs npm)
# --fuzz: also clang and its libFuzzer and sanitizer runtimes (scripts/fuzz.sh).
for arg in "$@"; do
  case "$arg" in
    --fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
    --bench) packages+=(python3-scipy python3-skimage python3-opencv python3-numpy potrace wrk) ;;
    *) echo "setup: unknown argument $arg (--fuzz, --bench)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
