// Column and row of a raster index by a multiplication instead of a division,
// for loops that split many indices of one raster: exact for every 32-bit
// index and width (Lemire, Kaser and Kurz, "Faster remainder by direct
// computation", 2019: with M = floor((2^64 - 1) / w) + 1, i / w is the high
// word of M i, and i % w that of (M i mod 2^64) w; width 1 apart, where M
// does not fit). Width 0 is not allowed.
#pragma once

#include <cstdint>

namespace satinflow {

class RowDivider {
public:
    explicit RowDivider(uint32_t width) : w_(width), m_(~uint64_t(0) / width + 1) {}
    // x = index % width, y = index / width.
    void split(uint32_t index, uint32_t& x, uint32_t& y) const {
        if (w_ == 1) {  // M would be 2^64
            x = 0;
            y = index;
            return;
        }
        const uint64_t low = m_ * index;
        y = uint32_t((unsigned __int128)m_ * index >> 64);
        x = uint32_t((unsigned __int128)low * w_ >> 64);
    }

    // index / width alone.
    uint32_t row(uint32_t index) const {
        return w_ == 1 ? index : uint32_t((unsigned __int128)m_ * index >> 64);
    }

private:
    uint32_t w_;
    uint64_t m_;
};

}  // namespace satinflow
