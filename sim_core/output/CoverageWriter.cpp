#include "output/CoverageWriter.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "output/SnapshotWriter.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <sstream>

namespace sarsnap::core {

namespace {
std::string num(double v)
{
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}
} // namespace

void writeCoverageTiff(const Coverage& c, const std::string& path)
{
    GDALAllRegister();
    AtomicFiles files;
    const std::string temp = files.add(path);
    cv::Mat m = c.seen.isContinuous() ? c.seen : c.seen.clone();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    char** opts = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    GDALDatasetUniquePtr ds(drv->Create(temp.c_str(), m.cols, m.rows, 1, GDT_Byte, opts));
    CSLDestroy(opts);
    if (!ds) throw InputError(describe(path, "", std::string("cannot create: ") + CPLGetLastErrorMsg()));
    auto gt = patchGeoTransform(*c.geometry);
    ds->SetGeoTransform(gt.data());
    OGRSpatialReference srs;
    srs.importFromProj4(patchCrsProj4(*c.geometry).c_str());
    ds->SetSpatialRef(&srs);
    const CoverageRequest& r = c.request;
    ds->SetMetadataItem("SARSNAP_OWNSHIP_LAT", num(r.ownship.latDeg).c_str());
    ds->SetMetadataItem("SARSNAP_OWNSHIP_LON", num(r.ownship.lonDeg).c_str());
    ds->SetMetadataItem("SARSNAP_ALT_FT", num(r.altFt).c_str());
    ds->SetMetadataItem("SARSNAP_RADIUS_NMI", num(r.radiusNmi).c_str());
    ds->SetMetadataItem("SARSNAP_EARTH", r.curvature ? ("k=" + num(r.kFactor)).c_str() : "flat");
    ds->SetMetadataItem("SARSNAP_SEEN_FRACTION", num(c.seenFraction).c_str());
    ds->SetMetadataItem("SARSNAP_VALUES", "1 seen, 0 hidden, 255 outside the radius (nodata)");
    GDALRasterBand* band = ds->GetRasterBand(1);
    band->SetNoDataValue(kCoverageOutside);
    if (band->RasterIO(GF_Write, 0, 0, m.cols, m.rows, m.data, m.cols, m.rows, GDT_Byte, 0, 0) != CE_None)
        throw InputError(describe(path, "", std::string("cannot write: ") + CPLGetLastErrorMsg()));
    CPLErrorReset();
    ds.reset();
    if (CPLGetLastErrorType() == CE_Failure) throw InputError(describe(path, "", std::string("cannot write: ") + CPLGetLastErrorMsg()));
    files.commit();
}

} // namespace sarsnap::core
