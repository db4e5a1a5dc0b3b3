// Satin stitches and their underlays for a column (embroidery.md, "Satin
// columns"): between two rungs the needle points go at the same share of
// both rail pieces, so the stitch angle blends from one rung to the next;
// their number comes from the longer rail.
#pragma once

#include <vector>

#include "satinflow/sew.hpp"
#include "satinflow/stitch.hpp"
#include "stitch/column.hpp"

namespace satinflow {

// Needle points in pixels, with the role of the stitch made by moving to
// each.
struct NeedlePath {
    std::vector<Vec2> points;
    std::vector<StitchRole> roles;
    void add(Vec2 p, StitchRole r) {
        points.push_back(p);
        roles.push_back(r);
    }
    void append(const NeedlePath& o) {
        points.insert(points.end(), o.points.begin(), o.points.end());
        roles.insert(roles.end(), o.roles.begin(), o.roles.end());
    }
};

// Underlay and top stitching of the column, from its first rung's end
// (reversed: from its last). `px_per_mm` converts the options.
NeedlePath sew_column(const Column& column, const StitchOptions& options, double px_per_mm, bool reversed);

}  // namespace satinflow
