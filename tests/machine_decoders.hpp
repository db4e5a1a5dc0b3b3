// Readers of the machine files for the tests, written from
// ../shared/reference/embroidery.md alone (nothing of the writers is used):
// each turns a file back into its header figures and its records with
// absolute needle positions, in 0.1 mm in the file's own frame, and throws
// std::runtime_error at the first byte that breaks the format.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace satinflow::test {

enum class Rec { stitch, jump, trim, color_change, end };

struct Record {
    Rec kind = Rec::stitch;
    int x = 0, y = 0;  // the needle after the record
    bool operator==(const Record&) const = default;
};

std::string to_string(const Record& r);

struct DstFile {
    std::string label;  // as stored, with its padding
    long st = 0, co = 0, plus_x = 0, minus_x = 0, plus_y = 0, minus_y = 0, ax = 0, ay = 0;
    std::string mx, my, pd;   // the fields' text after the colon
    std::vector<Record> records;  // y up, END last
};
DstFile decode_dst(const std::string& bytes);

std::vector<Record> decode_exp(const std::string& bytes);  // y up

struct JefFile {
    uint32_t stitch_offset = 0, flags = 0, colours = 0, points = 0, hoop = 0;
    std::string date;  // 14 characters
    std::array<int32_t, 4> extents{};                  // left, top, right, bottom
    std::array<std::array<int32_t, 4>, 4> edges{};     // per hoop block
    std::vector<uint32_t> palette, block_kinds;        // one each per colour
    size_t data_bytes = 0;                             // from the offset to the end of the file
    std::vector<Record> records;                       // y up, end last
};
JefFile decode_jef(const std::string& bytes);

using Thumbnail = std::array<uint8_t, 228>;
bool pixel(const Thumbnail& t, int x, int y);

struct PecBlock {
    std::string label;  // the 16 characters after "LA:"
    int stride = 0, icon_height = 0;
    std::vector<int> palette;  // one per colour
    int width = 0, height = 0;
    uint32_t block_length = 0;
    std::vector<Record> records;  // y down, from the top-left corner, the leading jump first, end last
    std::vector<Thumbnail> thumbnails;
};
// A PEC block that runs to the end of `bytes`, from `offset`.
PecBlock decode_pec(const std::string& bytes, size_t offset);

struct PesSegment {
    int type = 0, colour = 0;
    std::vector<std::array<int, 2>> points;
};

struct PesFile {
    uint32_t pec_offset = 0;
    int hoop = 0, design_area = 0, objects = 0;
    std::array<int, 8> extents{};
    std::array<float, 6> transform{};
    int object_x = 0, object_y = 0, object_width = 0, object_height = 0, sections = 0;
    std::vector<PesSegment> segments;
    std::vector<std::array<int, 2>> colour_starts;  // segment, PEC colour
    PecBlock pec;
};
PesFile decode_pes(const std::string& bytes);

}  // namespace satinflow::test
