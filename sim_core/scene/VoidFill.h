#pragma once
// Void handling on a window of posts: label 4-connected void regions, fill the small ones by
// inverse-distance weighting from their valid rim (as gdal_fillnodata does), give the large ones
// the fallback elevation. Plain arrays so it can be tested on its own.
#include "scene/Dem.h"

#include <cstdint>
#include <vector>

namespace sarsnap::core {

struct VoidFillResult {
    std::int64_t filled = 0;   ///< void posts filled by interpolation
    std::int64_t fallback = 0; ///< void posts set to the fallback elevation
};

/// `values` is a row-major width x height window; `isVoid[i]` marks void posts. On return every
/// post has a usable value and `state` says which were filled or fell back. A void region is small
/// when its bounding box spans at most maxFillSpanPosts in both directions and it does not touch a
/// window side listed in `openSides` (bit 0 west, 1 east, 2 north, 3 south): those sides continue
/// into unread raster, so a region reaching them may be larger than it looks.
VoidFillResult fillVoids(std::vector<float>& values, const std::vector<std::uint8_t>& isVoid, int width, int height,
                         const VoidPolicy& policy, unsigned openSides, std::vector<PostState>& state);

} // namespace sarsnap::core
