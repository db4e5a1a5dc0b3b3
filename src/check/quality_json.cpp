// Writes a QualityReport as JSON (keys as in QualityReport) and as text.
#include "check/quality_json.hpp"

#include <algorithm>
#include <cstddef>

namespace satinflow {

using nlohmann::json;

json quality_to_json(const QualityReport& r) {
    json findings = json::array();
    for (const Finding& f : r.findings)
        findings.push_back(json{{"shape", f.shape}, {"what", f.what}, {"detail", f.detail}});
    return json{{"error3_crossings", r.error3_crossings},
                {"error4_regions_without_lines", r.error4_regions_without_lines},
                {"error6_misoriented", r.error6_misoriented},
                {"ends_off_boundary", r.ends_off_boundary},
                {"regions", r.regions},
                {"segment_boundaries", r.segment_boundaries},
                {"direction_lines", r.direction_lines},
                {"branch_points", r.branch_points},
                {"category", r.category},
                {"overlapping_disks", r.overlapping_disks},
                {"shapes", r.shapes},
                {"findings", std::move(findings)}};
}

std::string quality_to_text(const QualityReport& r) {
    constexpr std::size_t shown = 20;
    auto line = [](const std::string& label, int n) { return label + ": " + std::to_string(n) + "\n"; };
    std::string s;
    s += line("error 3, crossing direction lines or segment boundaries", r.error3_crossings);
    s += line("error 4, regions without direction lines", r.error4_regions_without_lines);
    s += line("error 6, misoriented direction lines", r.error6_misoriented);
    s += line("line ends off what they end on", r.ends_off_boundary);
    s += std::to_string(r.shapes) + " shapes, " + std::to_string(r.regions) + " regions, " +
         std::to_string(r.segment_boundaries) + " segment boundaries, " + std::to_string(r.direction_lines) +
         " direction lines, " + std::to_string(r.branch_points) + " branch points, " +
         std::to_string(r.overlapping_disks) + " overlapping disks: " + r.category + "\n";
    for (std::size_t i = 0; i < std::min(shown, r.findings.size()); ++i) {
        const Finding& f = r.findings[i];
        s += "shape " + std::to_string(f.shape) + " " + f.what + ": " + f.detail + "\n";
    }
    if (r.findings.size() > shown) s += "... " + std::to_string(r.findings.size() - shown) + " more\n";
    return s;
}

}  // namespace satinflow
