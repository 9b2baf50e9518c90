#pragma once
// Shadows from what stands just outside the patch: buildings, towers, canopies between the radar
// and the patch (or beside it, at a squint) shade pixels inside it. The intervening rays see the
// DEM only, so the feature tops in a frame around the patch, as far out as the longest shadow a
// feature can cast (h D / (A - h) for the tallest, D the farthest patch point from the radar, A
// the radar's height above the lowest patch surface), are rasterised here at the patch's pixel
// spacing (pixel centre inside the footprint, as gdal_rasterize without ALL_TOUCHED) and joined
// to each radial ray's horizon before it enters the patch.
#include "patch/PatchGeometry.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::core {

struct OuterFeatures {
    /// Terrain + feature height (metres MSL) at frame pixel (r, c): the patch's pixel grid
    /// extended by `margin` pixels on every side ((N + 2 margin)^2 pixels, patch pixel (0, 0) at
    /// frame pixel (margin, margin)), where a 3-D feature covers the pixel centre outside the
    /// patch; kNone elsewhere (inside the patch, bare ground: the DEM rays see that).
    float top(int r, int c) const
    {
        if (r < 0 || c < 0 || r >= frame || c >= frame) return kNone;
        const int t = tileIndex[static_cast<std::size_t>(r / kTile) * tilesPerSide + c / kTile];
        return t < 0 ? kNone : tiles[static_cast<std::size_t>(t) * kTile * kTile + (r % kTile) * kTile + c % kTile];
    }
    int margin = 0;
    int features = 0;    ///< features with a pixel in the frame
    long pixels = 0;     ///< frame pixels covered
    double reachM = 0;   ///< the longest possible shadow (before the cap)
    bool capped = false; ///< reach limited to half the patch side
    static constexpr float kNone = -1e9f;
    bool empty() const { return pixels == 0; }

    /// The frame in tiles of kTile x kTile pixels, only those a feature covers stored: a frame is
    /// mostly bare (Monaco at 1024: 8,000 covered pixels of 1.4 million), and a dense window over
    /// them was 4 MB to fill with kNone for each snapshot.
    static constexpr int kTile = 32;
    int frame = 0, tilesPerSide = 0;
    std::vector<int> tileIndex; ///< tilesPerSide^2, row-major: the tile's place in `tiles`, -1 none
    std::vector<float> tiles;   ///< kTile^2 values a stored tile, row-major
};

/// The frame of feature tops around the patch for a radar at g's ownship; empty when the scene
/// has no 3-D features near the patch. `patchSurface` (CV_32F, N x N) gives the lowest surface.
OuterFeatures outerFeatureTops(const Scene& scene, const PatchGeometry& g, const cv::Mat& patchSurface);

/// The minimum of `tangent` and the depression tangents of the feature tops a ray from the radar
/// (patch frame (ox, oy), altitude altM; unit direction (ux, uy)) meets in the frame before it
/// enters the patch at distance t0: nearest frame pixel at steps of stepM, from where the ray
/// can first meet the frame.
double outerHorizon(const OuterFeatures& outer, const PatchGeometry& g, double ox, double oy, double altM, double twoRe, double ux,
                    double uy, double t0, double stepM, double tangent);

} // namespace sarsnap::core
