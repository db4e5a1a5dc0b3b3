#include "direction/anchors.hpp"

#include <algorithm>

namespace satinflow {

std::vector<double> anchor_parameters(const AnchorRule& r) {
    std::vector<double> t;
    std::vector<double> cuts = r.cuts;
    std::sort(cuts.begin(), cuts.end());
    if (cuts.empty()) {
        // Fig. 5.3.
        const bool is_long = r.length > r.long_curve;
        if (r.from_branch && r.to_branch) {
            t = is_long ? std::vector<double>{0.3, 0.7} : std::vector<double>{0.5};
        } else if (r.from_branch || r.to_branch) {
            if (is_long) t = {0.3, 0.7};
            else t = {r.from_branch ? 0.3 : 0.7};
        } else {
            t = is_long ? std::vector<double>{0.2, 0.5, 0.8} : std::vector<double>{0.5};
        }
    } else if (cuts.size() == 1) {
        // Fig. 5.4: on the side of the cut away from its branch point.
        const double c = cuts.front();
        if (r.length <= r.long_cut_curve) {
            t = {c < 0.5 ? 0.7 : 0.3};
        } else if (c < 0.5) {
            const double step = (1 - c) / 4;
            t = {c + step, c + 3 * step};
        } else {
            const double step = c / 4;
            t = {step, 3 * step};
        }
    } else {
        // Cut at both ends (a curve between two cut junctions): between the
        // outermost cuts.
        const double a = cuts.front(), b = cuts.back();
        if (r.length * (b - a) > r.long_cut_curve) t = {a + (b - a) / 4, a + 3 * (b - a) / 4};
        else t = {0.5 * (a + b)};
    }
    return t;
}

}  // namespace satinflow
