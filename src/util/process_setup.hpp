// Process-wide allocator settings for satinflow's programs (the command-line
// tool and the benchmark tools, so both measure the same thing).
//
// The skeleton works on a few full-size buffers per shape, and on virtual
// machines the first touch of every 4 KiB page can cost more than the work
// done on it. Two settings help:
//  - freed buffers stay in the heap for the next stage to reuse instead of
//    going back to the kernel and being faulted in again (mallopt);
//  - glibc backs its heap with transparent huge pages when the tunable
//    glibc.malloc.hugetlb=1 is set, which it reads only at start-up: so the
//    program starts itself once more with it, unless the user set
//    GLIBC_TUNABLES or SATINFLOW_NO_HUGEPAGES. If that fails it goes on.
//    The second start costs about what the first did (loading the shared
//    libraries: 20 ms here when this was measured, 6 ms since the program
//    stopped linking librsvg and the HTTP library), so the command-line tool
//    restarts only where huge pages win that back: for images of
//    huge_page_pixels working pixels and more, and for batch runs and the
//    server, which last.
// Neither applies under AddressSanitizer, which has its own allocator.
// Besides, SIGXFSZ is ignored, so that a file size limit makes a write fail
// (and be reported) rather than kill the program.
#pragma once

#include <cstdint>

namespace satinflow {

// The signal and mallopt settings.
void prepare_process();

// Starts the program again (argv as given) with the huge-page tunable, unless
// it is set already, SATINFLOW_NO_HUGEPAGES is set, or under
// AddressSanitizer; returns only then, or when the start fails.
void restart_with_huge_pages(char** argv);

// Both: the restart first (the benchmark tools, which always want it).
void prepare_process(char** argv);

// From this many working pixels on (1 Mi: 1024 x 1024), a single run of the
// command-line tool is faster with huge pages than without, its second start
// included (measured, the skeleton command, fastest of 9: 1024^2 63 ms with
// huge pages from the start, 75 without, the second start about 7 ms; 512^2
// 31 against 33, where the start costs more than it saves).
inline constexpr uint64_t huge_page_pixels = uint64_t(1) << 20;

}  // namespace satinflow
