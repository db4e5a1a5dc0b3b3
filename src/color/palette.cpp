// Votes of flat pixels, grouped in CIE Lab into thread colours (the rule is
// in palette.hpp). Votes are counted per exact colour, then per bin of 5 bits
// a channel so that the grouping's cost depends on how many colours the image
// has, not on its size.
#include "color/palette.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

namespace satinflow {

std::vector<uint8_t> flat_pixels(const ColorRaster& r, int step) {
    const int w = r.width, h = r.height;
    std::vector<uint8_t> flat(size_t(w) * h, 0);
    // Every channel within step; written without branches (and the pairs
    // below with & rather than &&), so that the loops run on vectors.
    auto close = [&](uint32_t a, uint32_t b) {
        const int dr = std::abs(int(a >> 16 & 0xff) - int(b >> 16 & 0xff));
        const int dg = std::abs(int(a >> 8 & 0xff) - int(b >> 8 & 0xff));
        const int db = std::abs(int(a & 0xff) - int(b & 0xff));
        return uint8_t((dr <= step) & (dg <= step) & (db <= step));
    };
    if (w < 3 || h < 3) return flat;
    // Each pair of neighbours compared once: `right[x]` for (x, y) and
    // (x + 1, y), `down[x]` for (x, y) and (x, y + 1), both opaque.
    std::vector<uint8_t> right(w), down_above(w), down(w);
    const auto pairs = [&](int y, std::vector<uint8_t>& d) {
        const size_t row = size_t(y) * w;
        for (int x = 0; x < w; ++x) {
            const size_t i = row + x;
            d[x] = r.opaque[i] & r.opaque[i + w] & close(r.rgb[i], r.rgb[i + w]);
        }
    };
    pairs(0, down_above);
    for (int y = 1; y + 1 < h; ++y) {
        const size_t row = size_t(y) * w;
        pairs(y, down);
        for (int x = 0; x + 1 < w; ++x)
            right[x] = r.opaque[row + x] & r.opaque[row + x + 1] & close(r.rgb[row + x], r.rgb[row + x + 1]);
        uint8_t* __restrict out = flat.data() + row;  // (bytes may alias anything: say they do not)
        const uint8_t* __restrict rt = right.data();
        const uint8_t* __restrict da = down_above.data();
        const uint8_t* __restrict dn = down.data();
        for (int x = 1; x + 1 < w; ++x) out[x] = rt[x - 1] & rt[x] & da[x] & dn[x];
        down_above.swap(down);
    }
    return flat;
}

namespace {

struct Bin {
    int64_t votes = 0;
    double sum[3] = {0, 0, 0};  // of the votes' colours
    uint32_t mode = 0;          // the exact colour with most votes in the bin
    int64_t mode_votes = 0;
    Lab lab;                    // of the mean colour
    int group = -1;             // thread colour it joined; -2: the background
};

uint32_t bin_key(uint32_t c) { return (c >> 3 & 0x1f) | (c >> 11 & 0x1f) << 5 | (c >> 19 & 0x1f) << 10; }

std::vector<Bin> vote(const ColorRaster& r, const std::vector<uint8_t>& flat) {
    std::unordered_map<uint32_t, int64_t> exact;
    uint32_t last = 0;
    int64_t* last_count = nullptr;
    for (size_t i = 0; i < flat.size(); ++i) {
        if (!flat[i]) continue;
        const uint32_t c = r.rgb[i];
        if (!last_count || c != last) {
            last = c;
            last_count = &exact[c];
        }
        ++*last_count;
    }
    // In colour order, so that equal counts resolve the same way every run.
    std::vector<std::pair<uint32_t, int64_t>> colours(exact.begin(), exact.end());
    std::sort(colours.begin(), colours.end());
    std::unordered_map<uint32_t, size_t> index;
    std::vector<Bin> bins;
    for (const auto& [c, n] : colours) {
        auto [it, fresh] = index.emplace(bin_key(c), bins.size());
        if (fresh) bins.emplace_back();
        Bin& b = bins[it->second];
        b.votes += n;
        b.sum[0] += double(c >> 16) * n, b.sum[1] += double(c >> 8 & 0xff) * n, b.sum[2] += double(c & 0xff) * n;
        if (n > b.mode_votes) b.mode = c, b.mode_votes = n;
    }
    for (Bin& b : bins) {
        const double k = 1.0 / double(b.votes);
        b.lab = to_lab(Rgb8{uint8_t(std::lround(b.sum[0] * k)), uint8_t(std::lround(b.sum[1] * k)),
                            uint8_t(std::lround(b.sum[2] * k))});
    }
    // Most votes first; equal counts by colour.
    std::stable_sort(bins.begin(), bins.end(), [](const Bin& a, const Bin& b) { return a.votes > b.votes; });
    return bins;
}

// The votes still free within `r2` (squared Delta E) of bin c.
int64_t support(const std::vector<Bin>& bins, size_t c, double r2) {
    int64_t s = 0;
    for (const Bin& b : bins)
        if (b.group == -1 && delta_e2(b.lab, bins[c].lab) <= r2) s += b.votes;
    return s;
}

void take(std::vector<Bin>& bins, const Lab& centre, double r2, int group) {
    for (Bin& b : bins)
        if (b.group == -1 && delta_e2(b.lab, centre) <= r2) b.group = group;
}

}  // namespace

std::vector<Rgb8> find_palette(const ColorRaster& r, const std::vector<uint8_t>& flat, const PaletteOptions& o) {
    std::vector<Bin> bins = vote(r, flat);
    const double r2 = o.tolerance * o.tolerance;
    if (o.background) take(bins, to_lab(*o.background), r2, -2);
    const int limit = o.colors > 0 ? o.colors : o.max_colors;
    // Seeds: the most voted bins; their support changes only near a colour
    // just taken.
    const size_t seeds = std::min<size_t>(bins.size(), 256);
    std::vector<int64_t> sup(seeds);
    for (size_t c = 0; c < seeds; ++c) sup[c] = bins[c].group == -1 ? support(bins, c, r2) : 0;
    std::vector<Rgb8> palette;
    while (int(palette.size()) < limit) {
        size_t best = seeds;
        for (size_t c = 0; c < seeds; ++c)
            if (bins[c].group == -1 && (best == seeds || sup[c] > sup[best])) best = c;
        if (best == seeds) break;
        if (o.colors <= 0 && sup[best] < o.min_votes) break;
        const int group = int(palette.size());
        const Lab centre = bins[best].lab;
        take(bins, centre, r2, group);
        // The thread colour: the exact colour most votes agree on, else the mean.
        int64_t votes = 0, mode_votes = 0;
        uint32_t mode = 0;
        double sum[3] = {0, 0, 0};
        for (const Bin& b : bins) {
            if (b.group != group) continue;
            votes += b.votes;
            for (int k = 0; k < 3; ++k) sum[k] += b.sum[k];
            if (b.mode_votes > mode_votes) mode = b.mode, mode_votes = b.mode_votes;
        }
        palette.push_back(2 * mode_votes > votes
                              ? unpack(mode)
                              : Rgb8{uint8_t(std::lround(sum[0] / votes)), uint8_t(std::lround(sum[1] / votes)),
                                     uint8_t(std::lround(sum[2] / votes))});
        for (size_t c = 0; c < seeds; ++c)
            if (bins[c].group == -1 && delta_e2(bins[c].lab, centre) <= 4 * r2) sup[c] = support(bins, c, r2);
    }
    return palette;
}

}  // namespace satinflow
