// Where direction lines are anchored on a skeleton curve (thesis 5.2.1,
// Figs. 5.3-5.4): parameters t chosen by the curve's length, the kind of its
// end points and where segment boundaries cut it.
#pragma once

#include <vector>

namespace satinflow {

struct AnchorRule {
    double length = 0.0;            // arc length of the curve, pixels
    bool from_branch = false;       // P0 is a branch point
    bool to_branch = false;         // P3 is a branch point
    std::vector<double> cuts;       // t of the segment boundaries that cut it
    double long_curve = 60.0;       // Fig. 5.3's threshold, pixels
    double long_cut_curve = 40.0;   // Fig. 5.4's threshold, pixels
};

// Ascending parameters in [0, 1].
std::vector<double> anchor_parameters(const AnchorRule& rule);

}  // namespace satinflow
