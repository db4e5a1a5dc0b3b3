// Foreground weights: how much each pixel belongs to the shape, by alpha, by
// colour distance to the border colour, or by a luminance threshold (the
// rules are documented in foreground.hpp). One refinement: an alpha channel
// with the same value everywhere is ignored, since it cannot tell shape from
// background (samples/B.png is grey+alpha, fully opaque, white on black).

#include "raster/foreground.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "satinflow/error.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace satinflow {
namespace {

constexpr double kMaxSample = 65535.0;

// Number of colour channels (alpha excluded).
int colour_channels(const Image& image) { return image.channels >= 3 ? 3 : 1; }

// Luminance in [0, 1] of the colour channels of one pixel.
double luminance(const uint16_t* p, int colour) {
    if (colour == 1) return p[0] / kMaxSample;
    return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / kMaxSample;
}

// Packs up to three 16-bit colour channels into one key whose numeric order
// is the lexicographic order of the channels.
uint64_t colour_key(const uint16_t* p, int colour) {
    if (colour == 1) return p[0];
    return (uint64_t(p[0]) << 32) | (uint64_t(p[1]) << 16) | p[2];
}

// The most frequent colour over the pixels of the outer border (each pixel
// counted once); ties go to the lexicographically smallest colour.
uint64_t border_colour(const Image& image, int colour) {
    const int w = image.width, h = image.height;
    std::vector<uint64_t> keys;
    keys.reserve(2 * size_t(w) + 2 * size_t(h));
    for (int x = 0; x < w; ++x) {
        keys.push_back(colour_key(image.pixel(x, 0), colour));
        if (h > 1) keys.push_back(colour_key(image.pixel(x, h - 1), colour));
    }
    for (int y = 1; y + 1 < h; ++y) {
        keys.push_back(colour_key(image.pixel(0, y), colour));
        if (w > 1) keys.push_back(colour_key(image.pixel(w - 1, y), colour));
    }
    std::sort(keys.begin(), keys.end());
    uint64_t best = keys.front();
    size_t best_count = 0;
    for (size_t i = 0; i < keys.size();) {
        size_t j = i;
        while (j < keys.size() && keys[j] == keys[i]) ++j;
        if (j - i > best_count) {  // strict: the first (smallest) colour wins ties
            best = keys[i];
            best_count = j - i;
        }
        i = j;
    }
    return best;
}

// The border colour's channels (the first alone for grey; the others 0).
std::array<int64_t, 3> border_channels(const Image& image, int colour) {
    const uint64_t key = border_colour(image, colour);
    if (colour == 1) return {int64_t(key), 0, 0};
    return {int64_t(key >> 32), int64_t((key >> 16) & 0xFFFF), int64_t(key & 0xFFFF)};
}

// One past the last pixel of the run of pixels equal to pixel i (all their
// samples; pixels of CH samples, n pixels): pixel m equals pixel m + 1 where
// samples k and k + CH agree for every k of pixel m, so the run ends at the
// pixel of the first sample that differs from the one CH further on.
template <size_t CH>
size_t run_end_of(const uint16_t* s, size_t i, size_t n) {
    size_t k = i * CH;
    const size_t last = (n - 1) * CH;  // samples k < last have a sample CH further on
#if defined(__SSE2__)
    while (k + 8 <= last) {
        const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + k));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + k + CH));
        const unsigned same = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi16(a, b)));
        if (same != 0xFFFFu) return (k + size_t(std::countr_zero(~same)) / 2) / CH + 1;
        k += 8;
    }
#endif
    while (k < last && s[k] == s[k + CH]) ++k;
    return k / CH + 1;
}

// The same for 3 or 4 channels (colour, and alpha that does not vary).
size_t run_end(const uint16_t* samples, size_t i, size_t n, int channels) {
    return channels == 4 ? run_end_of<4>(samples, i, n) : run_end_of<3>(samples, i, n);
}

void check_image(const Image& image) {
    if (image.width < 0 || image.height < 0 || image.channels < 1 || image.channels > 4 ||
        image.samples.size() != size_t(image.width) * image.height * image.channels)
        throw std::invalid_argument("foreground_weight: inconsistent image");
}

}  // namespace

// True when the image has an alpha channel that varies. A constant alpha
// (typically fully opaque, as in many grey+alpha exports) says nothing about
// the shape, so such an image is treated as if it had no alpha.
bool alpha_varies(const Image& image) {
    if (!image.has_alpha() || image.samples.empty()) return false;
    const int channels = image.channels;
    const uint16_t first = image.samples[channels - 1];
    // Blocks of pixels compared without an exit inside (so on vectors),
    // then the block's verdict.
    const uint16_t* a = image.samples.data() + (channels - 1);
    const size_t n = image.samples.size() / size_t(channels);
    constexpr size_t kBlock = 512;
    for (size_t i0 = 0; i0 < n; i0 += kBlock) {
        const size_t i1 = std::min(n, i0 + kBlock);
        uint16_t diff = 0;
        for (size_t i = i0; i < i1; ++i) diff |= uint16_t(a[i * size_t(channels)] ^ first);
        if (diff) return true;
    }
    return false;
}

namespace {

// Computes every pixel's weight and hands it to emit(i, w), in pixel order.
template <class Emit>
void for_each_weight(const Image& image, const ForegroundOptions& options, Emit&& emit_raw) {
    check_image(image);
    const bool use_threshold = !(options.threshold < 0.0);  // NaN counts as given
    if (use_threshold && !(options.threshold <= 1.0))
        throw InputError("threshold must be between 0 and 1, got " +
                         std::to_string(options.threshold));

    const size_t n = size_t(image.width) * image.height;
    if (n == 0) return;
    auto emit = [&](size_t i, float v) { emit_raw(i, options.invert ? 1.0f - v : v); };

    const int channels = image.channels;
    const int colour = colour_channels(image);
    const uint16_t* samples = image.samples.data();
    const bool use_alpha = alpha_varies(image);

    if (use_threshold) {
        // Dark shapes on light paper; with alpha, only opaque pixels count.
        for (size_t i = 0; i < n; ++i) {
            const uint16_t* p = samples + i * channels;
            bool opaque = !use_alpha || p[channels - 1] > kMaxSample / 2;
            emit(i, (opaque && luminance(p, colour) < options.threshold) ? 1.0f : 0.0f);
        }
    } else if (use_alpha) {
        for (size_t i = 0; i < n; ++i) emit(i, float(samples[i * channels + channels - 1] / kMaxSample));
    } else {
        // Distance to the border colour, scaled so that the farthest pixel is 1.
        const std::array<int64_t, 3> channel = border_channels(image, colour);
        const double border[3] = {double(channel[0]), double(channel[1]), double(channel[2])};
        auto distance2 = [&](size_t i) {
            const uint16_t* p = samples + i * channels;
            double sum = 0.0;
            for (int c = 0; c < colour; ++c) {
                double d = p[c] - border[c];
                sum += d * d;
            }
            return sum;
        };
        // Two passes (largest distance first) rather than a buffer of distances.
        double max_distance2 = 0.0;
        for (size_t i = 0; i < n; ++i) max_distance2 = std::max(max_distance2, distance2(i));
        const double inv_max = max_distance2 > 0.0 ? 1.0 / std::sqrt(max_distance2) : 0.0;
        auto weight = [&](double d2) { return float(std::min(1.0, std::sqrt(d2) * inv_max)); };
        if (colour == 1 && n > 65536) {
            // Grey: the weight depends on the sample alone; a table of the
            // same expression gives the same floats for far less work.
            std::vector<float> table(65536);
            for (int v = 0; v < 65536; ++v) table[v] = weight((v - border[0]) * (v - border[0]));
            for (size_t i = 0; i < n; ++i) emit(i, table[samples[i * channels]]);
        } else {
            for (size_t i = 0; i < n; ++i) emit(i, weight(distance2(i)));
        }
    }
}

}  // namespace

FloatRaster foreground_weight(const Image& image, const ForegroundOptions& options) {
    FloatRaster out;
    out.width = image.width;
    out.height = image.height;
    out.values.assign(size_t(image.width) * image.height, 0.0f);
    for_each_weight(image, options, [&](size_t i, float v) { out.values[i] = v; });
    return out;
}

namespace {

// The smallest integer m in [0, hi] with pred(m) (pred false up to some m,
// then true), or hi + 1 when there is none.
template <class Pred>
uint64_t first_true(uint64_t hi, Pred&& pred) {
    uint64_t lo = 0, end = hi + 1;
    while (lo < end) {
        const uint64_t mid = lo + (end - lo) / 2;
        if (pred(mid)) end = mid;
        else lo = mid + 1;
    }
    return lo;
}

// Whether weight `v` is shape, as foreground_weight's value then the mask's
// threshold decide it.
bool is_shape(float v, bool invert) { return (invert ? 1.0f - v : v) > 0.5f; }

}  // namespace

// The same pixels as thresholding foreground_weight, without its floats:
// where the weight is a monotone function of one integer per pixel (the
// alpha sample, or the squared distance to the border colour), the pixels
// over one half are those on one side of a cut found by bisection with the
// very expression foreground_weight evaluates.
Mask foreground_mask(const Image& image, const ForegroundOptions& options) {
    check_image(image);
    Mask out(image.width, image.height);
    const size_t n = size_t(image.width) * image.height;
    const bool use_threshold = !(options.threshold < 0.0);
    if (n == 0 || use_threshold) {
        for_each_weight(image, options, [&](size_t i, float v) { out.data[i] = v > 0.5f; });
        return out;
    }
    const int channels = image.channels, colour = colour_channels(image);
    const uint16_t* samples = image.samples.data();
    const bool invert = options.invert;
    uint8_t* mask = out.data.data();
    // Pixel i is shape when its integer measure is at least `cut` (or, with
    // `below`, under it).
    const auto fill = [&](auto&& measure, uint64_t cut, bool below) {
        for (size_t i = 0; i < n; ++i) mask[i] = (measure(i) >= cut) != below;
    };
    if (alpha_varies(image)) {
        const auto weight = [](uint64_t a) { return float(double(a) / kMaxSample); };
        // Without invert the weight rises with alpha: shape from a cut up;
        // with invert, shape below the first alpha that is no longer shape.
        const uint64_t cut = first_true(65535, [&](uint64_t a) { return is_shape(weight(a), invert) != invert; });
        fill([&](size_t i) { return uint64_t(samples[i * channels + channels - 1]); }, cut, invert);
        return out;
    }
    const std::array<int64_t, 3> border = border_channels(image, colour);
    // Squared distances are integers under 2^34, exact in the doubles
    // foreground_weight computes them in (three channels written out: the
    // compiler then keeps the loop over pixels tight).
    const auto distance2 = [&](size_t i) {
        const uint16_t* p = samples + i * channels;
        const int64_t d0 = int64_t(p[0]) - border[0];
        if (colour == 1) return uint64_t(d0 * d0);
        const int64_t d1 = int64_t(p[1]) - border[1], d2 = int64_t(p[2]) - border[2];
        return uint64_t(d0 * d0) + uint64_t(d1 * d1) + uint64_t(d2 * d2);
    };
    uint64_t max_distance2 = 0;
    // A colour image's runs of one colour (see below), and whether they
    // were all kept.
    struct ColourRun {
        size_t end;
        uint64_t distance2;
    };
    std::vector<ColourRun> colour_runs;
    const size_t max_kept_runs = n / 16;
    bool runs_kept = true;
    if (colour == 1) {
        // Grey: the farthest sample is the smallest or the largest.
        uint16_t lo = 65535, hi = 0;
        const auto extremes = [&](auto step) {  // a constant stride runs on vectors
            for (size_t i = 0; i < n; ++i) {
                const uint16_t v = samples[i * step];
                lo = std::min(lo, v), hi = std::max(hi, v);
            }
        };
        if (channels == 1) extremes(std::integral_constant<size_t, 1>());
        else extremes(std::integral_constant<size_t, 2>());  // grey and alpha
        const int64_t a = int64_t(lo) - border[0], b = int64_t(hi) - border[0];
        max_distance2 = uint64_t(std::max(a * a, b * b));
    } else {
        // Colour: drawings and paletted images come in runs of one colour,
        // whose pixels after the first add nothing and are what the first
        // is. The runs are kept for the fill while there are few (a
        // photograph's are not).
        for (size_t i = 0; i < n;) {
            const size_t end = run_end(samples, i, n, channels);
            const uint64_t d2 = distance2(i);
            max_distance2 = std::max(max_distance2, d2);
            if (runs_kept && colour_runs.size() < max_kept_runs) {
                colour_runs.push_back({end, d2});
            } else if (runs_kept) {
                runs_kept = false;
                std::vector<ColourRun>().swap(colour_runs);
            }
            i = end;
        }
    }
    const double inv_max = max_distance2 > 0 ? 1.0 / std::sqrt(double(max_distance2)) : 0.0;
    const auto weight = [&](uint64_t d2) { return float(std::min(1.0, std::sqrt(double(d2)) * inv_max)); };
    const uint64_t cut = first_true(max_distance2, [&](uint64_t d2) { return is_shape(weight(d2), invert) != invert; });
    if (colour == 1) {
        // Grey (with an alpha that does not vary, or none): the samples whose
        // squared distance to the border colour is under the cut form one
        // band [a, z] round it (a = 1, z = 0 when there are none), so a
        // pixel is decided by two comparisons, many at a time.
        int a = 1, z = 0;
        for (int v = 0; v < 65536; ++v) {
            const int64_t d = v - border[0];
            if (uint64_t(d * d) >= cut) continue;
            if (a > z) a = v;
            z = v;
        }
        const uint16_t lo = uint16_t(a), hi = uint16_t(z);
        const uint8_t flip = invert;
        if (channels == 1) {
            for (size_t i = 0; i < n; ++i) mask[i] = uint8_t((samples[i] < lo) | (samples[i] > hi)) ^ flip;
        } else {
            for (size_t i = 0; i < n; ++i) {
                const uint16_t v = samples[i * channels];
                mask[i] = uint8_t((v < lo) | (v > hi)) ^ flip;
            }
        }
        return out;
    }
    if (runs_kept) {
        size_t i = 0;
        for (const ColourRun& run : colour_runs) {
            std::memset(mask + i, (run.distance2 >= cut) != invert, run.end - i);
            i = run.end;
        }
        return out;
    }
    for (size_t i = 0; i < n;) {
        const size_t end = run_end(samples, i, n, channels);
        std::memset(mask + i, (distance2(i) >= cut) != invert, end - i);
        i = end;
    }
    return out;
}



Mask threshold_weight(const FloatRaster& weight) {
    if (weight.width < 0 || weight.height < 0 ||
        weight.values.size() != size_t(weight.width) * weight.height)
        throw std::invalid_argument("threshold_weight: inconsistent raster");
    Mask mask(weight.width, weight.height);
    for (size_t i = 0; i < weight.values.size(); ++i) mask.data[i] = weight.values[i] > 0.5f;
    return mask;
}

}  // namespace satinflow
