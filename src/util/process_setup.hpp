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
// Neither applies under AddressSanitizer, which has its own allocator.
// Besides, SIGXFSZ is ignored, so that a file size limit makes a write fail
// (and be reported) rather than kill the program.
#pragma once

namespace satinflow {

void prepare_process(char** argv);

}  // namespace satinflow
