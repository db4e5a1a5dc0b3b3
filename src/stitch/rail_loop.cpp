#include "stitch/rail_loop.hpp"

#include <algorithm>
#include <cmath>

namespace satinflow {

RailLoop::RailLoop(const std::vector<Vec2>& polygon) {
    if (polygon.size() < 3) return;
    // Resample every edge at most a pixel apart.
    std::vector<Vec2> dense;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const int n = std::max(1, int(std::ceil(distance(a, b))));
        for (int k = 0; k < n; ++k) dense.push_back(a + (b - a) * (double(k) / n));
    }
    // One pass of a 5-point moving average rounds the staircase.
    const size_t n = dense.size();
    pts_.resize(n);
    for (size_t i = 0; i < n; ++i) {
        Vec2 sum{0, 0};
        for (int d = -2; d <= 2; ++d) sum += dense[(i + n + d) % n];
        pts_[i] = sum / 5.0;
    }
    s_.resize(n);
    for (size_t i = 1; i < n; ++i) s_[i] = s_[i - 1] + distance(pts_[i - 1], pts_[i]);
    length_ = s_.back() + distance(pts_.back(), pts_.front());
}

Vec2 RailLoop::at(double s) const {
    if (pts_.empty()) return {};
    s = std::fmod(s, length_);
    if (s < 0) s += length_;
    const size_t i = size_t(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
    const size_t j = (i + 1) % pts_.size();
    const double seg = (j == 0 ? length_ : s_[j]) - s_[i];
    const double u = seg > 0 ? (s - s_[i]) / seg : 0;
    return pts_[i] + (pts_[j] - pts_[i]) * u;
}

double RailLoop::project(Vec2 p) const {
    double best = 1e300, best_s = 0;
    for (size_t i = 0; i < pts_.size(); ++i) {
        const size_t j = (i + 1) % pts_.size();
        const Vec2 d = pts_[j] - pts_[i];
        const double len2 = norm2(d);
        const double u = len2 > 0 ? std::clamp(dot(p - pts_[i], d) / len2, 0.0, 1.0) : 0.0;
        const double dist = norm2(p - (pts_[i] + d * u));
        if (dist < best) {
            best = dist;
            best_s = s_[i] + u * ((j == 0 ? length_ : s_[j]) - s_[i]);
        }
    }
    return best_s;
}

double RailLoop::forward_distance(double a, double b) const {
    double d = std::fmod(b - a, length_);
    if (d < 0) d += length_;
    return d;
}

std::vector<Vec2> RailLoop::piece(double from, double to, bool forward) const {
    const double span = forward ? forward_distance(from, to) : forward_distance(to, from);
    const int n = std::max(1, int(std::ceil(span)));
    std::vector<Vec2> out;
    for (int k = 0; k <= n; ++k) out.push_back(at(forward ? from + span * k / n : from - span * k / n));
    return out;
}

}  // namespace satinflow
