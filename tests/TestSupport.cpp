#include "TestSupport.h"

#include <QDir>
#include <QFileInfo>

#include <gdal_priv.h>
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

std::string tempDir(const std::string& name)
{
    const auto p = std::filesystem::path(SARSNAP_TEST_TMP) / name;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p.string();
}

} // namespace sarsnap::test
