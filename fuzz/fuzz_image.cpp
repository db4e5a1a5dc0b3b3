// fuzz_image: the bytes are an image file (PNG or PNM, as `satinflow
// digitize` and the server's uploads read it), decoded under a small pixel
// limit and, when it decodes, digitized, sewn and written into every output
// (fuzz_support.hpp), with option variants picked by the input's hash.
//
// Legitimate outcomes: the image is refused with InputError (not an image,
// truncated, over the pixel limit), or nothing in it can be digitized
// (InputError: no shape), or it goes through everything. Anything else is a
// finding; see fuzz_support.hpp.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "raster/image_io.hpp"

using namespace satinflow;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    LoadOptions load;
    load.max_pixels = fuzz::max_pixels;
    Image image;
    if (!fuzz::accepted([&] { image = decode_image(data, size, load); })) return 0;

    // What the decoder promises: a non-empty image within the limit, its
    // samples exactly width x height x channels.
    FUZZ_CHECK(image.width > 0 && image.height > 0);
    FUZZ_CHECK(uint64_t(image.width) * uint64_t(image.height) <= fuzz::max_pixels);
    FUZZ_CHECK(image.channels >= 1 && image.channels <= 4);
    FUZZ_CHECK(image.samples.size() == size_t(image.width) * size_t(image.height) * size_t(image.channels));

    const uint64_t h = fuzz::input_hash(data, size);
    fuzz::digitize_everything(image, fuzz::digitize_variant(h), fuzz::stitch_variant(h));
    return 0;
}
