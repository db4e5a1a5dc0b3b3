#!/usr/bin/python3
"""Compare satinflow's single-threaded skeleton with SciPy, OpenCV and scikit-image.

Run with Debian's interpreter, which has python3-scipy, python3-skimage and
python3-opencv (the first python3 on PATH may be another one):

    /usr/bin/python3 bench/compare_peers.py [--build-dir build] [--repeat 5] [--rounds 1] [--quick] [--out FILE]

It builds nothing: it expects BUILD_DIR/bench/satinflow_stage_times. For the
letter B, three MPEG-7 silhouettes and the synthetic shape at 512^2..4096^2
(written as PNG by satinflow_stage_times --write-synthetic, so both sides read
the same pixels) it times, on one thread, with the median of R repeats:

  scipy.ndimage.distance_transform_edt(mask, return_indices=True)
  cv2.distanceTransform(mask, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)   (distance only)
  skimage.morphology.medial_axis(mask, return_distance=True)
  skimage.morphology.skeletonize(mask)

and runs satinflow_stage_times on the same file right after (so both sides see
about the same machine load). For the flatness of our time per pixel it also
runs satinflow alone on the 512^2 shape tiled to 1024^2..4096^2 (the scaled
shape's boundary grows with its side only, so its small sizes have up to 8
times the boundary per pixel; the tiled ones have the same at every size).
It then prints Markdown tables with the ratios and
whether each performance target is met. With --rounds N every input is
measured N times, the inputs taking turns, and the medians over the rounds
are reported (a machine whose speed drifts then weighs on both sides alike).
"""

import os
import sys

# Both sides run with the same allocator setting: glibc backs large
# allocations with transparent huge pages (glibc.malloc.hugetlb=1), as the
# satinflow program does for itself. On virtual machines where the first touch
# of a 4 KiB page is slow this changes every figure, for the peers as much as
# for satinflow. The tunable is read at start-up, so the script starts itself
# again with it; --no-hugepages keeps the default allocator on both sides.
if "--no-hugepages" in sys.argv:
    os.environ["SATINFLOW_NO_HUGEPAGES"] = "1"
elif "GLIBC_TUNABLES" not in os.environ:
    os.environ["GLIBC_TUNABLES"] = "glibc.malloc.hugetlb=1"
    os.execv(sys.executable, [sys.executable] + sys.argv)

# One thread everywhere, before NumPy, SciPy or OpenCV are imported.
# (OPENBLAS_CORETYPE, if the environment sets it, is left alone.)
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse
import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2

cv2.setNumThreads(1)

import numpy as np
import scipy
import scipy.ndimage
import skimage
import skimage.morphology

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT.parent / "shared" / "data"
MPEG7 = ["horse-1", "deer-1", "elephant-1"]
SYNTHETIC = [512, 1024, 2048, 4096]
QUICK_SYNTHETIC = [512, 1024]
# The 512^2 synthetic shape tiled k x k: the same boundary per pixel at every
# size (the scaled shape has boundary proportional to its side, so its small
# sizes carry more boundary per pixel). Ours only, for the flatness of ns/px.
TILED = [1024, 2048, 4096]
QUICK_TILED = [1024]
TILE = 512
BIG = 1 << 22  # above this many pixels the peers run at most 3 repeats

# Targets.
FT_SCIPY_MIN = 5.0
FT_OPENCV_MIN = 1.0
OPENCV_RANGE = (1 << 20, 1 << 22)  # 1-4 MP: 1024^2 .. 2048^2
MEDIAL_AXIS_MIN = 10.0
FLATNESS_MAX = 1.5
BYTES_PER_PIXEL_MAX = 40.0


# ---------------------------------------------------------------------------
# The mask, chosen as satinflow's default rule does (raster/foreground.cpp):
# an alpha channel that varies gives the shape (alpha > 1/2); otherwise the
# border colour is the most frequent colour on the outer border (ties: the
# lexicographically smallest) and the shape is where the colour distance to it,
# divided by the largest such distance in the image, is over 1/2.
# ---------------------------------------------------------------------------

def load_mask(path):
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise RuntimeError(f"cannot read {path}")
    top = 65535.0 if img.dtype == np.uint16 else 255.0
    if img.ndim == 2:
        colour, alpha = img[:, :, None], None
    elif img.shape[2] == 2:  # grey + alpha (OpenCV normally expands this to BGRA)
        colour, alpha = img[:, :, :1], img[:, :, 1]
    elif img.shape[2] == 3:
        colour, alpha = img[:, :, ::-1], None  # BGR -> RGB
    else:
        colour, alpha = img[:, :, 2::-1], img[:, :, 3]
        if np.array_equal(colour[:, :, 0], colour[:, :, 1]) and np.array_equal(colour[:, :, 0], colour[:, :, 2]):
            colour = colour[:, :, :1]  # grey + alpha read as BGRA
    if alpha is not None and alpha.min() != alpha.max():
        weight = (alpha.astype(np.float64) / top).astype(np.float32)
        return weight > np.float32(0.5)
    h, w, c = colour.shape
    border = np.concatenate([colour[0, :], colour[h - 1, :] if h > 1 else colour[:0, 0],
                             colour[1:h - 1, 0], colour[1:h - 1, w - 1] if w > 1 else colour[:0, 0]])
    keys, counts = np.unique(border.reshape(-1, c), axis=0, return_counts=True)
    ref = keys[np.argmax(counts)].astype(np.float64)  # np.unique sorts: first max = smallest
    d2 = ((colour.astype(np.float64) - ref) ** 2).sum(axis=2)
    m2 = d2.max()
    if m2 <= 0:
        return np.zeros((h, w), dtype=bool)
    weight = np.minimum(1.0, np.sqrt(d2) / np.sqrt(m2)).astype(np.float32)
    return weight > np.float32(0.5)


# ---------------------------------------------------------------------------
# Timing
# ---------------------------------------------------------------------------

def time_median(fn, repeat, warmup):
    if warmup:
        fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def time_peers(mask, repeat):
    px = mask.size
    r = repeat if px <= BIG else min(repeat, 3)
    warm = px <= BIG
    u8 = mask.astype(np.uint8)
    out = {"peer_repeats": r}
    out["scipy_ft_ms"] = time_median(
        lambda: scipy.ndimage.distance_transform_edt(mask, return_indices=True), r, warm)
    out["opencv_dt_ms"] = time_median(
        lambda: cv2.distanceTransform(u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE), r, warm)
    out["medial_axis_ms"] = time_median(
        lambda: skimage.morphology.medial_axis(mask, return_distance=True), r, warm)
    out["skeletonize_ms"] = time_median(lambda: skimage.morphology.skeletonize(mask), r, warm)
    return out


def median_rows(rounds):
    """Each input's row with every number replaced by its median over the rounds."""
    def merge(values):
        first = values[0]
        if isinstance(first, dict):
            return {k: merge([v[k] for v in values]) for k in first}
        if isinstance(first, int) and not isinstance(first, bool):
            return statistics.median_low(values)  # counts stay whole
        if isinstance(first, float):
            return statistics.median(values)
        return first
    return [merge([r[i] for r in rounds]) for i in range(len(rounds[0]))]


def run_ours(exe, path, repeat):
    p = subprocess.run([str(exe), "--repeat", str(repeat), str(path)], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{exe} failed on {path}: {p.stderr.strip()} {p.stdout.strip()}")
    return json.loads(p.stdout.strip().splitlines()[-1])


# ---------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------

def mark(ok):
    return "met" if ok else "**MISSED**"


def fmt(x, digits=1):
    return "-" if x is None else f"{x:.{digits}f}"


def report(rows, synthetic_rows, tiled_rows, header):
    lines = list(header)
    lines.append("")
    lines.append("## Satinflow vs peers (single thread, median times in ms)")
    lines.append("")
    lines.append("| input | pixels | our FT | SciPy EDT+indices | SciPy/ours (>=5) | OpenCV DT | "
                 "OpenCV/ours (>=1 at 1-4 MP) | our skeleton | medial_axis | medial_axis/ours (>=10) | "
                 "skeletonize | ns/px skeleton | ns/px FT | bytes/px (<40) |")
    lines.append("|" + "---|" * 14)
    tally = {}

    def count(name, ok):
        met, total = tally.get(name, (0, 0))
        tally[name] = (met + bool(ok), total + 1)

    for r in rows:
        if "scipy_ft_ms" not in r:
            continue  # a tiled input: ours only
        o = r["ours"]
        px = o["pixels"]
        ft, sk = o["feature_transform_ms"], o["skeleton_ms"]
        scipy_ratio = r["scipy_ft_ms"] / ft
        cv_ratio = r["opencv_dt_ms"] / ft
        ma_ratio = r["medial_axis_ms"] / sk
        bpp = o["bytes_per_pixel"]
        count("SciPy/ours FT >= 5", scipy_ratio >= FT_SCIPY_MIN)
        count("medial_axis/ours >= 10", ma_ratio >= MEDIAL_AXIS_MIN)
        count("bytes/px < 40", bpp < BYTES_PER_PIXEL_MAX)
        if OPENCV_RANGE[0] <= px <= OPENCV_RANGE[1]:
            count("OpenCV/ours FT >= 1 (1-4 MP)", cv_ratio >= FT_OPENCV_MIN)
            cv_cell = f"{cv_ratio:.2f} {mark(cv_ratio >= FT_OPENCV_MIN)}"
        else:
            cv_cell = f"{cv_ratio:.2f} (n/a)"
        lines.append(
            f"| {r['name']} | {px} | {fmt(ft, 2)} | {fmt(r['scipy_ft_ms'], 2)} | "
            f"{scipy_ratio:.2f} {mark(scipy_ratio >= FT_SCIPY_MIN)} | {fmt(r['opencv_dt_ms'], 2)} | {cv_cell} | "
            f"{fmt(sk, 1)} | {fmt(r['medial_axis_ms'], 1)} | {ma_ratio:.2f} {mark(ma_ratio >= MEDIAL_AXIS_MIN)} | "
            f"{fmt(r['skeletonize_ms'], 1)} | {o['skeleton_ns_per_pixel']:.1f} | "
            f"{o['feature_transform_ns_per_pixel']:.1f} | {bpp:.1f} {mark(bpp < BYTES_PER_PIXEL_MAX)} |")

    lines.append("")
    lines.append("## Flatness of ns/pixel over the synthetic sizes (max/min, target <= 1.5)")
    lines.append("")
    series = (("", "the shape scaled", synthetic_rows),
              (", tiled", f"the {TILE}^2 shape tiled, the same boundary per pixel at every size", tiled_rows))
    for suffix, what, series_rows in series:
        if len(series_rows) < 2:
            lines.append(f"- {what}: fewer than two sizes, not measured")
            continue
        for key, label in (("skeleton_ns_per_pixel", "whole skeleton"),
                           ("feature_transform_ns_per_pixel", "feature transform")):
            vals = [r["ours"][key] for r in series_rows]
            ratio = max(vals) / min(vals)
            count(f"flatness {label}{suffix} <= 1.5", ratio <= FLATNESS_MAX)
            per = ", ".join(f"{r['name']}: {r['ours'][key]:.1f}" for r in series_rows)
            lines.append(f"- {label}, {what}: max/min = {ratio:.2f} {mark(ratio <= FLATNESS_MAX)} ({per} ns/px)")
    lines.append("")

    lines.append("## Our stages (median ms over the repeats, summed over the shapes)")
    lines.append("")
    stages = ["mask_ms", "components_ms", "contour_ms", "feature_transform_ms", "medial_axis_ms",
              "thinning_ms", "pruning_ms", "vectorization_ms", "mapping_ms"]
    lines.append("| input | shapes | crop px | load (excluded) | " + " | ".join(s[:-3] for s in stages) +
                 " | skeleton | largest stage | peak RSS MiB |")
    lines.append("|" + "---|" * (len(stages) + 7))
    for r in rows:
        o = r["ours"]
        top = max(stages, key=lambda s: o[s])
        share = 100.0 * o[top] / o["skeleton_ms"] if o["skeleton_ms"] > 0 else 0.0
        lines.append(f"| {r['name']} | {o['shapes']} | {o['crop_pixels']} | {o['load_ms']:.1f} | " +
                     " | ".join(f"{o[s]:.1f}" for s in stages) +
                     f" | {o['skeleton_ms']:.1f} | {top[:-3]} ({share:.0f} %) | {o['peak_rss_bytes'] / 2**20:.1f} |")

    lines.append("")
    lines.append("## Targets")
    lines.append("")
    for name, (met, total) in tally.items():
        lines.append(f"- {name}: {met}/{total} met" + ("" if met == total else " (**not all met**)"))
    mismatches = [r["name"] for r in rows if r["mask_pixels"] != r["ours"]["shape_pixels"]]
    lines.append("")
    if mismatches:
        lines.append("Warning: the Python mask and satinflow's shape pixel counts differ for: " +
                     ", ".join(mismatches))
    else:
        lines.append("The Python masks have exactly as many shape pixels as satinflow's shapes on every input.")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build-dir", default="build", help="CMake build folder (default: build)")
    ap.add_argument("--repeat", type=int, default=None, help="repeats per measurement (default 5, 3 with --quick)")
    ap.add_argument("--quick", action="store_true", help="only B and the 512^2 and 1024^2 synthetic shapes")
    ap.add_argument("--rounds", type=int, default=1,
                    help="measure every input this many times, alternating with the others, and report "
                         "the medians over the rounds (default 1)")
    ap.add_argument("--out", help="also write the Markdown report to this file")
    ap.add_argument("--no-hugepages", action="store_true", help="default allocator on both sides (see the top of this file)")
    args = ap.parse_args()
    repeat = args.repeat if args.repeat else (3 if args.quick else 5)
    if repeat < 1:
        ap.error("--repeat must be at least 1")
    if args.rounds < 1:
        ap.error("--rounds must be at least 1")

    build = Path(args.build_dir)
    if not build.is_absolute():
        build = (Path.cwd() / build) if (Path.cwd() / build).exists() else ROOT / build
    exe = build / "bench" / "satinflow_stage_times"
    if not exe.exists():
        sys.exit(f"{exe} not found: build first (bash scripts/build.sh {args.build_dir})")

    with tempfile.TemporaryDirectory(prefix="satinflow_peers_") as tmp:
        sizes = QUICK_SYNTHETIC if args.quick else SYNTHETIC
        cmd = [str(exe), "--write-synthetic", tmp] + [a for n in sizes for a in ("--synthetic", str(n))]
        written = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.split()

        inputs = [("B", DATA / "asolis" / "B.png")]
        if not args.quick:
            inputs += [(f"mpeg7/{n}", DATA / "mpeg7" / f"{n}.png") for n in MPEG7]
        inputs += [(Path(p).stem, Path(p)) for p in written]
        tile_path = next((Path(p) for p in written if Path(p).stem == f"synthetic-{TILE}"), None)
        tiled = []  # ours only
        if tile_path is not None:
            tile = cv2.imread(str(tile_path), cv2.IMREAD_UNCHANGED)
            for n in (QUICK_TILED if args.quick else TILED):
                out = Path(tmp) / f"tiled-{n}.png"
                cv2.imwrite(str(out), np.tile(tile, (n // TILE, n // TILE) + (1,) * (tile.ndim - 2)))
                tiled.append((out.stem, out, int(load_mask(out).sum())))

        # Warm the allocator up once before anything is timed: otherwise the
        # first input pays for glibc's mmap threshold adapting to the peers'
        # array sizes (on a VM with costly page faults, B timed first showed
        # SciPy 4x slower than B timed after another image).
        warm_path = next((Path(p) for p in written if Path(p).stem == "synthetic-1024"), inputs[0][1])
        if warm_path.exists():
            time_peers(load_mask(warm_path), 1)

        # Rounds over all inputs, each input's peers and ours side by side in
        # every round: a machine whose speed drifts over seconds or minutes
        # then slows both sides alike, and the medians over the rounds are
        # reported.
        rounds = []
        load0 = os.getloadavg()
        for k in range(args.rounds):
            rows = []
            for name, path in inputs:
                if not path.exists():
                    if k == 0:
                        print(f"skipping {name}: {path} not found", file=sys.stderr)
                    continue
                mask = load_mask(path)
                print(f"round {k + 1}/{args.rounds}: {name}: {mask.shape[1]}x{mask.shape[0]}, "
                      f"{int(mask.sum())} shape pixels ...", file=sys.stderr, flush=True)
                row = {"name": name, "mask_pixels": int(mask.sum())}
                row.update(time_peers(mask, repeat))
                row["ours"] = run_ours(exe, path, repeat)
                rows.append(row)
            for name, path, mask_pixels in tiled:
                print(f"round {k + 1}/{args.rounds}: {name} (ours only) ...", file=sys.stderr, flush=True)
                row = {"name": name, "mask_pixels": mask_pixels}
                row["ours"] = run_ours(exe, path, repeat)
                rows.append(row)
            rounds.append(rows)
        rows = median_rows(rounds)
        load1 = os.getloadavg()

    header = [
        "# satinflow vs SciPy / OpenCV / scikit-image",
        "",
        f"- machine: {platform.processor() or platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"load average {load0[0]:.2f} at start, {load1[0]:.2f} at end",
        f"- NumPy {np.__version__}, SciPy {scipy.__version__}, scikit-image {skimage.__version__}, "
        f"OpenCV {cv2.__version__}; one thread everywhere",
        f"- allocator, both sides: GLIBC_TUNABLES={os.environ.get('GLIBC_TUNABLES', '(default)')}",
        f"- repeats: {repeat} (peers: at most 3 above {BIG} pixels); medians; "
        f"{args.rounds} round(s) over all inputs, medians over the rounds",
        "- our FT = feature_transform, the feature points (the pipeline finds a squared distance from "
        "its feature point where a later stage asks; StageTimes.feature_transform_ms, summed "
        "over the shape crops); our skeleton = the whole single-threaded skeletonize_image "
        "(everything but PNG decoding); peers run on the whole image",
    ]
    text = report(rows, [r for r in rows if r["name"].startswith("synthetic-")],
                  [r for r in rows if r["name"] == f"synthetic-{TILE}" or r["name"].startswith("tiled-")], header)
    print(text)
    if args.out:
        Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
