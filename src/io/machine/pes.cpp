// Brother PES version 1: "#PES0001", the PEC block's offset, a short
// header, one CEmbOne/CSewSeg object (what PE-Design edits), then the PEC
// block (what the machines sew).
//
// The object is placed the way PE-Design stores it: CSewSeg coordinates are
// relative to the design's left and bottom edges (x - min_x, y - max_y, y
// down), the transform translates them onto the page, where the 130 x 180 mm
// hoop lies at (350, 100) in 0.1 mm, so the design's centre lands on the
// hoop's centre (1000, 1000), and the extents are the design's box on the page.
#include <string>
#include <utility>
#include <vector>

#include "io/machine/bytes.hpp"
#include "io/machine/encoding.hpp"
#include "io/machine/machine_files.hpp"
#include "io/machine/palettes.hpp"
#include "io/machine/pec.hpp"
#include "satinflow/error.hpp"

namespace satinflow {

namespace {

using namespace machine;

constexpr int32_t hoop_centre = 1000;
constexpr uint32_t stitch_run = 0, jump_run = 1;
// Genuine files keep runs to 1000 points; a longer run continues in the next
// segment from the last point.
constexpr size_t max_run_points = 1000;

struct Segment {
    uint32_t type;
    uint32_t colour;           // PEC palette index
    std::vector<Point> points;  // CSewSeg coordinates
};

// Stitch runs (the needle's path, from where it stood when the run began)
// and jumps (from, to), split at colour changes; trims leave no trace.
std::vector<Segment> sew_segments(const EncodedPlan& enc, const std::vector<int>& palette) {
    const Bounds& b = enc.bounds;
    auto local = [&](Point p) { return Point{p.x - b.min_x, p.y - b.max_y}; };
    std::vector<Segment> segs;
    bool open = false;  // whether segs.back() may grow
    size_t block = 0;
    Point pen;
    for (const Step& s : enc.steps) {
        const uint32_t colour = uint32_t(palette[block]);
        switch (s.op) {
            case Op::stitch:
                if (!open || segs.back().type != stitch_run || segs.back().points.size() >= max_run_points) {
                    segs.push_back({stitch_run, colour, {}});
                    if (pen != s.at) segs.back().points.push_back(local(pen));
                }
                segs.back().points.push_back(local(s.at));
                open = true;
                break;
            case Op::jump:
                if (open && segs.back().type == jump_run)
                    segs.back().points.back() = local(s.at);
                else
                    segs.push_back({jump_run, colour, {local(pen), local(s.at)}});
                open = true;
                break;
            case Op::trim: break;
            case Op::color_change:
                open = false;
                ++block;
                break;
        }
        pen = s.at;
    }
    if (segs.size() > 0xffff) throw InputError("the stitch plan has too many stitch runs and jumps for a PES file");
    return segs;
}

void put_pes_string(std::string& out, const std::string& s) {
    put_u16le(out, uint32_t(s.size()));
    out += s;
}

void put_object(std::string& out, const Bounds& b, const std::vector<Segment>& segs) {
    const int32_t w = b.width(), h = b.height();
    const int32_t left = hoop_centre - w / 2, top = hoop_centre - h / 2;

    put_pes_string(out, "CEmbOne");
    for (int copy = 0; copy < 2; ++copy) {
        put_s16le(out, left);
        put_s16le(out, top);
        put_s16le(out, left + w);
        put_s16le(out, top + h);
    }
    for (float v : {1.0f, 0.0f, 0.0f, 1.0f, float(left), float(top + h)}) put_f32le(out, v);
    put_u16le(out, 1);
    put_s16le(out, 0);  // the object's left edge in its coordinates
    put_s16le(out, 0);  // and its bottom edge
    put_u16le(out, uint32_t(w));
    put_u16le(out, uint32_t(h));
    out += std::string(8, '\0');
    put_u16le(out, uint32_t(segs.size()));
    put_u16le(out, 0xffff);  // another block follows
    put_u16le(out, 0);

    put_pes_string(out, "CSewSeg");
    for (size_t i = 0; i < segs.size(); ++i) {
        if (i > 0) put_u16le(out, 0x8003);  // the list continues
        put_u16le(out, segs[i].type);
        put_u16le(out, segs[i].colour);
        put_u16le(out, uint32_t(segs[i].points.size()));
        for (const Point& p : segs[i].points) {
            put_s16le(out, p.x);
            put_s16le(out, p.y);
        }
    }
    // Where each colour starts: segment index and PEC palette index.
    std::vector<std::pair<uint32_t, uint32_t>> colour_starts;
    for (size_t i = 0; i < segs.size(); ++i)
        if (i == 0 || segs[i].colour != segs[i - 1].colour) colour_starts.emplace_back(uint32_t(i), segs[i].colour);
    put_u16le(out, uint32_t(colour_starts.size()));
    for (const auto& [index, colour] : colour_starts) {
        put_u16le(out, index);
        put_u16le(out, colour);
    }
}

}  // namespace

std::string pes_bytes(const StitchPlan& plan, const std::string& label) {
    const EncodedPlan enc = encode_plan(plan, YAxis::down);
    std::vector<int> palette;
    for (const Thread& t : enc.block_threads) palette.push_back(pec_palette_index(t));
    const std::vector<Segment> segs = sew_segments(enc, palette);

    std::string out = "#PES0001";
    const size_t pec_offset_at = out.size();
    put_u32le(out, 0);  // patched below
    put_u16le(out, 1);  // hoop: 130 x 180 mm
    put_u16le(out, 1);  // use the existing design area
    put_u16le(out, segs.empty() ? 0 : 1);  // objects
    if (segs.empty()) {
        put_u16le(out, 0);  // no block follows
        put_u16le(out, 0);
    } else {
        put_u16le(out, 0xffff);
        put_u16le(out, 0);
        put_object(out, enc.bounds, segs);
        put_u16le(out, 0);  // no more blocks
        put_u16le(out, 0);
    }
    patch_u32le(out, pec_offset_at, uint32_t(out.size()));
    return out + pec_block(enc, palette, label);
}

}  // namespace satinflow
