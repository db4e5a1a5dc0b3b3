#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz harnesses into fuzz/corpus/<harness>/.

The seeds are small on purpose (a few hundred bytes to a few KiB each): PNGs
of every colour type and bit depth (interlaced, with transparency, truncated,
with a bad checksum), PNMs P1-P6 (16-bit, comments, truncated), SVGs
(transforms, groups, CSS, references that must draw nothing), design files
(the example of docs/design-json.md and the designs `satinflow digitize`
makes of small images), texts in several scripts, small font subsets, and the
server's requests. The files are committed; this script is how they were
made (run it again after changing a format):

    python3 fuzz/make_corpus.py --cli build/satinflow

--cli: a built satinflow program, for the design files (skipped without it).
"""

import argparse
import json
import os
import shutil
import struct
import subprocess
import tempfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus")
FONT_DIR = "/usr/share/fonts/truetype/liberation"


def write(harness, name, data):
    d = os.path.join(CORPUS, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("utf-8"))


# ---------------------------------------------------------------- images

def shape(x, y, w, h):
    """The test shape: a ring with a bar through it, 1 inside."""
    cx, cy, r = w / 2, h / 2, min(w, h) / 2 - 1
    d2 = (x - cx) ** 2 + (y - cy) ** 2
    return (r * 0.45) ** 2 <= d2 <= r * r or (abs(y - cy) < 1.5 and abs(x - cx) < r)


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def pack_row(samples, depth):
    """Samples of one row (ints) packed at `depth` bits each, MSB first."""
    if depth == 16:
        return b"".join(struct.pack(">H", s) for s in samples)
    if depth == 8:
        return bytes(samples)
    out, acc, bits = bytearray(), 0, 0
    for s in samples:
        acc = (acc << depth) | s
        bits += depth
        if bits == 8:
            out.append(acc)
            acc, bits = 0, 0
    if bits:
        out.append(acc << (8 - bits))
    return bytes(out)


ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]


def png(w, h, color_type, depth, pixel, interlace=False, extra=b""):
    """pixel(x, y) gives the samples of one pixel as a tuple."""
    def rows(xs, ys):
        raw = b""
        for y in ys:
            samples = [s for x in xs for s in pixel(x, y)]
            raw += b"\x00" + pack_row(samples, depth)
        return raw

    if interlace:
        raw = b""
        for x0, y0, dx, dy in ADAM7:
            xs, ys = list(range(x0, w, dx)), list(range(y0, h, dy))
            if xs and ys:
                raw += rows(xs, ys)
    else:
        raw = rows(range(w), range(h))
    ihdr = struct.pack(">IIBBBBB", w, h, depth, color_type, 0, 0, 1 if interlace else 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + extra +
            png_chunk(b"IDAT", zlib.compress(raw, 9)) + png_chunk(b"IEND", b""))


def images():
    w, h = 24, 20
    top = lambda d: (1 << d) - 1
    ink = lambda x, y: shape(x, y, w, h)
    seeds = {}
    for depth in (1, 2, 4, 8, 16):
        seeds[f"grey{depth}.png"] = png(w, h, 0, depth, lambda x, y: (0 if ink(x, y) else top(depth),))
    for depth in (8, 16):
        seeds[f"rgb{depth}.png"] = png(
            w, h, 2, depth, lambda x, y: (top(depth), 0, 0) if ink(x, y) and x < w / 2 else
            (0, 0, top(depth)) if ink(x, y) else (top(depth),) * 3)
        seeds[f"ga{depth}.png"] = png(w, h, 4, depth, lambda x, y: (0, top(depth) if ink(x, y) else 0))
        seeds[f"rgba{depth}.png"] = png(
            w, h, 6, depth, lambda x, y: (0, top(depth) // 2, 0, top(depth) if ink(x, y) else 0))
    palette = png_chunk(b"PLTE", bytes([255, 255, 255, 200, 30, 30, 30, 30, 200]))
    trns = png_chunk(b"tRNS", bytes([0, 255, 255]))
    for depth in (1, 2, 4, 8):
        seeds[f"palette{depth}.png"] = png(
            w, h, 3, depth, lambda x, y: ((1 if x < w / 2 else 2 % (1 << depth) or 1) if ink(x, y) else 0,),
            extra=palette)
    seeds["palette-trns.png"] = png(w, h, 3, 8, lambda x, y: ((1 if x < w / 2 else 2) if ink(x, y) else 0,),
                                    extra=palette + trns)
    seeds["grey-trns.png"] = png(w, h, 0, 8, lambda x, y: (0 if ink(x, y) else 255,),
                                 extra=png_chunk(b"tRNS", struct.pack(">H", 255)))
    seeds["rgb-interlaced.png"] = png(w, h, 2, 8, lambda x, y: (40, 40, 200) if ink(x, y) else (255, 255, 255),
                                      interlace=True)
    seeds["grey16-interlaced.png"] = png(w, h, 0, 16, lambda x, y: (0 if ink(x, y) else 65535,), interlace=True)
    seeds["one-pixel.png"] = png(1, 1, 0, 8, lambda x, y: (0,))
    seeds["gamma-text.png"] = png(w, h, 0, 8, lambda x, y: (0 if ink(x, y) else 255,),
                                  extra=png_chunk(b"gAMA", struct.pack(">I", 45455)) +
                                  png_chunk(b"tEXt", b"Comment\x00satinflow"))
    good = seeds["rgb8.png"]
    seeds["truncated-idat.png"] = good[:len(good) - 30]
    seeds["truncated-header.png"] = good[:20]
    bad_crc = bytearray(good)
    bad_crc[29] ^= 0xFF  # the IHDR checksum
    seeds["bad-crc.png"] = bytes(bad_crc)
    seeds["zero-size.png"] = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 0, 7, 8, 0, 0, 0, 0))

    bits = [[1 if ink(x, y) else 0 for x in range(w)] for y in range(h)]
    seeds["plain.pbm"] = f"P1\n# a comment\n{w} {h}\n" + "\n".join(" ".join(map(str, r)) for r in bits) + "\n"
    seeds["plain-packed.pbm"] = f"P1 {w} {h} " + "".join("".join(map(str, r)) for r in bits)
    seeds["plain.pgm"] = f"P2\n{w} {h}\n15\n" + "\n".join(
        " ".join("0" if b else "15" for b in r) for r in bits) + "\n"
    seeds["plain.ppm"] = f"P3 {w} {h} 255\n" + "\n".join(
        " ".join("200 20 20" if b else "255 255 255" for b in r) for r in bits) + "\n"
    seeds["raw.pbm"] = f"P4\n{w} {h}\n".encode() + b"".join(pack_row(r, 1) for r in bits)
    seeds["raw.pgm"] = f"P5\n{w} {h}\n255\n".encode() + bytes(0 if b else 255 for r in bits for b in r)
    seeds["raw16.pgm"] = f"P5\n#c\n{w} {h}\n65535\n".encode() + b"".join(
        struct.pack(">H", 0 if b else 65535) for r in bits for b in r)
    seeds["raw.ppm"] = f"P6\n{w} {h}\n255\n".encode() + b"".join(
        bytes((20, 20, 200) if b else (255, 255, 255)) for r in bits for b in r)
    seeds["raw16.ppm"] = f"P6 {w} {h} 1000\n".encode() + b"".join(
        struct.pack(">HHH", *((900, 0, 0) if b else (1000, 1000, 1000))) for r in bits for b in r)
    seeds["truncated.ppm"] = seeds["raw.ppm"][:100]
    seeds["maxval-over.pgm"] = b"P5 2 2 70000\n\x00\x00\x00\x00"
    seeds["sample-over-maxval.pgm"] = b"P2 2 1 3 4 1"
    return seeds


# ---------------------------------------------------------------- SVG

SVGS = {
    "rect-mm.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="10mm" viewBox="0 0 20 10">'
                   '<rect x="2" y="2" width="16" height="6" fill="#1040a0"/></svg>',
    "groups-transforms.svg":
        '<?xml version="1.0"?>\n<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 60">'
        '<g transform="translate(10 5) rotate(15)" fill="red"><circle cx="20" cy="20" r="15"/>'
        '<g transform="scale(0.5) skewX(20)"><path d="M0 0 L40 0 Q60 20 40 40 Z" fill="blue"/></g></g>'
        '<use href="#p" x="50"/><defs><path id="p" d="M10 40 h20 v10 h-20z" fill="green"/></defs></svg>',
    "css.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="3cm" height="2cm" viewBox="0 0 30 20">'
               '<style>.a{fill:#c03030} #b{fill:none;stroke:#203080;stroke-width:2} '
               '@import url(other.css); rect:hover{fill:red}</style>'
               '<rect class="a" x="1" y="1" width="12" height="8"/><circle id="b" cx="20" cy="10" r="6"/></svg>',
    "external-refs.svg":
        '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
        'xmlns:xi="http://www.w3.org/2001/XInclude" width="40" height="40">'
        '<image href="file:///etc/passwd" width="40" height="40"/><image xlink:href="http://example.com/a.png" '
        'width="10" height="10"/><use href="other.svg#shape"/><xi:include href="/etc/hostname" parse="text"/>'
        '<rect x="5" y="5" width="20" height="20" fill="url(other.svg#grad)" stroke="black"/></svg>',
    "data-url.svg":
        '<svg xmlns="http://www.w3.org/2000/svg" width="16" height="16"><image width="16" height="16" '
        'href="data:image/svg+xml;utf8,&lt;svg xmlns=&quot;http://www.w3.org/2000/svg&quot; width=&quot;4&quot; '
        'height=&quot;4&quot;&gt;&lt;rect width=&quot;4&quot; height=&quot;2&quot;/&gt;&lt;/svg&gt;"/></svg>',
    "stroke-only.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="50pt" height="30pt" viewBox="0 0 50 30">'
                       '<polyline points="5,25 15,5 25,25 35,5 45,25" fill="none" stroke="#000" stroke-width="3" '
                       'stroke-linejoin="round" marker-end="url(#m)"/><marker id="m" markerWidth="4" '
                       'markerHeight="4"><rect width="4" height="4"/></marker></svg>',
    "clip-mask-filter.svg":
        '<svg xmlns="http://www.w3.org/2000/svg" width="1in" height="1in" viewBox="0 0 96 96">'
        '<defs><clipPath id="c"><circle cx="48" cy="48" r="30"/></clipPath>'
        '<mask id="k"><rect width="96" height="48" fill="white"/></mask>'
        '<filter id="f"><feGaussianBlur stdDeviation="2"/></filter>'
        '<linearGradient id="g"><stop offset="0" stop-color="red"/><stop offset="1" stop-color="blue"/>'
        '</linearGradient></defs>'
        '<rect width="96" height="96" fill="url(#g)" clip-path="url(#c)" mask="url(#k)"/>'
        '<circle cx="20" cy="80" r="8" filter="url(#f)" opacity="0.8"/></svg>',
    "text.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="60" height="20"><text x="2" y="16" '
                'font-family="Liberation Sans" font-size="16">Satin</text></svg>',
    "viewbox-only.svg": '<svg xmlns="http://www.w3.org/2000/svg" viewBox="-10 -10 20 20">'
                        '<ellipse rx="8" ry="4" transform="matrix(1 0.5 -0.5 1 0 0)"/></svg>',
    "width-only.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="5em" viewBox="0 0 10 4">'
                      '<path d="M1 1h8v2H1z" fill-rule="evenodd"/></svg>',
    "percent.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="50%" height="100" viewBox="0 0 10 10">'
                   '<rect width="5" height="5"/></svg>',
    "empty-drawing.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><g/></svg>',
    "far-away.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">'
                    '<rect x="1e9" y="1e9" width="1e9" height="1" /><rect width="3" height="3"/></svg>',
    "doctype-entities.svg":
        '<?xml version="1.0"?>\n<!DOCTYPE svg [<!ENTITY a "&#x3C;rect width=\'4\' height=\'4\'/&#x3E;">]>\n'
        '<!-- comment --><svg xmlns="http://www.w3.org/2000/svg" width="8" height="8">&a;</svg>',
    "switch-symbol.svg":
        '<svg xmlns="http://www.w3.org/2000/svg" width="30" height="30"><symbol id="s" viewBox="0 0 2 2">'
        '<circle cx="1" cy="1" r="1"/></symbol><switch><use href="#s" width="20" height="20" '
        'systemLanguage="en"/><rect width="1" height="1"/></switch>'
        '<a href="https://example.com"><rect x="22" y="22" width="6" height="6" rx="2"/></a></svg>',
}


# ---------------------------------------------------------------- design files

def docs_example():
    text = open(os.path.join(ROOT, "docs", "design-json.md"), encoding="utf-8").read()
    start = text.index("<!-- example: design file -->")
    start = text.index("```json", start) + len("```json")
    return text[start:text.index("```", start)].strip() + "\n"


def designs(cli):
    seeds = {"docs-example.json": docs_example()}
    example = json.loads(seeds["docs-example.json"])
    sewn = json.loads(json.dumps(example))
    sewn["stitches"] = {"width_mm": 1.6, "height_mm": 1.6,
                        "threads": [{"r": 20, "g": 60, "b": 160, "name": "satinflow blue"}],
                        "commands": [["jump", "jump", 0.3, 0.2], ["stitch", "lock", 0.35, 0.2],
                                     ["stitch", "satin", 1.2, 0.3], ["stitch", "satin", 0.3, 0.5],
                                     ["trim", "jump", 0.3, 0.5], ["color_change", "jump", 0.3, 0.5]]}
    sewn["stitches"]["threads"].append({"r": 200, "g": 0, "b": 0, "name": "red"})
    seeds["docs-example-sewn.json"] = json.dumps(sewn, separators=(",", ":"))
    seeds["not-a-design.json"] = '{"format": "satinflow-skeleton", "version": 1}'
    seeds["wrong-version.json"] = '{"format": "satinflow-design", "version": [1, {"a": null}]}'
    # A version nested deep: the reader wrote it into its message, one level
    # of recursion each (a million levels overflowed the stack).
    seeds["deep-version.json"] = '{"format":"satinflow-design","version":' + "[" * 4000 + "]" * 4000 + "}"
    if not cli:
        return seeds
    with tempfile.TemporaryDirectory() as tmp:
        inputs = {
            "ring": png(24, 20, 0, 8, lambda x, y: (0 if shape(x, y, 24, 20) else 255,)),
            "two-colours": png(24, 20, 2, 8, lambda x, y: (200, 20, 20) if shape(x, y, 24, 20) and x < 12 else
                               (20, 20, 200) if shape(x, y, 24, 20) else (255, 255, 255)),
            "bar": png(30, 8, 0, 8, lambda x, y: (0 if 1 < y < 6 and 1 < x < 28 else 255,)),
        }
        for name, data in inputs.items():
            path = os.path.join(tmp, name + ".png")
            with open(path, "wb") as f:
                f.write(data)
            for variant, extra in (("", []), ("-linear", ["--linear", "--width-mm", "6"])):
                out = os.path.join(tmp, "out")
                subprocess.run([cli, "digitize", path, "-o", out] + extra, check=True, stdout=subprocess.DEVNULL)
                with open(os.path.join(out, name + ".design.json"), encoding="utf-8") as f:
                    design = json.load(f)
                design["source"] = name + ".png"  # not the temporary folder's path
                # Compact, so that the seeds stay under the harness's -max_len.
                seeds[name + variant + ".json"] = json.dumps(design, separators=(",", ":"))
    return seeds


# ---------------------------------------------------------------- text and fonts

SUBSET_C = r"""
#include <hb.h>
#include <hb-subset.h>
#include <stdio.h>
/* argv: font, text, output. Keeps the glyphs of the text, hinting dropped. */
int main(int argc, char **argv) {
    if (argc != 4) return 2;
    hb_blob_t *blob = hb_blob_create_from_file(argv[1]);
    hb_face_t *face = hb_face_create(blob, 0);
    hb_subset_input_t *in = hb_subset_input_create_or_fail();
    hb_set_t *cps = hb_subset_input_unicode_set(in);
    for (const char *p = argv[2]; *p; ++p) hb_set_add(cps, (unsigned char)*p);
    hb_subset_input_set_flags(in, HB_SUBSET_FLAGS_NO_HINTING);
    hb_face_t *sub = hb_subset_or_fail(face, in);
    if (!sub) return 1;
    hb_blob_t *out = hb_face_reference_blob(sub);
    unsigned n = 0;
    const char *data = hb_blob_get_data(out, &n);
    FILE *f = fopen(argv[3], "wb");
    if (!f || fwrite(data, 1, n, f) != n) return 1;
    return fclose(f) != 0;
}
"""


def subset_fonts():
    """Small subsets of Liberation fonts (HarfBuzz's subsetter), or none."""
    fonts = {}
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "subset.c")
        exe = os.path.join(tmp, "subset")
        with open(src, "w") as f:
            f.write(SUBSET_C)
        flags = subprocess.run(["pkg-config", "--cflags", "--libs", "harfbuzz-subset"], capture_output=True, text=True)
        if flags.returncode != 0 or subprocess.run(["cc", src, "-o", exe] + flags.stdout.split()).returncode != 0:
            print("make_corpus: no HarfBuzz subsetter; no font seeds")
            return fonts
        for name, font, text in (("sans-subset.ttf", "LiberationSans-Regular.ttf", "SatinHqAO"),
                                 ("serif-bold-subset.ttf", "LiberationSerif-Bold.ttf", "Satin HqAO"),
                                 ("mono-subset.ttf", "LiberationMono-Regular.ttf", "AO")):
            out = os.path.join(tmp, name)
            if subprocess.run([exe, os.path.join(FONT_DIR, font), text, out]).returncode == 0:
                fonts[name] = open(out, "rb").read()
    return fonts


def bdf_font():
    """A BDF bitmap font, one 32-pixel strike (the harness renders at 32 px
    an em), glyphs 1 bit a pixel: the input that found render_text copying
    such rows as if they were 8 bits a pixel."""
    glyphs = ""
    for ch in "SAHOq":
        rows = "".join("FFFF\n" if y < 2 or y in (12, 13) else "C003\n" for y in range(24))
        glyphs += (f"STARTCHAR {ch}\nENCODING {ord(ch)}\nSWIDTH 500 0\nDWIDTH 18 0\nBBX 16 24 0 0\n"
                   f"BITMAP\n{rows}ENDCHAR\n")
    return ("STARTFONT 2.1\nFONT -satinflow-box-medium-r-normal--32-320-75-75-c-160-iso10646-1\n"
            "SIZE 32 75 75\nFONTBOUNDINGBOX 16 32 0 -8\nSTARTPROPERTIES 5\nPIXEL_SIZE 32\nFONT_ASCENT 24\n"
            "FONT_DESCENT 8\nCHARSET_REGISTRY \"ISO10646\"\nCHARSET_ENCODING \"1\"\nENDPROPERTIES\n"
            f"CHARS 5\n{glyphs}ENDFONT\n")


TEXTS = {
    "word": "\x00\x30Satin",
    "lines": "\x00\x10Hq\nsatin\r\nflow",
    "sized": "\x00\xd0Ag",
    "latin-marks": "\x00\x20A\u0301 e\u0308 \u00c5\u00df\ufb01",
    "arabic": "\x00\x20\u0633\u0644\u0627\u0645",
    "hebrew-mixed": "\x00\x20abc \u05e9\u05dc\u05d5\u05dd 123",
    "cjk-missing": "\x00\x20\u6f22\u5b57 A",
    "emoji": "\x00\x20\U0001f600 ok",
    "spaces": "\x00\x20 \t \n ",
    "invalid-utf8": b"\x00\x20ab\xc3\x28\xed\xa0\x80\xf4\x90\x80\x80",
    "patched-head": b"\x01\x04Hq A" + bytes([0, 0, 4, 0xff, 0, 0, 12, 0x00, 0, 0, 0x20, 0x7f]),
    "patched-tables": b"\x04\x00" + bytes([0, 1, 0x2c, 0xff, 0, 2, 0x10, 0x00, 0, 0x10, 0x00, 0x80,
                                             0, 0x40, 0x00, 0xff, 1, 0, 0, 0]),
}


# ---------------------------------------------------------------- server

def server(image_seeds):
    seeds = {
        "route-root": "\x00/",
        "route-asset": "\x00/assets/index.html",
        "route-design": "\x00/api/designs/0123456789abcdef0123456789abcdef/design.dst",
        "route-dotdot": "\x00/api/designs/0123456789abcdef0123456789abcdef/../design.json",
        "route-health": "\x00/api/health",
        "route-digitize": "\x00/api/digitize",
        "route-trailing": "\x00/api/health/",
        "form": "\x01width_mm=20\nunderlay=edge-zigzag\nwide=fill\nT=1.5\nname=my-logo\ninvert=on",
        "form-bad": "\x01colors=2.5\nthreshold= 0.4 \npreview-jumps=maybe\nfont=Liberation Sans",
        "form-lettering": "\x39font=Liberation Sans\nheight_mm=8",
        "json": '\x02{"text": "Hi", "height_mm": 12, "continuity": "tangent", "linear": true, "colors": "3"}',
        "json-bad": '\x02{"text": "x", "scale": 1e400, "dpi": [1], "name": "a b"}',
        "json-deep": "\x02" + "[" * 50 + "]" * 50,
        "size-pnm": "\x03P5 #c\n 4 2 255\n" + "\x00" * 8,
        "text": '\x05{"height_mm": 6}\nSa',
        "text-plain": "\x05\nAo",
        "text-bad": b'\x05{"font": "Nope"}\n\xc3',
    }
    # Re-sewing and the mouse tool on the harness's kept designs: 0 a ring
    # (shape 1, centre (18, 20), radii 7 to 15) and a bar (shape 0, x 36-43,
    # y 4-35), 1 the same in two colours, 2 the lettering "Hq".
    seeds["resew-edits"] = "\x06\x00" + json.dumps({"edits": [
        {"op": "add", "shape": 1, "center": [18, 9], "angle_deg": 90},
        {"op": "set", "shape": 0, "line": 0, "center": [39.5, 20], "angle_deg": 0},
        {"op": "delete", "shape": 1, "line": 0}], "underlay": "edge", "preview_jumps": True})
    seeds["resew-colours"] = "\x06\x01" + json.dumps({"edits": [
        {"op": "add", "shape": 0, "center": [39, 30], "angle_deg": 45.5}], "wide": "fill", "name": "c2"})
    seeds["resew-lettering"] = "\x06\x02" + json.dumps({"zigzag_spacing": 0.5, "edits": []})
    seeds["resew-bad"] = "\x06\x00" + json.dumps({"edits": [
        {"op": "set", "shape": 9, "line": 0, "center": [1e300, -1e300], "angle_deg": 1e300}], "width_mm": 4})
    for k, (x, y) in enumerate(((18.0, 9.0), (39.5, 20.0), (-1e300, 1e300), (0.0, -0.0), (24.0, 20.0),
                                 (2147483648.0, -2147483649.0), (4294967296.0 + 18, 20.0))):
        seeds[f"point-{k}"] = b"\x07" + bytes([k % 3]) + struct.pack("<dd", x, y)
    for name in ("grey8.png", "palette-trns.png", "plain.pbm", "raw16.ppm", "truncated-idat.png"):
        data = image_seeds[name]
        data = data if isinstance(data, bytes) else data.encode()
        seeds["size-" + name] = b"\x03" + data
        seeds["upload-" + name] = b"\x04" + data
    seeds["upload-rect.svg"] = "\x04width_mm=12\n\n" + SVGS["groups-transforms.svg"]
    seeds["upload-options-rgb8.png"] = b"\x04width_mm=15\nzigzag_spacing=0.5\nmax_satin_width=2\n\n" + image_seeds[
        "rgb8.png"]
    return seeds


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", help="a built satinflow program, for the design files")
    args = ap.parse_args()
    for harness in ("fuzz_image", "fuzz_svg", "fuzz_design_json", "fuzz_text", "fuzz_server"):
        shutil.rmtree(os.path.join(CORPUS, harness), ignore_errors=True)
    image_seeds = images()
    for name, data in image_seeds.items():
        write("fuzz_image", name, data)
    for name, data in SVGS.items():
        write("fuzz_svg", name, data)
    write("fuzz_svg", "not-svg.png", image_seeds["one-pixel.png"])
    for name, data in designs(args.cli).items():
        write("fuzz_design_json", name, data)
    for name, data in TEXTS.items():
        write("fuzz_text", name, data)
    write("fuzz_text", "font-bitmap.bdf", "\x02" + bdf_font())
    for name, data in subset_fonts().items():
        write("fuzz_text", "font-" + name, b"\x02" + data)
    for name, data in server(image_seeds).items():
        write("fuzz_server", name, data)


if __name__ == "__main__":
    main()
