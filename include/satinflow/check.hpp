// The quality check of a design (`satinflow check`): the thesis's error table
// (Table 6.2) wherever a program can measure it, and its complexity figures
// and category (6, Table 6.1).
#pragma once

#include <string>
#include <vector>

#include "satinflow/design.hpp"

namespace satinflow {

struct CheckOptions {
    double end_tolerance_px = 0.5;      // an end farther than this from what it ends on is off
    double misorientation_deg = 30.0;   // error 6 threshold
    bool lettering = false;             // the design is text (category "lettering")
};

// One finding, for people: which shape, which item, what is wrong.
struct Finding {
    int shape = -1;    // position in Design::shapes
    std::string what;  // "error3", "error4", "error6", "end_off", "bad_region"
    std::string detail;
};

struct QualityReport {
    int error3_crossings = 0;              // crossing pairs of direction lines / segment boundaries
    int error4_regions_without_lines = 0;  // regions with no direction line
    int error6_misoriented = 0;            // direction lines > 30 deg from the local skeleton normal
    int ends_off_boundary = 0;             // line ends farther than end_tolerance_px from what they end on
    int regions = 0;
    int segment_boundaries = 0;
    int direction_lines = 0;
    int branch_points = 0;
    int overlapping_disks = 0;  // pairs of branch points of a shape, one inside the other's maximal disk
    int shapes = 0;
    std::string category;  // "lettering", "special shape", "basic logo", "complex logo"
    std::vector<Finding> findings;
};

QualityReport check_design(const Design& design, const CheckOptions& options = {});

}  // namespace satinflow
