#!/usr/bin/python3
"""The satinflow program end to end: wall time of whole runs, as a user sees them.

    /usr/bin/python3 bench/cli_times.py [--build-dir build] [--program PATH] [--runs 7] [--threads N]

Runs `satinflow skeleton` and `satinflow digitize` on the bundled samples
(samples/B.png, samples/badge.png) and on the synthetic shape at 512^2 and
2048^2 (written by satinflow_stage_times --write-synthetic), each R times
into a fresh folder, and prints the fastest and the median wall time of a
run: the program's start, reading the image, the pipeline and writing every
output file. Run it on an idle machine; a second program running beside it
changes every figure. --program times another build of the program (an
older commit's, say) on the same inputs.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default=str(ROOT / "build"))
    ap.add_argument("--program", help="the program to time (default: BUILD_DIR/satinflow)")
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--threads", type=int, default=0, help="--threads of each run (0: all cores)")
    a = ap.parse_args()
    build = Path(a.build_dir)
    program = Path(a.program) if a.program else build / "satinflow"
    stage_times = build / "bench" / "satinflow_stage_times"
    for p in (program, stage_times):
        if not p.exists():
            sys.exit(f"cli_times.py: {p} not found (build first)")
    with tempfile.TemporaryDirectory(prefix="satinflow-cli-times-") as tmp:
        tmp = Path(tmp)
        subprocess.run([str(stage_times), "--write-synthetic", str(tmp), "--synthetic", "512", "--synthetic", "2048"],
                       check=True, stdout=subprocess.DEVNULL)
        inputs = [ROOT / "samples" / "B.png", ROOT / "samples" / "badge.png",
                  tmp / "synthetic-512.png", tmp / "synthetic-2048.png"]
        print(f"{program}: end to end, {a.runs} runs each, --threads {a.threads} "
              f"({os.cpu_count()} cores here); wall ms, fastest / median")
        print()
        start = []
        for k in range(a.runs):
            t0 = time.perf_counter()
            subprocess.run([str(program), "--version"], check=True, stdout=subprocess.DEVNULL,
                           env=dict(os.environ, SATINFLOW_NO_HUGEPAGES="1"))
            start.append(1e3 * (time.perf_counter() - t0))
        print(f"program start (--version, no huge-page restart): {min(start):.1f} / {statistics.median(start):.1f}")
        print()
        print("| input | pixels | skeleton | digitize |")
        print("|---|---:|---:|---:|")
        for image in inputs:
            row = []
            for command in ("skeleton", "digitize"):
                times = []
                for k in range(a.runs):
                    out = tmp / f"out-{command}-{k}"
                    t0 = time.perf_counter()
                    subprocess.run([str(program), command, str(image), "--threads", str(a.threads), "-o", str(out)],
                                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    times.append(1e3 * (time.perf_counter() - t0))
                row.append(f"{min(times):.0f} / {statistics.median(times):.0f}")
            w, h = png_size(image)
            print(f"| {image.name} | {w} x {h} | {row[0]} | {row[1]} |")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


if __name__ == "__main__":
    main()
