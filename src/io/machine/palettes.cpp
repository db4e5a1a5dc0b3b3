// Palette tables and the nearest-colour choice.
//
// The RGB values are the palettes as published by pyembroidery
// (github.com/EmbroidePy/pyembroidery, EmbThreadJef.py and EmbThreadPec.py,
// which Ink/Stitch uses). Entry i of each table is palette index i + 1
// (index 0 is a placeholder in both formats).
#include "io/machine/palettes.hpp"

#include "color/lab.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace satinflow::machine {

namespace {

// Janome's 78 thread colours, 0xRRGGBB, with their names.
constexpr std::array<uint32_t, 78> jef_palette = {
    0x000000,  //  1 black
    0xffffff,  //  2 white
    0xffff17,  //  3 yellow
    0xff6600,  //  4 orange
    0x2f5933,  //  5 olive green
    0x237336,  //  6 green
    0x65c2c8,  //  7 sky
    0xab5a96,  //  8 purple
    0xf669a0,  //  9 pink
    0xff0000,  // 10 red
    0xb1704e,  // 11 brown
    0x0b2f84,  // 12 blue
    0xe4c35d,  // 13 gold
    0x481a05,  // 14 dark brown
    0xac9cc7,  // 15 pale violet
    0xfcf294,  // 16 pale yellow
    0xf999b7,  // 17 pale pink
    0xfab381,  // 18 peach
    0xc9a480,  // 19 beige
    0x970533,  // 20 wine red
    0xa0b8cc,  // 21 pale sky
    0x7fc21c,  // 22 yellow green
    0xe5e5e5,  // 23 silver grey
    0x889b9b,  // 24 grey
    0x98d6bd,  // 25 pale aqua
    0xb2e1e3,  // 26 baby blue
    0x368ba0,  // 27 powder blue
    0x4f83ab,  // 28 bright blue
    0x386a91,  // 29 slate blue
    0x071650,  // 30 navy blue
    0xf999a2,  // 31 salmon pink
    0xf9676b,  // 32 coral
    0xe3311f,  // 33 burnt orange
    0xe2a188,  // 34 cinnamon
    0xb59474,  // 35 umber
    0xe4cf99,  // 36 blond
    0xffcb00,  // 37 sunflower
    0xe1add4,  // 38 orchid pink
    0xc3007e,  // 39 peony purple
    0x80004b,  // 40 burgundy
    0x540571,  // 41 royal purple
    0xb10525,  // 42 cardinal red
    0xcae0c0,  // 43 opal green
    0x899856,  // 44 moss green
    0x5c941a,  // 45 meadow green
    0x003114,  // 46 dark green
    0x5dae94,  // 47 aquamarine
    0x4cbf8f,  // 48 emerald green
    0x007772,  // 49 peacock green
    0x595b61,  // 50 dark grey
    0xfffff2,  // 51 ivory white
    0xb15818,  // 52 hazel
    0xcb8a07,  // 53 toast
    0x986c80,  // 54 salmon
    0x98692d,  // 55 cocoa brown
    0x4d3419,  // 56 sienna
    0x4c330b,  // 57 sepia
    0x33200a,  // 58 dark sepia
    0x523a97,  // 59 violet blue
    0x0d217e,  // 60 blue ink
    0x1e77ac,  // 61 sola blue
    0xb2dd53,  // 62 green dust
    0xf33689,  // 63 crimson
    0xde649e,  // 64 floral pink
    0x984161,  // 65 wine
    0x4c5612,  // 66 olive drab
    0x4c881f,  // 67 meadow
    0xe4de79,  // 68 mustard
    0xcb8a1a,  // 69 yellow ochre
    0xcba21c,  // 70 old gold
    0xff9805,  // 71 honey dew
    0xfcb257,  // 72 tangerine
    0xffe505,  // 73 canary yellow
    0xf0331f,  // 74 vermilion
    0x1a842d,  // 75 bright green
    0x386cae,  // 76 ocean blue
    0xe3c4b4,  // 77 beige grey
    0xe3ac81,  // 78 bamboo
};

// Brother's 64 PEC thread colours, 0xRRGGBB, with their names.
constexpr std::array<uint32_t, 64> pec_palette = {
    0x0e1f7c,  //  1 prussian blue
    0x0a55a3,  //  2 blue
    0x008777,  //  3 teal green
    0x4b6baf,  //  4 cornflower blue
    0xed171f,  //  5 red
    0xd15c00,  //  6 reddish brown
    0x913697,  //  7 magenta
    0xe49acb,  //  8 light lilac
    0x915fac,  //  9 lilac
    0x9ed67d,  // 10 mint green
    0xe8a900,  // 11 deep gold
    0xfeba35,  // 12 orange
    0xffff00,  // 13 yellow
    0x70bc1f,  // 14 lime green
    0xba9800,  // 15 brass
    0xa8a8a8,  // 16 silver
    0x7d6f00,  // 17 russet brown
    0xffffb3,  // 18 cream brown
    0x4f5556,  // 19 pewter
    0x000000,  // 20 black
    0x0b3d91,  // 21 ultramarine
    0x770176,  // 22 royal purple
    0x293133,  // 23 dark grey
    0x2a1301,  // 24 dark brown
    0xf64a8a,  // 25 deep rose
    0xb27624,  // 26 light brown
    0xfcbbc5,  // 27 salmon pink
    0xfe370f,  // 28 vermilion
    0xf0f0f0,  // 29 white
    0x6a1c8a,  // 30 violet
    0xa8ddc4,  // 31 seacrest
    0x2584bb,  // 32 sky blue
    0xfeb343,  // 33 pumpkin
    0xfff36b,  // 34 cream yellow
    0xd0a660,  // 35 khaki
    0xd15400,  // 36 clay brown
    0x66ba49,  // 37 leaf green
    0x134a46,  // 38 peacock blue
    0x878787,  // 39 grey
    0xd8ccc6,  // 40 warm grey
    0x435607,  // 41 dark olive
    0xfdd9de,  // 42 flesh pink
    0xf993bc,  // 43 pink
    0x003822,  // 44 deep green
    0xb2afd4,  // 45 lavender
    0x686ab0,  // 46 wisteria violet
    0xefe3b9,  // 47 beige
    0xf73866,  // 48 carmine
    0xb54b64,  // 49 amber red
    0x132b1a,  // 50 olive green
    0xc70156,  // 51 dark fuchsia
    0xfe9e32,  // 52 tangerine
    0xa8deeb,  // 53 light blue
    0x00673e,  // 54 emerald green
    0x4e2990,  // 55 purple
    0x2f7e20,  // 56 moss green
    0xffcccc,  // 57 flesh pink
    0xffd911,  // 58 harvest gold
    0x095ba6,  // 59 electric blue
    0xf0f970,  // 60 lemon yellow
    0xe3f35b,  // 61 fresh green
    0xff9900,  // 62 orange
    0xfff08d,  // 63 cream yellow
    0xffc8c8,  // 64 applique
};

Lab lab_of(uint32_t rgb) { return to_lab(Rgb8{uint8_t(rgb >> 16), uint8_t(rgb >> 8), uint8_t(rgb)}); }

// 1-based index of the nearest entry other than `excluded`; the first of
// equals, so the choice is deterministic.
template <size_t N>
int nearest(const std::array<uint32_t, N>& palette, const Thread& t, int excluded = 0) {
    const Lab want = to_lab(Rgb8{t.r, t.g, t.b});
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < N; ++i) {
        if (int(i) + 1 == excluded) continue;
        const double d = delta_e2(want, lab_of(palette[i]));
        if (d < best_d) {
            best_d = d;
            best = int(i) + 1;
        }
    }
    return best;
}

}  // namespace

int pec_palette_index(const Thread& thread) { return nearest(pec_palette, thread); }

std::vector<int> jef_palette_indices(const std::vector<Thread>& block_threads) {
    std::vector<int> out;
    out.reserve(block_threads.size());
    for (const Thread& t : block_threads) out.push_back(nearest(jef_palette, t, out.empty() ? 0 : out.back()));
    return out;
}

}  // namespace satinflow::machine
