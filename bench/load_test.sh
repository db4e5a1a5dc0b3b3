#!/usr/bin/env bash
# Load test of `satinflow serve`: C clients (default 50) POST a 100 x 100 PNG
# of a shape to /api/digitize for D seconds (default 30) with wrk, against a
# server on a free loopback port; prints wrk's report and one summary line:
# requests, errors (connect, read, write, timeout, non-2xx), p50/p90/p99 and
# max latency, requests per second. Installs wrk with apt-get when missing.
#
#   bash bench/load_test.sh [--build-dir DIR] [--connections C] [--duration D] [--workers N] [--threads T]
set -euo pipefail
cd "$(dirname "$0")/.."

build=build connections=50 duration=30 workers=0 threads=2
while [ $# -gt 0 ]; do
    case "$1" in
        --build-dir) build=$2; shift 2 ;;
        --connections) connections=$2; shift 2 ;;
        --duration) duration=$2; shift 2 ;;
        --workers) workers=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        *) echo "usage: $0 [--build-dir DIR] [--connections C] [--duration D] [--workers N] [--threads T]" >&2; exit 2 ;;
    esac
done
cli=$build/satinflow
[ -x "$cli" ] || { echo "no $cli: build first (cmake --build $build)" >&2; exit 2; }
if ! command -v wrk >/dev/null; then
    echo "load_test: installing wrk"
    sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends wrk
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/satinflow-load.XXXXXX")
server_pid=""
cleanup() {
    if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT

# The shape: a 100 x 100 grey PNG of a ring with a bar across it.
python3 - "$work/shape.png" <<'PY'
import struct, sys, zlib
w = h = 100
def inside(x, y):
    d2 = (x - 49.5) ** 2 + (y - 49.5) ** 2
    return 900 <= d2 <= 1600 or (abs(y - 49.5) <= 5 and abs(x - 49.5) <= 36)
raw = b"".join(b"\0" + bytes(255 if inside(x, y) else 0 for x in range(w)) for y in range(h))
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY

"$cli" serve --host 127.0.0.1 --port 0 --workers "$workers" 2>"$work/server.log" &
server_pid=$!
port=""
for _ in $(seq 100); do
    port=$(sed -n 's|.*serving on http://127\.0\.0\.1:\([0-9]*\)/.*|\1|p' "$work/server.log")
    [ -n "$port" ] && break
    kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.log" >&2; exit 1; }
    sleep 0.1
done
[ -n "$port" ] || { echo "load_test: the server did not start" >&2; cat "$work/server.log" >&2; exit 1; }
sed -n 1p "$work/server.log"

echo "load_test: $connections connections, $duration s, wrk threads $threads; cores: $(nproc); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
LOAD_TEST_IMAGE="$work/shape.png" wrk --threads "$threads" --connections "$connections" --duration "${duration}s" \
    --timeout 60s --latency --script bench/load_test.lua "http://127.0.0.1:$port/"
echo "load_test: load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
