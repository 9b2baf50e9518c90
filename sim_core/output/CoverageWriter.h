#pragma once
// Writes a radar coverage (patch/Coverage.h) as a GeoTIFF: Byte, 1 seen, 0 hidden, nodata 255
// outside the radius, in the azimuthal-equidistant CRS centred on the ownship (north up), so it
// overlays on the DEM in QGIS and compares cell by cell with gdal_viewshed run in that CRS.
#include "patch/Coverage.h"

#include <string>

namespace sarsnap::core {

/// Writes `path` all or nothing (base/AtomicFiles.h); the ownship, altitude, radius, k-factor
/// and seen fraction go into the file's metadata. Throws InputError naming the file.
void writeCoverageTiff(const Coverage& c, const std::string& path);

} // namespace sarsnap::core
