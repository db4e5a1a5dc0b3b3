// An open polyline with arc length: points at a share of its length, and
// running stitches along it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "satinflow/geometry.hpp"

namespace satinflow {

class Polyline {
public:
    Polyline() = default;
    explicit Polyline(std::vector<Vec2> pts) : pts_(std::move(pts)), s_(pts_.size(), 0.0) {
        for (size_t i = 1; i < pts_.size(); ++i) s_[i] = s_[i - 1] + distance(pts_[i - 1], pts_[i]);
    }
    double length() const { return s_.empty() ? 0 : s_.back(); }
    const std::vector<Vec2>& points() const { return pts_; }
    // The point at share u in [0, 1] of the length.
    Vec2 at(double u) const {
        if (pts_.empty()) return {};
        if (pts_.size() == 1 || length() == 0) return pts_.front();
        const double s = std::clamp(u, 0.0, 1.0) * length();
        size_t i = size_t(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
        i = std::clamp<size_t>(i, 1, pts_.size() - 1);
        const double seg = s_[i] - s_[i - 1];
        const double f = seg > 0 ? (s - s_[i - 1]) / seg : 0;
        return pts_[i - 1] + (pts_[i] - pts_[i - 1]) * f;
    }
    // Needle points along it at most `step` apart, both ends included.
    std::vector<Vec2> running(double step) const {
        std::vector<Vec2> out;
        if (pts_.empty()) return out;
        const int n = std::max(1, int(std::ceil(length() / std::max(step, 1e-9))));
        for (int k = 0; k <= n; ++k) out.push_back(at(double(k) / n));
        return out;
    }

private:
    std::vector<Vec2> pts_;
    std::vector<double> s_;
};

}  // namespace satinflow
