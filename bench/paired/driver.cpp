// bench/paired/paired_times.sh's program: the skeleton of each input by the
// two libraries (a: the base tree, b: the working tree) in turns, in one
// process, so that both meet the machine in the same state; prints per
// stage the ratio b / a of the fastest run, of the first quartile and of the
// median.
//
//   paired_times PAIRS FILE...
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

void sf_b_prepare(char**);
void* sf_a_load(const char*);
void* sf_b_load(const char*);
void sf_a_run(void*, double*);
void sf_b_run(void*, double*);

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: paired_times PAIRS FILE...\n");
        return 2;
    }
    // The allocator settings of the satinflow program and of
    // satinflow_stage_times (the working tree's), for both sides.
    sf_b_prepare(argv);
    const int pairs = std::atoi(argv[1]);
    const char* names[8] = {"contour", "feature_transform", "medial_axis", "thinning",
                            "pruning", "vectorization",     "mapping",     "skeleton"};
    for (int file = 2; file < argc; ++file) {
        void* ia = sf_a_load(argv[file]);
        void* ib = sf_b_load(argv[file]);
        std::vector<double> a[8], b[8];
        double ms[8];
        for (int k = 0; k < 3; ++k) sf_a_run(ia, ms), sf_b_run(ib, ms);  // (warming up)
        for (int k = 0; k < pairs; ++k)
            for (int turn = 0; turn < 2; ++turn) {
                const bool run_a = (turn == 0) == (k % 2 == 0);  // the order alternates
                (run_a ? sf_a_run : sf_b_run)(run_a ? ia : ib, ms);
                for (int s = 0; s < 8; ++s) (run_a ? a : b)[s].push_back(ms[s]);
            }
        std::printf("%s (%d pairs; ms, base -> working tree)\n", argv[file], pairs);
        for (int s = 0; s < 8; ++s) {
            std::sort(a[s].begin(), a[s].end());
            std::sort(b[s].begin(), b[s].end());
            auto at = [](const std::vector<double>& v, double f) { return v[size_t(f * double(v.size() - 1))]; };
            std::printf("  %-18s min %8.3f -> %8.3f (%.3f)   q25 (%.3f)   median %8.3f -> %8.3f (%.3f)\n", names[s],
                        at(a[s], 0), at(b[s], 0), at(b[s], 0) / at(a[s], 0), at(b[s], .25) / at(a[s], .25),
                        at(a[s], .5), at(b[s], .5), at(b[s], .5) / at(a[s], .5));
        }
    }
    return 0;
}
