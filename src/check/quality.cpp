// The quality check of a design: the errors of the thesis's Table 6.2 that a
// program can measure, and the complexity figures and category of chapter 6.
// Every count is exactly this:
//
// error3_crossings: per shape, the unordered pairs among all segment
//   boundaries (a.pos-b.pos) and direction lines (a.pos-b.pos) that cross:
//   they meet at a point farther than 1e-6 px, along each, from all four end
//   points, or they are collinear (both ends of one within 1e-6 px of the
//   other's line) and overlap over more than 2e-6 px (so that the overlap
//   has such a point). A line ending on a segment boundary, and any T-touch,
//   meets it within rounding of an end point: no crossing
//   (geometry/segment_crossings.cpp). Items of different shapes never cross.
// error4_regions_without_lines: regions whose id is the `region` of no
//   direction line of the shape. A direction line whose region is not in
//   [0, regions) is a "bad_region" finding and counts for no region.
// error6_misoriented: direction lines (a.pos -> b.pos) more than
//   misorientation_deg from the normal of the local skeleton, i.e.
//   |dot(unit direction, unit tangent)| > sin(misorientation_deg). The
//   tangent is that of skeleton curve `skeleton_curve` at `skeleton_t`
//   (clamped to [0, 1]) when it names one of the shape's curves, else at the
//   point of all the shape's skeleton curves nearest to the line's anchor
//   (nearest_point on each; CurveIndex finds the same one, ties to the lowest
//   ID, without trying them all).
//   Lines of shapes without skeleton curves, and lines or tangents shorter
//   than 1e-12 px, are not counted.
// ends_off_boundary: ends (both of every segment boundary and direction
//   line) that are off what they end on: its id is out of range, t is outside
//   [0, 1], or pos is farther than end_tolerance_px from the boundary curve's
//   point at t, or from lerp(sb.a.pos, sb.b.pos, t) for a segment boundary.
//   Non-finite values are off.
// regions, segment_boundaries, direction_lines, shapes: totals.
// branch_points: nodes of kind branch.
// overlapping_disks: per shape, unordered pairs of branch nodes i, j with
//   |pi - pj| < max(ri, rj): one lies in the other's maximal disk (4.3.2).
// category: "lettering" when options.lettering; otherwise "special shape" for
//   at most one shape; otherwise "basic logo" when branch_points < 20,
//   overlapping_disks <= 3 and shapes < 25 (the rule of chapter 6), else
//   "complex logo".
//
// IDs of boundary curves, segment boundaries and skeleton curves are their
// indices in the shape's lists, as the design stage writes them.
//
// Findings come shape by shape, and within a shape: error3 (by item pair,
// segment boundaries before direction lines), error4 (by region), bad_region
// and error6 (by direction line), end_off (segment boundaries, then
// direction lines, end a before b).
#include "satinflow/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <string>

#include "geometry/segment_crossings.hpp"
#include "geometry/curve_index.hpp"

namespace satinflow {
namespace {

// A number for people: at most 2 decimals, no trailing zeros, no "-0".
std::string num(double v) {
    if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    std::string s = buf;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

// Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + string.
std::string point(Vec2 p) {
    std::string s = "(";
    s += num(p.x);
    s += ", ";
    s += num(p.y);
    s += ")";
    return s;
}

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

std::string sb_name(const SegmentBoundary& sb) { return "segment boundary " + std::to_string(sb.id); }
std::string dl_name(const DirectionLine& dl) { return "direction line " + std::to_string(dl.id); }

class ShapeCheck {
public:
    ShapeCheck(const ShapeDesign& shape, int index, const CheckOptions& options, QualityReport& report)
        : shape_(shape), index_(index), options_(options), report_(report) {}

    void run() {
        crossings();
        regions();
        orientation();
        ends();
        complexity();
    }

private:
    void add(const char* what, std::string detail) {
        report_.findings.push_back(Finding{index_, what, std::move(detail)});
    }

    // Segment boundaries first, then direction lines, as one item list.
    std::string item_name(int i) const {
        const int nsb = int(shape_.segment_boundaries.size());
        return i < nsb ? sb_name(shape_.segment_boundaries[i]) : dl_name(shape_.direction_lines[i - nsb]);
    }

    void crossings() {
        std::vector<StraightSegment> items;
        for (const SegmentBoundary& sb : shape_.segment_boundaries) items.push_back({sb.a.pos, sb.b.pos});
        for (const DirectionLine& dl : shape_.direction_lines) items.push_back({dl.a.pos, dl.b.pos});
        for (const CrossingPair& c : find_crossings(items)) {
            ++report_.error3_crossings;
            add("error3", c.at.overlap ? item_name(c.i) + " overlaps " + item_name(c.j) + " from " +
                                             point(c.at.from) + " to " + point(c.at.to)
                                       : item_name(c.i) + " crosses " + item_name(c.j) + " at " +
                                             point(c.at.from));
        }
    }

    bool region_in_range(int r) const { return r >= 0 && r < int(shape_.regions.size()); }

    void regions() {
        std::set<int> covered;
        for (const DirectionLine& dl : shape_.direction_lines)
            if (region_in_range(dl.region)) covered.insert(dl.region);
        for (const Region& r : shape_.regions) {
            if (covered.count(r.id)) continue;
            ++report_.error4_regions_without_lines;
            add("error4", "region " + std::to_string(r.id) + " has no direction line");
        }
    }

    void orientation() {
        const auto& curves = shape_.skeleton_curves;
        const double limit = std::sin(options_.misorientation_deg * std::numbers::pi / 180.0);
        CurveIndex index;  // built on the first line that needs the nearest curve
        bool indexed = false;
        for (const DirectionLine& dl : shape_.direction_lines) {
            if (!region_in_range(dl.region))
                add("bad_region", dl_name(dl) + " is in region " + std::to_string(dl.region) + " of " +
                                      std::to_string(shape_.regions.size()));
            if (curves.empty()) continue;
            const Vec2 d = dl.b.pos - dl.a.pos;
            if (!(norm(d) > 1e-12)) continue;
            int curve = dl.skeleton_curve;
            double t = std::clamp(dl.skeleton_t, 0.0, 1.0);
            if (curve < 0 || curve >= int(curves.size())) {
                if (!finite(dl.anchor)) continue;
                if (!indexed) {
                    std::vector<Bezier> beziers;
                    for (const DesignSkeletonCurve& c : curves) beziers.push_back(c.bezier);
                    index = CurveIndex(std::move(beziers));
                    indexed = true;
                }
                const CurveHit hit = index.nearest(dl.anchor);
                if (hit.curve < 0) continue;
                curve = hit.curve;
                t = hit.nearest.t;
            }
            const Vec2 tangent = curves[curve].bezier.derivative(t);
            if (!(norm(tangent) > 1e-12)) continue;
            const double along = std::fabs(dot(d / norm(d), tangent / norm(tangent)));
            if (!(along > limit)) continue;
            ++report_.error6_misoriented;
            const double from_normal = std::asin(std::min(1.0, along)) * 180.0 / std::numbers::pi;
            add("error6", dl_name(dl) + " is " + num(from_normal) + " deg from the normal of skeleton curve " +
                              std::to_string(curve) + " at t = " + num(t));
        }
    }

    // Why an end is off what it ends on, or "" when it is on it.
    std::string end_problem(const LineEnd& e) const {
        const bool on_curve = e.on == EndOn::boundary_curve;
        const int count = on_curve ? int(shape_.boundary_curves.size()) : int(shape_.segment_boundaries.size());
        const std::string target = (on_curve ? "boundary curve " : "segment boundary ") + std::to_string(e.id);
        if (e.id < 0 || e.id >= count) return "is on " + target + ", which does not exist";
        if (!(e.t >= 0.0 && e.t <= 1.0)) return "is on " + target + " at t = " + num(e.t) + ", outside [0, 1]";
        Vec2 at;
        if (on_curve) {
            at = shape_.boundary_curves[e.id].bezier.eval(e.t);
        } else {
            const SegmentBoundary& sb = shape_.segment_boundaries[e.id];
            at = sb.a.pos + (sb.b.pos - sb.a.pos) * e.t;
        }
        const double off = distance(e.pos, at);
        if (off <= options_.end_tolerance_px) return "";
        return "is " + num(off) + " px from " + target + " at t = " + num(e.t);
    }

    void end(const std::string& name, const char* which, const LineEnd& e) {
        const std::string problem = end_problem(e);
        if (problem.empty()) return;
        ++report_.ends_off_boundary;
        add("end_off", name + " end " + which + " " + point(e.pos) + " " + problem);
    }

    void ends() {
        for (const SegmentBoundary& sb : shape_.segment_boundaries) {
            end(sb_name(sb), "a", sb.a);
            end(sb_name(sb), "b", sb.b);
        }
        for (const DirectionLine& dl : shape_.direction_lines) {
            end(dl_name(dl), "a", dl.a);
            end(dl_name(dl), "b", dl.b);
        }
    }

    void complexity() {
        report_.regions += int(shape_.regions.size());
        report_.segment_boundaries += int(shape_.segment_boundaries.size());
        report_.direction_lines += int(shape_.direction_lines.size());
        std::vector<const DesignNode*> branches;
        for (const DesignNode& n : shape_.nodes)
            if (n.kind == NodeKind::branch) branches.push_back(&n);
        report_.branch_points += int(branches.size());
        for (std::size_t i = 0; i < branches.size(); ++i)
            for (std::size_t j = i + 1; j < branches.size(); ++j)
                if (distance(branches[i]->position, branches[j]->position) <
                    std::max(branches[i]->radius, branches[j]->radius))
                    ++report_.overlapping_disks;
    }

    const ShapeDesign& shape_;
    int index_;
    const CheckOptions& options_;
    QualityReport& report_;
};

std::string category(const QualityReport& r, const CheckOptions& options) {
    if (options.lettering) return "lettering";
    if (r.shapes <= 1) return "special shape";
    if (r.branch_points < 20 && r.overlapping_disks <= 3 && r.shapes < 25) return "basic logo";
    return "complex logo";
}

}  // namespace

QualityReport check_design(const Design& design, const CheckOptions& options) {
    QualityReport report;
    report.shapes = int(design.shapes.size());
    for (std::size_t s = 0; s < design.shapes.size(); ++s)
        ShapeCheck(design.shapes[s], int(s), options, report).run();
    report.category = category(report, options);
    return report;
}

}  // namespace satinflow
