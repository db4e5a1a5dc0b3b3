// One side of bench/paired/paired_times.sh: compiled once for each tree,
// with -Dsatinflow=NAME (the tree's library was built with the same
// renaming, so both live in one program) and -DSIDE=NAME.
#include <chrono>

#include "raster/image_io.hpp"
#include "satinflow/pipeline.hpp"
#include "util/process_setup.hpp"

#define SIDE_FN2(side, name) side##_##name
#define SIDE_FN(side, name) SIDE_FN2(side, name)

using namespace satinflow;

// The satinflow program's process settings (allocator), as this side's
// library makes them; may start the program again (exec).
void SIDE_FN(SIDE, prepare)(char** argv) { prepare_process(argv); }

// The image of a file, decoded by this side.
void* SIDE_FN(SIDE, load)(const char* path) { return new Image(load_image(path, LoadOptions{})); }

// One single-threaded skeletonize_image of a loaded image; into ms: the
// stages summed over the shapes (contour, feature transform, medial axis,
// thinning, pruning, vectorization, mapping), then the whole call.
void SIDE_FN(SIDE, run)(void* image, double* ms) {
    PipelineOptions o;
    o.threads = 1;
    const auto t0 = std::chrono::steady_clock::now();
    const SkeletonResult r = skeletonize_image(*static_cast<const Image*>(image), o);
    const auto t1 = std::chrono::steady_clock::now();
    StageTimes s;
    for (const auto& shape : r.shapes) s += shape.times;
    const double stages[7] = {s.contour_ms,  s.feature_transform_ms, s.medial_axis_ms,  s.thinning_ms,
                              s.pruning_ms, s.vectorization_ms,     s.mapping_ms};
    for (int k = 0; k < 7; ++k) ms[k] = stages[k];
    ms[7] = std::chrono::duration<double, std::milli>(t1 - t0).count();
}
