// Removal of crossing line segments (thesis 5.5.2: the item with the most
// crossings goes first, until none cross).
#pragma once

#include <cmath>
#include <vector>

#include "geometry/segment_crossings.hpp"
#include "satinflow/geometry.hpp"

namespace satinflow {

// Whether segments a0-a1 and b0-b1 cross (segment_crossing's rule: a point
// interior to both, or a collinear overlap). Segments whose boxes lie
// farther apart than the tolerance share no point, so most pairs are
// answered by comparisons alone.
inline bool segments_cross(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    constexpr double pad = 4 * crossing_tolerance_px;
    if (std::fmax(a0.x, a1.x) + pad < std::fmin(b0.x, b1.x) || std::fmax(b0.x, b1.x) + pad < std::fmin(a0.x, a1.x) ||
        std::fmax(a0.y, a1.y) + pad < std::fmin(b0.y, b1.y) || std::fmax(b0.y, b1.y) + pad < std::fmin(a0.y, a1.y))
        return false;
    return segment_crossing({a0, a1}, {b0, b1}).has_value();
}

// Of n items, removes one at a time the item with the most crossings, until
// none cross; among equals, the one with the highest rank(i). Returns the
// indices kept, ascending. O(n^2) pair tests: n is the lines of one shape.
template <class Crosses, class Rank>
std::vector<int> remove_crossings(int n, Crosses crosses, Rank rank) {
    std::vector<std::vector<int>> adj(n);
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (crosses(i, j)) {
                adj[i].push_back(j);
                adj[j].push_back(i);
            }
    std::vector<char> gone(n, 0);
    std::vector<int> count(n);
    for (int i = 0; i < n; ++i) count[i] = int(adj[i].size());
    while (true) {
        int worst = -1;
        for (int i = 0; i < n; ++i) {
            if (gone[i] || count[i] == 0) continue;
            if (worst < 0 || count[i] > count[worst] || (count[i] == count[worst] && rank(i) >= rank(worst)))
                worst = i;
        }
        if (worst < 0) break;
        gone[worst] = 1;
        for (int j : adj[worst]) --count[j];
    }
    std::vector<int> kept;
    for (int i = 0; i < n; ++i)
        if (!gone[i]) kept.push_back(i);
    return kept;
}

template <class Crosses>
std::vector<int> remove_crossings(int n, Crosses crosses) {
    return remove_crossings(n, crosses, [](int i) { return double(i); });
}

}  // namespace satinflow
