// Runs fn(i) for i in [0, n) on up to `threads` threads (0: all cores), each
// index exactly once; the first exception thrown stops the remaining work and
// is rethrown. Callers write results to slot i, so outputs never depend on
// the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace satinflow {

template <class Fn>
void parallel_for(size_t n, int threads, Fn fn) {
    int t = threads > 0 ? threads : int(std::thread::hardware_concurrency());
    t = std::max(1, std::min<int>(t, int(std::min<size_t>(n, 1 << 16))));
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    auto work = [&] {
        while (!failed) {
            const size_t i = next++;
            if (i >= n) return;
            try {
                fn(i);
            } catch (...) {
                if (!failed.exchange(true)) failure = std::current_exception();
            }
        }
    };
    if (t == 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (int k = 0; k < t; ++k) pool.emplace_back(work);
        for (auto& th : pool) th.join();
    }
    if (failure) std::rethrow_exception(failure);
}

}  // namespace satinflow
