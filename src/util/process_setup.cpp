#include "util/process_setup.hpp"

#include <malloc.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace satinflow {

void prepare_process() {
    // Over a file size limit (ulimit -f) a write then fails with EFBIG and
    // is reported as an output that cannot be written, its temporary file
    // removed, instead of the process being killed mid-write.
    std::signal(SIGXFSZ, SIG_IGN);
#if !defined(__SANITIZE_ADDRESS__)
    ::mallopt(M_MMAP_THRESHOLD, 1 << 30);
    ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
    ::mallopt(M_TOP_PAD, 16 << 20);
#endif
}

void restart_with_huge_pages(char** argv) {
#if !defined(__SANITIZE_ADDRESS__)
    if (!std::getenv("GLIBC_TUNABLES") && !std::getenv("SATINFLOW_NO_HUGEPAGES") &&
        ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1) == 0) {
        ::execv("/proc/self/exe", argv);
        ::unsetenv("GLIBC_TUNABLES");
    }
#else
    (void)argv;
#endif
}

void prepare_process(char** argv) {
    restart_with_huge_pages(argv);
    prepare_process();
}

}  // namespace satinflow
