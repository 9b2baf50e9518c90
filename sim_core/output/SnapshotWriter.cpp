#include "output/SnapshotWriter.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "study/EffectPreset.h"
#include "base/Units.h"
#include "base/AtomicFiles.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace sarsnap::core {

std::string patchCrsProj4(const PatchGeometry& g)
{
    std::ostringstream s;
    s << std::setprecision(15) << "+proj=aeqd +lat_0=" << g.request().center.latDeg << " +lon_0=" << g.request().center.lonDeg
      << " +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs";
    return s.str();
}

std::array<double, 6> patchGeoTransform(const PatchGeometry& g)
{
    // e = x ux_e + y uy_e, n = x ux_n + y uy_n with x = (col - N/2) p, y = (N/2 - row) p.
    const auto [uxE, uxN, uyE, uyN] = g.axes();
    const double p = g.pixelSizeM(), h = g.grid() / 2.0;
    return {-h * p * uxE + h * p * uyE, p * uxE, -p * uyE, -h * p * uxN + h * p * uyN, p * uxN, -p * uyN};
}

void writeLayerTiff(const PatchGeometry& g, const cv::Mat& layer, const std::string& path, const std::string& shownPath)
{
    const std::string& name = shownPath.empty() ? path : shownPath; // what errors call the file
    GDALAllRegister();
    cv::Mat m = layer;
    GDALDataType type = GDT_Float32;
    if (layer.type() == CV_8U) type = GDT_Byte;
    else if (layer.type() != CV_32F) layer.convertTo(m, CV_32F);
    if (!m.isContinuous()) m = m.clone();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    char** opts = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    GDALDatasetUniquePtr ds(drv->Create(path.c_str(), m.cols, m.rows, 1, type, opts));
    CSLDestroy(opts);
    if (!ds) throw InputError(describe(name, "", std::string("cannot create: ") + CPLGetLastErrorMsg()));
    auto gt = patchGeoTransform(g);
    ds->SetGeoTransform(gt.data());
    OGRSpatialReference srs;
    srs.importFromProj4(patchCrsProj4(g).c_str());
    ds->SetSpatialRef(&srs);
    if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, m.cols, m.rows, m.data, m.cols, m.rows, type, 0, 0) != CE_None)
        throw InputError(describe(name, "", std::string("cannot write: ") + CPLGetLastErrorMsg()));
    // Closing writes the rest (a full disk shows here): GDAL 3.6 reports it as the last error.
    CPLErrorReset();
    ds.reset();
    if (CPLGetLastErrorType() == CE_Failure) throw InputError(describe(name, "", std::string("cannot write: ") + CPLGetLastErrorMsg()));
}

Json snapshotSummary(const Snapshot& s)
{
    const PatchGeometry& g = *s.geometry;
    Json timings = Json::array();
    Json skipped = Json::array();
    for (const auto& t : s.timings) {
        timings.push_back({{"stage", t.stage}, {"ms", t.ms}, {"skipped", t.skipped}, {"cached", t.cached}, {"note", t.note}});
        if (t.skipped) skipped.push_back({{"stage", t.stage}, {"why", t.note}});
    }
    Json summary = {
        {"request", requestToJson(s.request)},
        {"radar",
         {{"lat", g.request().ownship.position.latDeg},
          {"lon", g.request().ownship.position.lonDeg},
          {"altM", g.radarAltM()},
          {"patchX_m", g.radarX()},
          {"patchY_m", g.radarY()}}},
        {"groundRangeM",
         {{"centre", g.centerRangeM()},
          {"nearEdge", g.groundRangeOfRowM(g.grid() - 1) + g.pixelSizeM() / 2},
          {"farEdge", g.groundRangeOfRowM(0) - g.pixelSizeM() / 2}}},
        {"bearingFromOwnshipDeg", g.bearingFromOwnshipDeg()},
        {"lineOfSightAzimuthDeg", g.losAzimuthDeg()},
        {"squintDeg", g.squintDeg()},
        {"depressionDeg", {{"min", s.depressionMinDeg}, {"max", s.depressionMaxDeg}}},
        {"pixelSizeM", g.pixelSizeM()},
        {"fallbackFraction", s.planView->fallbackFraction},
        {"interveningOffDemFraction", s.shadows->intervening.offDemFraction},
        {"blurKernel", blurName(s.blur)},
        {"noise", {{"sigma", s.sigma}, {"threshold", s.noiseThreshold}}},
        {"crs", patchCrsProj4(g)},
        {"timingsMs", timings},
        {"skippedStages", skipped},
        {"totalMs", s.totalMs},
    };
    // The effect preset the parameters came from ("" when none was applied) and the hash of the
    // effective parameters (study/EffectPreset.h): equal hashes, equal simulation parameters.
    summary["preset"] = s.request.preset;
    summary["effectiveParamsHash"] = snapshotParamsHash(s);
    // The mode and the polygon budget are in the request; the mesh the radar saw, with its error.
    summary["correlation"] = {{"mode", correlationName(s.request.correlation)}, {"polygons", s.request.polygons}};
    if (s.mesh)
        summary["correlation"]["mesh"] = {
            {"triangles", s.mesh->triangles.size()},    {"vertices", s.mesh->vertices.size()},      {"gridPosts", s.mesh->gridSize},
            {"postSpacingM", s.mesh->postSpacingM},     {"maxErrorM", s.mesh->maxErrorM},           {"rmsErrorM", s.mesh->rmsErrorM},
            {"patchMaxErrorM", s.mesh->patchMaxErrorM}, {"patchRmsErrorM", s.mesh->patchRmsErrorM}, {"buildMs", s.mesh->buildMs}};
    return summary;
}

std::vector<std::string> snapshotOutputPaths(const std::string& prefix, bool layers)
{
    std::vector<std::string> paths = {prefix + ".png", prefix + ".tif", prefix + ".json"};
    if (layers)
        for (const char* name : kLayerNames) paths.push_back(prefix + "_" + name + ".tif");
    return paths;
}

std::vector<std::string> writeSnapshot(const Snapshot& s, const std::string& prefix, bool layers)
{
    // All or nothing (base/AtomicFiles.h): temporaries first, renamed once every file is whole.
    AtomicFiles files;
    addSnapshotFiles(s, prefix, layers, files);
    return files.commit();
}

void addSnapshotFiles(const Snapshot& s, const std::string& prefix, bool layers, AtomicFiles& files)
{
    const PatchGeometry& g = *s.geometry;
    const cv::Mat shown = s.displayed();
    const std::string png = prefix + ".png";
    bool ok = false;
    try {
        ok = cv::imwrite(files.add(png), shown);
    } catch (const cv::Exception& e) {
        ok = false;
    }
    if (!ok) throw InputError(describe(png, "", "cannot write the PNG (does the folder exist? is the disk full?)"));
    writeLayerTiff(g, shown, files.add(prefix + ".tif"), prefix + ".tif");
    {
        const std::string json = prefix + ".json";
        std::ofstream out(files.add(json));
        out << std::setprecision(12) << snapshotSummary(s).dump(2) << "\n";
        out.flush();
        if (!out) throw InputError(describe(json, "", "cannot write (is the disk full?)"));
    }
    if (layers) {
        const cv::Mat list[] = {s.planView->elevation, s.planView->height, s.planView->reflectivity,
                                s.shadows->mask,       s.incidence->iDotN, s.prenoise};
        static_assert(std::size(list) == std::size(kLayerNames));
        for (std::size_t i = 0; i < std::size(list); ++i) {
            cv::Mat f;
            list[i].convertTo(f, CV_32F);
            const std::string path = prefix + "_" + kLayerNames[i] + ".tif";
            writeLayerTiff(g, f, files.add(path), path);
        }
    }
}

} // namespace sarsnap::core
