// Vectorization of the skeleton (thesis 3.1.6): every pixel chain fitted by
// least-squares cubic Bezier curves, split at the pixel of largest distance
// dmax while Eq. 3.6 asks for it: a curve is split when dmax exceeds the
// smaller of the threshold T and the local radius |fp - p|, so thin parts are
// followed closely and no curve strays far from its chain. A loop is first cut
// in two at the pixel farthest from its start.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "satinflow/skeleton.hpp"
#include "skeleton/feature_transform.hpp"

namespace satinflow {

struct RadiusField {
    SquaredDistances distance2;  // crop-indexed
    Pixel origin;                // crop origin
    int width = 0;               // crop width
    size_t index(Pixel p) const { return size_t(p.y - origin.y) * width + (p.x - origin.x); }
    double at(Pixel p) const {
        return std::sqrt(double(distance2.at(index(p), p.x - origin.x, p.y - origin.y)));
    }
    // A hint to the cache that at(p) will be asked for soon.
    void prefetch(Pixel p) const { distance2.prefetch(index(p)); }
};

// Chains in working-image pixels; curves get ids from 0 in chain order.
std::vector<SkeletonCurve> vectorize_chains(const std::vector<SkeletonChain>& chains,
                                            const RadiusField& radius, double T);

}  // namespace satinflow
