// Libraries loaded on first use (src/util/shared_library.hpp): a library
// found gives its functions, one missing or lacking a function gives a
// reason that names it, and the libraries the program loads this way have
// every function it lists.
#include <gtest/gtest.h>
#include <zlib.h>

#include <string>

#include "input/text_libraries.hpp"
#include "util/cairo_library.hpp"
#include "util/shared_library.hpp"

namespace {

using namespace satinflow;

#define ZLIB_FUNCTIONS(X) X(zlibVersion) X(crc32)
struct Zlib {
    ZLIB_FUNCTIONS(SATINFLOW_LIBRARY_FUNCTION)
};

TEST(SharedLibrary, FoundLibraryGivesItsFunctions) {
    const LoadedLibrary<Zlib> z =
        load_library<Zlib>("libz.so.1", "test needs", [](auto& find, Zlib& l) { ZLIB_FUNCTIONS(SATINFLOW_FIND_FUNCTION) });
    ASSERT_EQ(z.error, "");
    EXPECT_EQ(std::string(z.functions.zlibVersion()), std::string(zlibVersion()));
    const unsigned char text[] = "123456789";
    EXPECT_EQ(z.functions.crc32(0, text, 9), 0xCBF43926u);  // the CRC-32 check value
}

TEST(SharedLibrary, MissingLibraryOrFunctionIsNamed) {
    const LoadedLibrary<Zlib> none = load_library<Zlib>("libsatinflow-none.so.9", "tests need", [](auto& find, Zlib& l) {
        ZLIB_FUNCTIONS(SATINFLOW_FIND_FUNCTION)
    });
    EXPECT_EQ(none.error.rfind("tests need libsatinflow-none.so.9: ", 0), 0u) << none.error;
    EXPECT_EQ(none.functions.zlibVersion, nullptr);
    struct Half {
        decltype(&::zlibVersion) zlibVersion = nullptr;
        decltype(&::zlibVersion) absent = nullptr;
    };
    const LoadedLibrary<Half> half = load_library<Half>("libz.so.1", "tests need", [](auto& find, Half& l) {
        find(l.zlibVersion, "zlibVersion");
        find(l.absent, "satinflow_absent_function");
    });
    EXPECT_EQ(half.error, "libz.so.1 has no satinflow_absent_function");
}

TEST(SharedLibrary, TheProgramsLibrariesHaveEveryFunctionItCalls) {
    // (Each throws, naming what is missing, where one is not found.)
    const CairoLibrary& c = cairo();
    EXPECT_NE(c.cairo_create, nullptr);
    EXPECT_STREQ(c.cairo_status_to_string(CAIRO_STATUS_SUCCESS), cairo_status_to_string(CAIRO_STATUS_SUCCESS));
    EXPECT_NE(freetype().FT_Init_FreeType, nullptr);
    EXPECT_NE(harfbuzz().hb_shape, nullptr);
    EXPECT_NE(fontconfig().FcFontMatch, nullptr);
    EXPECT_EQ(&cairo(), &c);  // loaded once
}

}  // namespace
