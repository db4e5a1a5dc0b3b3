// SVG files through digitize: each fill colour a layer, a stroke-only path
// the area its stroke covers, the physical size from the document.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "satinflow/digitize.hpp"
#include "satinflow/error.hpp"

namespace fs = std::filesystem;

namespace satinflow {
namespace {

fs::path write_svg(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("satinflow-svg-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// Two filled shapes (one styled by CSS, one inside a transformed group) and
// a stroke-only line, 50 x 30 mm.
const char* const logo = R"SVG(<?xml version="1.0"?>
<svg xmlns="http://www.w3.org/2000/svg" width="50mm" height="30mm" viewBox="0 0 500 300">
  <style>.a { fill: #c81e28 }</style>
  <rect class="a" x="20" y="20" width="150" height="100"/>
  <g transform="translate(300 150) rotate(30)"><circle r="80" fill="#1e3cc8"/></g>
  <path d="M 40 250 L 460 250" fill="none" stroke="#149628" stroke-width="20"/>
</svg>)SVG";

TEST(SvgDigitize, FillColoursAreLayersAtTheDocumentsSize) {
    const fs::path p = write_svg("logo.svg", logo);
    DigitizeOptions o;
    o.pipeline.threads = 1;
    const Design d = digitize_file(p.string(), o).design;
    fs::remove(p);
    ASSERT_EQ(d.layers.size(), 3u);
    std::vector<std::string> names;
    for (const auto& l : d.layers) names.push_back(l.thread.name);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"#149628", "#1e3cc8", "#c81e28"}));
    ASSERT_EQ(d.shapes.size(), 3u);
    EXPECT_EQ(d.px_per_mm, 10.0);
    // The rectangle: 15 x 10 mm = 150 x 100 pixels at 10 px/mm; the stroke:
    // 42 mm x 2 mm; the disk: pi 8^2 mm^2.
    std::map<std::string, int64_t> area;
    for (const auto& s : d.shapes) area[d.layers[s.layer].thread.name] += s.area;
    EXPECT_NEAR(double(area["#c81e28"]), 150.0 * 100, 2 * (150 + 100));
    EXPECT_NEAR(double(area["#149628"]), 420.0 * 20, 2 * (420 + 20));
    EXPECT_NEAR(double(area["#1e3cc8"]), M_PI * 80 * 80, 2 * M_PI * 80);
}

TEST(SvgDigitize, SizeAskedForScalesTheDrawing) {
    const fs::path p = write_svg("sized.svg", logo);
    DigitizeOptions o;
    o.pipeline.threads = 1;
    o.width_mm = 84;  // the drawing is 42 mm wide (the stroke's ends)
    const Design d = digitize_file(p.string(), o).design;
    fs::remove(p);
    EXPECT_NEAR(d.px_per_mm, 10.0, 0.1);
    int x0 = 1 << 30, x1 = -1;
    for (const auto& s : d.shapes) x0 = std::min(x0, s.origin.x), x1 = std::max(x1, s.origin.x + s.width);
    EXPECT_NEAR((x1 - x0 - 4) / d.px_per_mm, 84.0, 1.0);  // crops carry a 2-pixel margin
}

TEST(SvgDigitize, BrokenSvgIsBadInput) {
    const fs::path p = write_svg("broken.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10mm\" height=\"10mm\"><rect");
    EXPECT_THROW(digitize_file(p.string(), {}), InputError);
    fs::remove(p);
    const fs::path e = write_svg("empty.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10mm\" height=\"10mm\"/>");
    try {
        digitize_file(e.string(), {});
        ADD_FAILURE() << "no error";
    } catch (const InputError& err) {
        EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos);
    }
    fs::remove(e);
}

}  // namespace
}  // namespace satinflow
