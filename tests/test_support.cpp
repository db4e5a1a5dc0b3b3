#include "test_support.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace satinflow::test {

CliRun run_cli(const std::string& args, const std::filesystem::path& dir) {
    return run_shell(std::string(SATINFLOW_CLI) + " " + args, dir);
}

CliRun run_shell(const std::string& command, const std::filesystem::path& dir) {
    const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = command + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_text(out);
    r.err = read_text(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

std::filesystem::path fresh_temp_dir(const std::string& name) {
    std::string n = name;
    for (auto& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("satinflow-" + n + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

void ScratchFolderTest::SetUp() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fresh_temp_dir(std::string(info->test_suite_name()) + "-" + info->name());
}

void ScratchFolderTest::TearDown() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

std::filesystem::path ScratchFolderTest::write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

Mask render_glyph(const std::string& font_file, char32_t ch, int pixel_height, double degrees) {
    FT_Library lib;
    if (FT_Init_FreeType(&lib)) throw std::runtime_error("FreeType init");
    FT_Face face;
    if (FT_New_Face(lib, font_file.c_str(), 0, &face)) {
        FT_Done_FreeType(lib);
        throw std::runtime_error("cannot open font " + font_file);
    }
    FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixel_height));
    const double a = degrees * M_PI / 180.0;
    FT_Matrix mat;
    mat.xx = FT_Fixed(std::cos(a) * 0x10000);
    mat.xy = FT_Fixed(-std::sin(a) * 0x10000);
    mat.yx = FT_Fixed(std::sin(a) * 0x10000);
    mat.yy = FT_Fixed(std::cos(a) * 0x10000);
    FT_Set_Transform(face, &mat, nullptr);
    Mask m;
    if (FT_Load_Char(face, FT_ULong(ch), FT_LOAD_RENDER) == 0) {
        const FT_Bitmap& bm = face->glyph->bitmap;
        const int margin = 4;
        m = Mask(int(bm.width) + 2 * margin, int(bm.rows) + 2 * margin);
        for (unsigned y = 0; y < bm.rows; ++y)
            for (unsigned x = 0; x < bm.width; ++x)
                m.at(int(x) + margin, int(y) + margin) = bm.buffer[y * bm.pitch + x] >= 128;
    }
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
    return m;
}

}  // namespace satinflow::test
