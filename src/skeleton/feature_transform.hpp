// The exact Euclidean feature transform (thesis 3.1.1): for every pixel, one
// nearest background pixel, in linear time by the two-stage algorithm of
// Meijster, Roerdink and Hesselink (a 1-D pass per column, then per row the
// lower envelope of parabolas).
#pragma once

#include <cstdint>
#include <vector>

#include "raster/row_divider.hpp"
#include "satinflow/image.hpp"

namespace satinflow {

// For each pixel, the index (y * width + x) of a nearest background (0) pixel;
// -1 everywhere when the mask has no background. When `distance2` is given it
// receives the squared distance of every pixel to its feature pixel (0 where
// there is none). Squared distances fit 32 bits for any accepted image.
std::vector<int32_t> feature_transform(const Mask& mask, std::vector<int32_t>* distance2 = nullptr);

// Squared distance of pixel i to its feature pixel.
inline int64_t feature_distance2(int width, int32_t i, int32_t f) {
    int64_t dx = int64_t(i % width) - f % width, dy = int64_t(i / width) - f / width;
    return dx * dx + dy * dy;
}

// The squared distance to the background by crop index, for the stages after
// the feature transform: read from a raster of them (as feature_transform
// fills with `distance2`), or found from the feature transform's feature
// points when asked for (the same integers), which spares filling and
// carrying a crop-sized raster when only the skeleton's pixels are asked
// about. Holds pointers: the vector it is made from must outlive it.
class SquaredDistances {
public:
    // (Not explicit: a raster of squared distances is one.)
    SquaredDistances(const std::vector<int32_t>& distance2) : raster_(distance2.data()) {}
    SquaredDistances(const std::vector<int32_t>& feature, int width)
        : feature_(feature.data()), width_(width > 0 ? width : 1), rows_(uint32_t(width_)) {}
    int32_t operator[](size_t i) const {
        if (raster_) return raster_[i];
        const int y = int(rows_.row(uint32_t(i)));
        return at(i, int(i) - y * width_, y);
    }
    // The same for index i at column x and row y (known to the caller).
    int32_t at(size_t i, int x, int y) const {
        if (raster_) return raster_[i];
        const int32_t f = feature_[i];
        if (f < 0) return 0;  // no background at all
        const int fy = int(rows_.row(uint32_t(f))), fx = f - fy * width_;
        const int64_t dx = x - fx, dy = y - fy;
        return int32_t(dx * dx + dy * dy);
    }
    // A hint to the cache that [i] will be asked for soon.
    void prefetch(size_t i) const { __builtin_prefetch((raster_ ? raster_ : feature_) + i); }

private:
    const int32_t* raster_ = nullptr;
    const int32_t* feature_ = nullptr;
    int width_ = 1;
    RowDivider rows_{1};
};

}  // namespace satinflow
