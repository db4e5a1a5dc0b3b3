// Colour separation: every pixel of a colour logo labelled with its thread
// colour or the background.
//
// The background is where alpha is at most half (when the image has an
// alpha channel that varies), else the pixels nearest the border colour.
// Flat pixels take the nearest thread colour; the others (anti-aliased
// edges, noise) take the nearest of the colours that flat pixels within two
// pixels of them have, so an edge between red and white never turns into a
// thin third colour.
#pragma once

#include <cstdint>
#include <vector>

#include "color/lab.hpp"
#include "satinflow/colors.hpp"
#include "satinflow/image.hpp"

namespace satinflow {

// Per pixel: -1 background, else a layer (thread colour) index.
struct LabelImage {
    int width = 0, height = 0;
    std::vector<int16_t> labels;
    int16_t at(int x, int y) const { return labels[size_t(y) * width + x]; }
};

struct ColorSeparation {
    LabelImage image;
    std::vector<Rgb8> colours;  // per layer, most used first
};

// The image's thread colours and its pixels' labels at its own resolution.
// With label_one_colour false, an image of at most one thread colour gets
// its colours only (every label -1): the caller picks such a shape by the
// foreground rule.
ColorSeparation separate_colors(const Image& image, const ColorOptions& options, bool label_one_colour = true);

// The labels at `scale` times the resolution: each label's area resampled
// as a weight (resample.hpp), every pixel given the label of largest weight.
LabelImage resample_labels(const LabelImage& labels, int layers, double scale);

}  // namespace satinflow
