#pragma once
// Independent referees for the geometry: GDAL's viewshed (the algorithm behind gdal_viewshed)
// for shadows, and GDAL's DEM processing (gdaldem hillshade -alg Horn) for I.N. Used by the
// tests (with stated tolerances) and by `sarsnap-cli validate`, which prints the figures.
#include "sar/SnapshotRequest.h"

#include <gdal_priv.h>

#include <string>
#include <vector>

namespace sarsnap::core {

struct ViewshedComparison {
    double agreement = 0;    ///< fraction of counted patch pixels where lit == visible
    double rawAgreement = 0; ///< the same over all pixels, boundaries included
    long counted = 0;        ///< pixels compared (those near a boundary in either mask excluded)
    long excluded = 0;
    double litFraction = 0;     ///< ours, over all pixels
    double visibleFraction = 0; ///< the viewshed's, over all pixels
    double oursMs = 0;          ///< our shadow stage
    double viewshedMs = 0;      ///< GDALViewshedGenerate on the warped window
    double warpMs = 0;          ///< preparing its DEM (void-filled, warped to AEQD on the observer)
};

/// `gdalwarp -of MEM ARGS` of `src` through GDAL's library API (the referees' and the bench's
/// rasters for gdal_viewshed); nullptr on failure, with CPLGetLastErrorMsg() saying why.
GDALDatasetUniquePtr warpToMemory(GDALDataset& src, std::vector<std::string> args);

/// Runs our shadow stage on a bare-DEM scene (no features) for `request` and GDAL's viewshed
/// from the radar position on the same void-filled DEM, warped to an azimuthal equidistant CRS
/// centred on the observer (so its curvature correction, -cc 0.75 for 4/3 earth or 0 for flat
/// earth, acts in metres). Visibility is sampled at our pixel centres; pixels within one DEM post
/// of a shadow boundary in either mask are not counted.
enum class Referee {
    GdalViewshed, ///< GDAL's viewshed (gdal_viewshed), -cc 1 - 1/k
    GrassViewshed ///< GRASS r.viewshed -c -r refraction_coeff = 1 - 1/k, in a temporary location
};
ViewshedComparison compareWithViewshed(const std::string& demPath, const SnapshotRequest& request, Referee referee = Referee::GdalViewshed);
/// True when GRASS GIS (`grass`) is on the PATH.
bool grassAvailable();

/// The standard referee cases on ../shared/data: São Tomé from the north and north-west, Monaco
/// from the sea to the south, Mt Hood at 5 nmi; 5 to 40 nmi, 500 to 30,000 ft.
struct ViewshedCase {
    std::string name;
    std::string dem; ///< relative to the data folder; "/vsizip/{DATA}/..." for zipped SRTM
    LatLon centre;
    double scaleNmi, rangeNmi, bearingDeg, altFt;
    std::string demPath(const std::string& dataDir) const;
    SnapshotRequest request(Fidelity f, int grid = 256) const;
};
const std::vector<ViewshedCase>& standardViewshedCases();

struct HillshadeComparison {
    double maxDiffGrey = 0; ///< max |ours - gdaldem| over interior pixels, grey levels of 255
    double rmsGrey = 0;
    long pixels = 0;
    double perPixelVsCollimatedMaxGrey = 0; ///< the pipeline's per-pixel radar direction vs collimated
    double perPixelVsCollimatedRmsGrey = 0;
    double oursMs = 0, gdaldemMs = 0;
};

/// On a projected, north-up DEM of square posts: I.N from the pipeline's own incidenceDot, on a
/// patch whose grid is the DEM's posts (padded to a square and turned by quarter turns so the
/// light comes from the patch's near edge), collimated from (azimuth, altitude) on a flat earth,
/// against gdaldem hillshade -alg Horn, both as 1 + 254 max(0, I.N). The azimuth must be 0, 90,
/// 180 or 270 degrees (InputError otherwise). With `radarRangeNmi` > 0 it also states how far
/// incidenceDot's per-pixel direction to a radar at that range (4/3 earth, as snapshots use) is
/// from collimated light over a 2.6 nmi patch at the DEM's centre.
HillshadeComparison compareWithHillshade(const std::string& demPath, double azimuthDeg, double altitudeDeg, double radarRangeNmi = 40.0);

} // namespace sarsnap::core
