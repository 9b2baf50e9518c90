#include "output/SensorWriter.h"

#include "base/Error.h"
#include "output/SnapshotWriter.h"
#include "sensors/IrView.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <iomanip>

namespace sarsnap::core {

namespace {

/// A multi-band GeoTIFF on the patch grid: `bands` all CV_8U (Byte) or all CV_32F (Float32).
void writeBandsTiff(const PatchGeometry& g, const std::vector<cv::Mat>& bands, const std::string& path, const std::string& shown,
                    const std::vector<std::string>& descriptions)
{
    GDALAllRegister();
    const GDALDataType type = bands.front().type() == CV_8U ? GDT_Byte : GDT_Float32;
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    char** opts = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    if (type == GDT_Byte && bands.size() == 3) opts = CSLSetNameValue(opts, "PHOTOMETRIC", "RGB");
    GDALDatasetUniquePtr ds(drv->Create(path.c_str(), bands[0].cols, bands[0].rows, static_cast<int>(bands.size()), type, opts));
    CSLDestroy(opts);
    if (!ds) throw InputError(describe(shown, "", std::string("cannot create: ") + CPLGetLastErrorMsg()));
    auto gt = patchGeoTransform(g);
    ds->SetGeoTransform(gt.data());
    OGRSpatialReference srs;
    srs.importFromProj4(patchCrsProj4(g).c_str());
    ds->SetSpatialRef(&srs);
    for (std::size_t b = 0; b < bands.size(); ++b) {
        cv::Mat m = bands[b].isContinuous() ? bands[b] : bands[b].clone();
        GDALRasterBand* band = ds->GetRasterBand(static_cast<int>(b) + 1);
        if (b < descriptions.size()) band->SetDescription(descriptions[b].c_str());
        if (band->RasterIO(GF_Write, 0, 0, m.cols, m.rows, m.data, m.cols, m.rows, type, 0, 0) != CE_None)
            throw InputError(describe(shown, "", std::string("cannot write: ") + CPLGetLastErrorMsg()));
    }
    CPLErrorReset();
    ds.reset();
    if (CPLGetLastErrorType() == CE_Failure) throw InputError(describe(shown, "", std::string("cannot write: ") + CPLGetLastErrorMsg()));
}

void writePng(const cv::Mat& m, const std::string& temp, const std::string& shown)
{
    bool ok = false;
    try {
        ok = cv::imwrite(temp, m);
    } catch (const cv::Exception&) {
        ok = false;
    }
    if (!ok) throw InputError(describe(shown, "", "cannot write the PNG (does the folder exist? is the disk full?)"));
}

} // namespace

std::vector<std::string> sensorOutputPaths(const std::string& prefix, const SensorSet& s)
{
    std::vector<std::string> p;
    if (s.visual) {
        p.push_back(prefix + "_visual.png");
        p.push_back(prefix + "_visual.tif");
    }
    if (s.ir) {
        p.push_back(prefix + "_ir.tif");
        p.push_back(prefix + "_ir.png");
    }
    if (s.visual || s.ir) p.push_back(prefix + "_sensors.json");
    return p;
}

nlohmann::json sensorSummary(const SensorViews& v)
{
    nlohmann::json timings = nlohmann::json::array();
    for (const auto& t : v.timings) timings.push_back({{"stage", t.stage}, {"ms", t.ms}, {"cached", t.cached}, {"note", t.note}});
    const Environment& e = v.environment;
    nlohmann::json j = {
        {"sensors", sensorsText(v.sensors)},
        {"environment",
         {{"time", e.time},
          {"airTempC", e.airTempC},
          {"airSwingK", e.airSwingK},
          {"humidityPct", e.humidityPct},
          {"windMs", e.windMs},
          {"cloud", e.cloud},
          {"band", bandName(e.band)}}},
        {"timeUtc", formatIsoUtc(v.sun.time)},
        {"sun",
         {{"azimuthDeg", v.sun.position.azimuthDeg},
          {"elevationDeg", v.sun.position.elevationDeg},
          {"declinationDeg", v.sun.position.declinationDeg},
          {"equationOfTimeMin", v.sun.position.equationOfTimeMin},
          {"directNormalWm2", v.sun.irradiance.directNormalWm2},
          {"diffuseHorizontalWm2", v.sun.irradiance.diffuseHorizontalWm2}}},
        {"airK", v.sun.airK},
        {"skyEmissivity", v.sun.skyEmissivity},
        {"sunlitFraction", v.sunLit.empty() ? 0.0 : cv::countNonZero(v.sunLit) / static_cast<double>(v.sunLit.total())},
        {"crs", patchCrsProj4(*v.geometry)},
        {"timingsMs", timings},
        {"totalMs", v.totalMs},
    };
    if (!v.surfaceK.empty()) {
        double lo = 0, hi = 0;
        cv::minMaxLoc(v.surfaceK, &lo, &hi);
        j["ir"] = {{"surfaceKMin", lo},
                   {"surfaceKMax", hi},
                   {"tableColumns", v.tableColumns},
                   {"tableMaxResidualWm2", v.tableMaxResidualWm2},
                   {"tableBuildMs", v.tableBuildMs}};
    }
    return j;
}

void addSensorFiles(const SensorViews& v, const std::string& prefix, AtomicFiles& files)
{
    const PatchGeometry& g = *v.geometry;
    if (!v.visual.empty()) {
        writePng(v.visual, files.add(prefix + "_visual.png"), prefix + "_visual.png");
        std::vector<cv::Mat> bgr;
        cv::split(v.visual, bgr);
        writeBandsTiff(g, {bgr[2], bgr[1], bgr[0]}, files.add(prefix + "_visual.tif"), prefix + "_visual.tif", {"red", "green", "blue"});
    }
    if (!v.surfaceK.empty()) {
        writeBandsTiff(g, {v.surfaceK, v.radiance}, files.add(prefix + "_ir.tif"), prefix + "_ir.tif",
                       {"surface temperature (K)", std::string("band radiance ") + bandName(v.environment.band) + " (W m-2 sr-1)"});
        double level = 0, gain = 1;
        autoLevelGain(v.radiance, level, gain);
        writePng(irDisplay(v.radiance, IrPalette::WhiteHot, level, gain), files.add(prefix + "_ir.png"), prefix + "_ir.png");
    }
    if (!v.visual.empty() || !v.surfaceK.empty()) {
        const std::string json = prefix + "_sensors.json";
        std::ofstream out(files.add(json));
        out << std::setprecision(12) << sensorSummary(v).dump(2) << "\n";
        out.flush();
        if (!out) throw InputError(describe(json, "", "cannot write (is the disk full?)"));
    }
}

} // namespace sarsnap::core
