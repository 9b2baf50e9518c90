#pragma once
// How the row loops of the late stages are shared out. Row stripes: cv::parallel_for_ makes one
// job per row unless told otherwise, and a job that allocates its row buffers then allocates
// per row; a few dozen rows per job instead. Column bands for the masks that walk along range (the rows) with a state per column (far
// shore, brightening): cv::parallel_for_ over whole bands of columns rather than one job per
// column, so each job reads rows through memory. The masks are integer logic, so their bytes do
// not depend on the band width or the thread count.
#include <opencv2/core.hpp>

#include <algorithm>

namespace sarsnap::core {

/// nstripes for cv::parallel_for_ over `rows` rows: about 64 rows per job. Each row's values do
/// not depend on the stripes, so neither do the bytes.
inline double rowStripes(int rows) { return std::max(1, rows / 64); }

/// Calls work(c0, c1) for column bands [c0, c1) covering 0..cols, in parallel.
template <typename Work> void forColumnBands(int cols, Work&& work)
{
    constexpr int kBand = 128; // a multiple of the vector width; 8 bands at 1024
    const int bands = (cols + kBand - 1) / kBand;
    cv::parallel_for_(
        cv::Range(0, bands),
        [&](const cv::Range& b) {
            for (int i = b.start; i < b.end; ++i) work(i * kBand, std::min(cols, (i + 1) * kBand));
        },
        bands);
}

} // namespace sarsnap::core
