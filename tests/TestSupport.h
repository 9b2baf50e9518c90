#pragma once
// Helpers shared by the Qt Test executables: where the real data lives, skipping when it is
// absent, and small GDAL rasters made by the tests themselves.
#include <QString>
#include <QTest>

#include <functional>
#include <string>
#include <vector>

namespace sarsnap::test {

/// ../shared/data (or $SARSNAP_DATA); empty when absent.
QString sharedDataDir();

/// Skips the current test with a clear message when ../shared/data/<sub> is absent.
#define SARSNAP_REQUIRE_DATA(sub)                                                                            \
    const QString dataDir_ = sarsnap::test::sharedDataDir();                                                 \
    if (dataDir_.isEmpty() || !QFileInfo::exists(dataDir_ + "/" sub))                                       \
        QSKIP(qPrintable(QString("real data %1/%2 absent (see ../shared/data/README.md)").arg(dataDir_, sub)));

/// Writes a single-band Float32 GeoTIFF. `epsg` 4326 for lat/lon; gt is GDAL's geotransform.
void writeRaster(const std::string& path, int width, int height, const double gt[6], int epsg,
                 const std::vector<float>& values, const double* noData = nullptr);

/// A VRT mosaic of 4 x 4 geographic tiles of 600 x 600 posts at 3" (2400 x 2400 posts, 10 x 10
/// DEM blocks) over 0..2 degrees; value(tileRow, tileCol, postRow, postCol) in metres.
std::string writeTileMosaic(const std::string& dir, const std::function<float(int, int, int, int)>& value);

/// A fresh temporary folder under the build tree for one test.
std::string tempDir(const std::string& name);

} // namespace sarsnap::test
