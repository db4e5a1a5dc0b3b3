#!/usr/bin/env bash
# Peak memory (maximum resident set size, from GNU time) and wall time of
# satinflow at each of its input limits: an image of exactly the pixel limit
# and one pixel over it, an SVG of the byte limit, SVG nesting and reference
# limits (librsvg's), the longest text, and a batch file over its time limit.
# Each case prints its exit code, so a refusal shows as 2 (or 5) with the
# memory it took to refuse.
#
#   bash bench/limits_memory.sh [--build-dir DIR] [--quick]
#
# --quick uses a 25-megapixel limit instead of the default 100 (a quarter of
# the time and memory).
set -euo pipefail
cd "$(dirname "$0")/.."

build=build quick=0
while [ $# -gt 0 ]; do
    case "$1" in
        --build-dir) build=$2; shift 2 ;;
        --quick) quick=1; shift ;;
        *) echo "usage: $0 [--build-dir DIR] [--quick]" >&2; exit 2 ;;
    esac
done
cli=$build/satinflow
[ -x "$cli" ] || { echo "no $cli: build first (bash scripts/build.sh $build)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "needs GNU time (Debian package time)" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/satinflow-limits.XXXXXX")
trap 'rm -rf "$work"' EXIT

side=10000 limit=100000000
if [ "$quick" = 1 ]; then side=5000 limit=25000000; fi

# A disk filling a side x side grey image (binary PGM), and one a row taller.
python3 - "$work" "$side" <<'EOF'
import sys
work, side = sys.argv[1], int(sys.argv[2])
def disk(path, w, h):
    c, r = (w - 1) / 2, 0.45 * min(w, h)
    with open(path, "wb") as f:
        f.write(b"P5 %d %d 255\n" % (w, h))
        for y in range(h):
            dy = y - (h - 1) / 2
            if dy * dy > r * r:
                f.write(b"\x00" * w)
                continue
            half = (r * r - dy * dy) ** 0.5
            x0, x1 = max(0, int(c - half)), min(w, int(c + half) + 1)
            f.write(b"\x00" * x0 + b"\xff" * (x1 - x0) + b"\x00" * (w - x1))
disk(f"{work}/at-limit.pgm", side, side)
disk(f"{work}/over-limit.pgm", side, side + 1)
# An SVG of just under 32 MiB: many small squares in a grid.
with open(f"{work}/big.svg", "w") as f:
    f.write('<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 1000 1000">\n')
    n, size = 0, 0
    while size < 32 * 1024 * 1024 - 200:
        x, y = (n * 7) % 1000, (n * 7) // 1000 % 1000
        line = f'<rect x="{x}" y="{y}" width="3" height="3"/>\n'
        f.write(line)
        size += len(line)
        n += 1
    f.write("</svg>\n")
# Nested 300 deep (libxml2 stops at 256) and references doubling 30 times.
with open(f"{work}/deep.svg", "w") as f:
    f.write('<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="20mm" viewBox="0 0 20 20">')
    f.write("<g>" * 300 + '<rect x="2" y="2" width="10" height="10"/>' + "</g>" * 300 + "</svg>")
with open(f"{work}/references.svg", "w") as f:
    f.write('<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="20mm" viewBox="0 0 20 20">')
    f.write('<defs><rect id="r0" width="1" height="1"/>')
    for i in range(1, 30):
        f.write(f'<g id="r{i}"><use href="#r{i-1}"/><use href="#r{i-1}" x="0.01"/></g>')
    f.write('</defs><use href="#r29"/></svg>')
# The longest text: 10000 characters (new lines included) in 50 lines.
with open(f"{work}/text.txt", "w") as f:
    f.write("\n".join(("Satin stitches " * 14)[:200] for _ in range(50))[:10000])
EOF

printf '%-44s %6s %10s %10s\n' case exit "peak MiB" "wall s"
run() {
    local name=$1; shift
    local code=0
    /usr/bin/time -f '%M %e' -o "$work/time.txt" "$cli" "$@" -o "$work/out" >"$work/log.txt" 2>&1 || code=$?
    # GNU time puts "Command exited with non-zero status N" first.
    read -r kb secs < <(tail -n 1 "$work/time.txt") || true
    printf '%-44s %6s %10.0f %10s\n' "$name" "$code" "$(echo "$kb / 1024" | bc -l)" "$secs"
    if [ "$code" -ne 0 ]; then sed -n '$p' "$work/log.txt" | cut -c1-160 | sed 's/^/    /'; fi
}

run "image of ${side}x${side} px (the pixel limit)" digitize "$work/at-limit.pgm" --max-pixels "$limit" --width-mm 100 --format dst
run "image of ${side}x$((side + 1)) px (one row over)" digitize "$work/over-limit.pgm" --max-pixels "$limit" --width-mm 100
run "SVG of 32 MiB (the byte limit)" digitize "$work/big.svg" --format dst
run "SVG nested 300 deep" digitize "$work/deep.svg"
run "SVG with 2^30 references" digitize "$work/references.svg"
run "text of 10000 characters (the limit)" text "$(cat "$work/text.txt")" --height-mm 200 --format dst
run "text of 10001 characters" text "$(cat "$work/text.txt")x" --height-mm 200
run "image with --max-seconds 0.5" digitize "$work/at-limit.pgm" --max-pixels "$limit" --width-mm 100 --max-seconds 0.5
