#pragma once
// The one bilinear kernel over DEM posts (Dem::sampleMany, DemSampler, DemWindow): the callers
// differ only in where the posts come from and in their rule off the raster, which each states.
#include "scene/Dem.h"

#include <algorithm>

namespace sarsnap::core {

/// Bilinear at fractional post coordinates (c, r), already inside [0, w - 1] x [0, h - 1], over a
/// w x h grid whose post(ci, ri, PostState&) returns the value. The result is flagged fallback
/// when any post with a non-zero weight is a fallback post.
template <typename PostFn> ElevationSample bilinearPosts(double c, double r, int w, int h, PostFn&& post)
{
    const int c0 = std::min(static_cast<int>(c), std::max(0, w - 2)), r0 = std::min(static_cast<int>(r), std::max(0, h - 2));
    const int c1 = std::min(c0 + 1, w - 1), r1 = std::min(r0 + 1, h - 1);
    const double fx = c - c0, fy = r - r0;
    PostState s[4];
    const double v00 = post(c0, r0, s[0]), v10 = post(c1, r0, s[1]), v01 = post(c0, r1, s[2]), v11 = post(c1, r1, s[3]);
    const double wt[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    ElevationSample out{wt[0] * v00 + wt[1] * v10 + wt[2] * v01 + wt[3] * v11, true, false};
    for (int i = 0; i < 4; ++i)
        if (s[i] == PostState::Fallback && wt[i] > 1e-12) out.fallback = true;
    return out;
}

} // namespace sarsnap::core
