// Shapes and files for the tests: synthetic masks, rotated masks, letters
// rendered with FreeType, and the shared test images.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <random>
#include <string>
#include <vector>

#include "satinflow/image.hpp"
#include "skeleton/thinning.hpp"

namespace satinflow::test {

inline std::filesystem::path shared_data() {
    return std::filesystem::path(SATINFLOW_SOURCE_DIR) / ".." / "shared" / "data";
}

// Every PNG under ../shared/data except the authors' skeleton drawing.
inline std::vector<std::filesystem::path> shared_images() {
    std::vector<std::filesystem::path> out;
    if (!std::filesystem::exists(shared_data())) return out;
    for (auto& e : std::filesystem::recursive_directory_iterator(shared_data()))
        if (e.path().extension() == ".png" && e.path().filename().string().find("skeleton") == std::string::npos)
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

inline Mask disk_mask(int size, double cx, double cy, double r) {
    Mask m(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            m.at(x, y) = (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
    return m;
}

inline Mask ring_mask(int size, double cx, double cy, double r0, double r1) {
    Mask m(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
            m.at(x, y) = d2 <= r1 * r1 && d2 >= r0 * r0;
        }
    return m;
}

inline Mask rect_mask(int w, int h, int x0, int y0, int x1, int y1) {
    Mask m(w, h);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) m.at(x, y) = 1;
    return m;
}

// Rotates a mask by `degrees` about its centre (nearest sample of a bilinear
// weight), into a canvas large enough to hold it.
inline Mask rotate_mask(const Mask& m, double degrees) {
    const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    const int size = int(std::ceil(std::hypot(m.width, m.height))) + 4;
    Mask out(size, size);
    const double cx = (m.width - 1) / 2.0, cy = (m.height - 1) / 2.0, oc = (size - 1) / 2.0;
    auto val = [&](int x, int y) { return double(m.get(x, y)); };
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            double dx = x - oc, dy = y - oc;
            double sx = c * dx + s * dy + cx, sy = -s * dx + c * dy + cy;
            int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
            double fx = sx - x0, fy = sy - y0;
            double v = val(x0, y0) * (1 - fx) * (1 - fy) + val(x0 + 1, y0) * fx * (1 - fy) +
                       val(x0, y0 + 1) * (1 - fx) * fy + val(x0 + 1, y0 + 1) * fx * fy;
            out.at(x, y) = v > 0.5;
        }
    return out;
}

// Rotation by 90 degrees clockwise, exact.
inline Mask rotate90(const Mask& m) {
    Mask out(m.height, m.width);
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) out.at(m.height - 1 - y, x) = m.at(x, y);
    return out;
}

// Flips a random share of the pixels on the shape's edge, each only when the
// flip is topology-preserving (the pixel is simple for the shape or for its
// complement), so the noise roughens the boundary without making holes or
// specks.
inline Mask boundary_noise(const Mask& m, double share, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    Mask out = m;
    for (int y = 1; y + 1 < m.height; ++y)
        for (int x = 1; x + 1 < m.width; ++x) {
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) edge = edge || m.get(x + dx, y + dy) != m.get(x, y);
            if (!edge || u(rng) >= share) continue;
            if (out.at(x, y)) {
                if (is_simple(neighbourhood(out, x, y))) out.at(x, y) = 0;
            } else {
                // Adding p is topology-preserving when p is simple in the set with p.
                out.at(x, y) = 1;
                if (!is_simple(neighbourhood(out, x, y))) out.at(x, y) = 0;
            }
        }
    return out;
}

inline Mask random_mask(int w, int h, double density, unsigned seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution b(density);
    Mask m(w, h);
    for (auto& v : m.data) v = b(rng);
    return m;
}

// A grey image of the mask, white shape on a one-pixel black border (the
// border-colour rule then picks the shape): mask pixel (0, 0) is image pixel
// (1, 1).
inline Image padded_image(const Mask& m) {
    Image img;
    img.width = m.width + 2;
    img.height = m.height + 2;
    img.channels = 1;
    img.samples.assign(size_t(img.width) * img.height, 0);
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            img.samples[size_t(y + 1) * img.width + x + 1] = m.at(x, y) ? 65535 : 0;
    return img;
}

// Font files of Debian's fonts-liberation (or fonts-liberation2).
inline std::string liberation_font(const std::string& file) {
    for (const char* dir : {"/usr/share/fonts/truetype/liberation/", "/usr/share/fonts/truetype/liberation2/"}) {
        std::string p = std::string(dir) + file;
        if (std::filesystem::exists(p)) return p;
    }
    return {};
}

// How often `needle` occurs in `hay` (overlapping occurrences count).
inline size_t count_of(const std::string& hay, const std::string& needle) {
    size_t n = 0;
    for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
    return n;
}

// A file's bytes (empty when it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A path in single quotes for the shell.
inline std::string shell_quote(const std::filesystem::path& p) {
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
}

// The sample image shipped in the repository (the authors' letter B).
inline std::filesystem::path sample_image() {
    return std::filesystem::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
}

// Exactly one line, ending with a newline (as every error message is).
inline bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

// A run of the command-line program (SATINFLOW_CLI): its exit code and what
// it wrote on standard output and standard error.
struct CliRun {
    int code = -1;
    std::string out, err;
};

// Runs `satinflow ARGS` through the shell (ARGS quoted as the shell needs),
// its output captured in files in `dir`.
CliRun run_cli(const std::string& args, const std::filesystem::path& dir);
// A shell command line, its output captured the same way.
CliRun run_shell(const std::string& command, const std::filesystem::path& dir);

// An empty folder of its own under the system's temporary folder.
std::filesystem::path fresh_temp_dir(const std::string& name);

// A fixture with a fresh folder per test (named after the test), removed
// afterwards.
class ScratchFolderTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    // Writes `bytes` to the file `name` in the folder; its path.
    std::filesystem::path write(const std::string& name, const std::string& bytes) const;
    std::filesystem::path dir_;
};

// A glyph rendered at `pixel_height` and rotated by `degrees`, with a margin,
// thresholded at half coverage.
Mask render_glyph(const std::string& font_file, char32_t ch, int pixel_height, double degrees = 0);

}  // namespace satinflow::test
