#include "TestSupport.h"

#include <QDir>
#include <QFileInfo>

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <filesystem>
#include <stdexcept>

namespace sarsnap::test {

QString sharedDataDir()
{
    QString d = qEnvironmentVariable("SARSNAP_DATA");
    if (d.isEmpty()) d = QStringLiteral(SARSNAP_DEFAULT_DATA_DIR);
    return QFileInfo::exists(d) ? QDir(d).absolutePath() : QString();
}

void writeRaster(const std::string& path, int width, int height, const double gt[6], int epsg,
                 const std::vector<float>& values, const double* noData)
{
    GDALAllRegister();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr ds(drv->Create(path.c_str(), width, height, 1, GDT_Float32, nullptr));
    if (!ds) throw std::runtime_error("cannot create " + path);
    ds->SetGeoTransform(const_cast<double*>(gt));
    OGRSpatialReference srs;
    srs.importFromEPSG(epsg);
    ds->SetSpatialRef(&srs);
    GDALRasterBand* b = ds->GetRasterBand(1);
    if (noData) b->SetNoDataValue(*noData);
    if (b->RasterIO(GF_Write, 0, 0, width, height, const_cast<float*>(values.data()), width, height, GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("cannot write " + path);
}

std::string writeTileMosaic(const std::string& dir, const std::function<float(int, int, int, int)>& value)
{
    std::vector<std::string> tiles;
    const double step = 1.0 / 1200;
    for (int ty = 0; ty < 4; ++ty)
        for (int tx = 0; tx < 4; ++tx) {
            const double gt[6] = {tx * 0.5, step, 0, 2.0 - ty * 0.5, 0, -step};
            std::vector<float> v(600 * 600);
            for (int r = 0; r < 600; ++r)
                for (int c = 0; c < 600; ++c) v[r * 600 + c] = value(ty, tx, r, c);
            tiles.push_back(dir + "/tile_" + std::to_string(ty) + "_" + std::to_string(tx) + ".tif");
            writeRaster(tiles.back(), 600, 600, gt, 4326, v);
        }
    std::vector<const char*> names;
    for (auto& t : tiles) names.push_back(t.c_str());
    const std::string vrt = dir + "/mosaic.vrt";
    int err = 0;
    GDALDatasetH ds = GDALBuildVRT(vrt.c_str(), static_cast<int>(names.size()), nullptr, names.data(), nullptr, &err);
    if (!ds) throw std::runtime_error("cannot build " + vrt);
    GDALClose(ds);
    return vrt;
}

std::string tempDir(const std::string& name)
{
    const auto p = std::filesystem::path(SARSNAP_TEST_TMP) / name;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p.string();
}

} // namespace sarsnap::test
