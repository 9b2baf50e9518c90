#include "scene/LandCover.h"

#include "base/Error.h"
#include "scene/GdalOpen.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace sarsnap::core {

struct LandCover::Impl {
    GDALDatasetUniquePtr ds;
    std::vector<std::int32_t> codes;
    std::array<double, 6> inv{};
    std::unique_ptr<OGRCoordinateTransformation> toRaster;
    mutable std::mutex mutex; // OGRCoordinateTransformation is not thread-safe
    std::map<int, Cell> lut;
};

LandCover::~LandCover() = default;

std::shared_ptr<LandCover> LandCover::open(const std::string& path, const LandCoverMapping& mapping)
{
    GDALAllRegister();
    std::shared_ptr<LandCover> lc(new LandCover());
    lc->impl_ = std::make_unique<Impl>();
    lc->path_ = path;
    Impl& im = *lc->impl_;
    im.ds.reset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!im.ds) throwOpenError(path, path, "a land-cover raster");
    lc->w_ = im.ds->GetRasterXSize();
    lc->h_ = im.ds->GetRasterYSize();
    if (static_cast<double>(lc->w_) * lc->h_ > 400e6)
        throw InputError(describe(path, "", "land-cover raster larger than 400 Mcells; tile it or use a VRT subset"));
    std::array<double, 6> gt{};
    if (im.ds->GetGeoTransform(gt.data()) != CE_None || !GDALInvGeoTransform(gt.data(), im.inv.data()))
        throw InputError(describe(path, "geotransform", "the raster has no usable georeference"));
    const OGRSpatialReference* srs = im.ds->GetSpatialRef();
    if (!srs) throw InputError(describe(path, "CRS", "the raster has no coordinate reference system"));
    OGRSpatialReference wgs84, dst(*srs);
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    dst.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    im.toRaster.reset(OGRCreateCoordinateTransformation(&wgs84, &dst));
    std::unique_ptr<OGRCoordinateTransformation> back(OGRCreateCoordinateTransformation(&dst, &wgs84));
    if (!im.toRaster || !back) throw InputError(describe(path, "CRS", "no transformation to WGS84 is available"));
    im.codes.resize(static_cast<std::size_t>(lc->w_) * lc->h_);
    GDALRasterBand* band = im.ds->GetRasterBand(1);
    if (band->RasterIO(GF_Read, 0, 0, lc->w_, lc->h_, im.codes.data(), lc->w_, lc->h_, GDT_Int32, 0, 0) != CE_None)
        throw InputError(describe(path, "", std::string("read failed: ") + CPLGetLastErrorMsg()));
    int hasNd = 0;
    const double nd = band->GetNoDataValue(&hasNd);
    for (std::int32_t c : im.codes) {
        if (hasNd && c == nd) continue;
        ++lc->counts_[c];
    }
    for (const auto& [code, n] : lc->counts_) {
        (void)n;
        Cell cell;
        if (const auto* cls = mapping.find(code)) {
            cell.material = cls->material;
            cell.heightM = cls->heightM;
        }
        im.lut[code] = cell;
    }
    double w = 1e9, s = 1e9, e = -1e9, n = -1e9;
    for (int k = 0; k <= 8; ++k)
        for (int side = 0; side < 4; ++side) {
            const double t = k / 8.0;
            double x = side < 2 ? t * lc->w_ : (side == 2 ? 0 : lc->w_);
            double y = side < 2 ? (side == 0 ? 0 : lc->h_) : t * lc->h_;
            double gx = gt[0] + gt[1] * x + gt[2] * y, gy = gt[3] + gt[4] * x + gt[5] * y;
            back->Transform(1, &gx, &gy);
            w = std::min(w, gx);
            e = std::max(e, gx);
            s = std::min(s, gy);
            n = std::max(n, gy);
        }
    lc->bounds_ = {w, s, e, n};
    return lc;
}

LandCover::Cell LandCover::at(LatLon p) const
{
    double x = p.lonDeg, y = p.latDeg;
    {
        std::lock_guard lock(impl_->mutex);
        if (!impl_->toRaster->Transform(1, &x, &y)) return {};
    }
    const double px = impl_->inv[0] + impl_->inv[1] * x + impl_->inv[2] * y;
    const double py = impl_->inv[3] + impl_->inv[4] * x + impl_->inv[5] * y;
    if (!(px >= 0 && py >= 0 && px < w_ && py < h_)) return {};
    const int code = impl_->codes[static_cast<std::size_t>(py) * w_ + static_cast<std::size_t>(px)];
    auto it = impl_->lut.find(code);
    return it == impl_->lut.end() ? Cell{} : it->second;
}

} // namespace sarsnap::core
