#include "FuzzTargets.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "sar/RadarModes.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotRequest.h"
#include "scene/Dem.h"
#include "scene/FeatureMapping.h"
#include "scene/FeatureSource.h"
#include "scene/MaterialTable.h"
#include "scene/Scene.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace sarsnap::fuzz {

using namespace core;

namespace {

/// Runs `body`; InputError is the only acceptable way to refuse. Anything else aborts, so both
/// libFuzzer and the replay test report it with the input that caused it.
template <typename F> void expectOnlyInputErrors(const char* target, F&& body)
{
    try {
        body();
    } catch (const InputError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz target %s: unexpected %s: %s\n", target, typeid(e).name(), e.what());
        std::abort();
    }
}

/// A folder of this process for the targets that read files by path (tables, manifests), holding
/// a small valid DEM so a manifest can reach past "file not found".
const std::string& workDir()
{
    static const std::string dir = [] {
        const char* shm = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
        const std::string d = std::string(shm) + "/sarsnap_fuzz_" + std::to_string(::getpid());
        std::filesystem::create_directories(d);
        GDALAllRegister();
        CPLSetErrorHandler(CPLQuietErrorHandler);
        GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
        GDALDatasetUniquePtr ds(drv->Create((d + "/terrain.tif").c_str(), 16, 16, 1, GDT_Float32, nullptr));
        const double gt[6] = {7.0, 0.01, 0, 44.0, 0, -0.01};
        ds->SetGeoTransform(const_cast<double*>(gt));
        OGRSpatialReference srs;
        srs.importFromEPSG(4326);
        ds->SetSpatialRef(&srs);
        std::vector<float> v(256);
        for (int i = 0; i < 256; ++i) v[i] = static_cast<float>((i % 16) * 10 - 20);
        if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 16, 16, v.data(), 16, 16, GDT_Float32, 0, 0) != CE_None) std::abort();
        // The folder's name outlives the statics (atexit handlers run after their destructors).
        static const std::string* keep = new std::string(d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(*keep, ec);
        });
        return d;
    }();
    return dir;
}

std::string writeTemp(const std::string& name, const std::uint8_t* data, std::size_t size)
{
    const std::string path = workDir() + "/" + name;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

/// Bytes as a GDAL in-memory file, removed when done.
struct MemFile {
    MemFile(const std::string& name, const std::uint8_t* data, std::size_t size) : path("/vsimem/" + name)
    {
        workDir(); // GDAL registered, quiet
        VSIFCloseL(VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(data), static_cast<vsi_l_offset>(size), FALSE));
    }
    ~MemFile() { VSIUnlink(path.c_str()); }
    std::string path;
};

const MaterialTable& materials()
{
    static const MaterialTable m = MaterialTable::loadDefault();
    return m;
}

void request(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("request", [&] {
        static const RadarModeTable modes = RadarModeTable::loadDefault();
        const Json j = parseJsonText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
        const SnapshotRequest r = requestFromJson(j, "fuzz.json");
        const auto problems = requestProblems(r, &modes);
        // A request that passes must survive its own round trip unchanged.
        if (problems.empty()) {
            const SnapshotRequest again = requestFromJson(requestToJson(r), "again.json");
            if (requestToJson(again) != requestToJson(r)) {
                std::fprintf(stderr, "request round trip changed the request\n");
                std::abort();
            }
        }
    });
}

void manifest(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("manifest", [&] {
        const auto scene = Scene::loadManifest(writeTemp("scene.json", data, size));
        (void)scene->elevation(scene->defaults().patchCenter);
    });
}

void mapping(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("mapping", [&] { (void)FeatureMapping::load(writeTemp("mapping.json", data, size), materials()); });
}

void materialTable(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("materials", [&] {
        static const std::string refl = materials().reflectivityPath();
        (void)MaterialTable::load(writeTemp("materials.json", data, size), refl);
    });
}

void reflectivityTable(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("reflectivity", [&] {
        static const std::string mats = materials().materialsPath();
        (void)MaterialTable::load(mats, writeTemp("reflectivity.json", data, size));
    });
}

void radarModes(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("radar_modes", [&] { (void)RadarModeTable::load(writeTemp("radar_modes.json", data, size)); });
}

void dem(const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors("dem", [&] {
        const MemFile f("fuzz_dem", data, size);
        const auto d = Dem::open(f.path);
        const auto b = d->boundsWgs84();
        for (double fx : {0.0, 0.3, 0.5, 1.0})
            for (double fy : {0.0, 0.7, 1.0}) {
                const ElevationSample s = d->sample({b[1] + fy * (b[3] - b[1]), b[0] + fx * (b[2] - b[0])});
                if (!std::isfinite(s.elevationM)) {
                    std::fprintf(stderr, "dem: a sample is not finite\n");
                    std::abort();
                }
            }
        (void)scanDem(f.path);
    });
}

void features(const char* target, const char* name, const std::uint8_t* data, std::size_t size)
{
    expectOnlyInputErrors(target, [&] {
        static const FeatureMapping osm = FeatureMapping::loadNamedOrFile("osm", materials());
        const MemFile f(name, data, size);
        for (const Feature& ft : loadFeatures(f.path, osm, {}, false))
            for (const auto& ring : ft.rings)
                for (const LatLon& p : ring)
                    if (!std::isfinite(p.latDeg) || !std::isfinite(p.lonDeg)) {
                        std::fprintf(stderr, "%s: a feature vertex is not finite\n", target);
                        std::abort();
                    }
    });
}

void geojson(const std::uint8_t* data, std::size_t size) { features("geojson", "fuzz.geojson", data, size); }
void osm(const std::uint8_t* data, std::size_t size) { features("osm", "fuzz.osm", data, size); }

} // namespace

const std::vector<NamedTarget>& targets()
{
    static const std::vector<NamedTarget> t = {
        {"request", request},
        {"manifest", manifest},
        {"mapping", mapping},
        {"materials", materialTable},
        {"reflectivity", reflectivityTable},
        {"radar_modes", radarModes},
        {"dem", dem},
        {"geojson", geojson},
        {"osm", osm},
    };
    return t;
}

Target targetNamed(const std::string& name)
{
    for (const auto& t : targets())
        if (name == t.name) return t.run;
    throw std::invalid_argument("no fuzz target named '" + name + "'");
}

} // namespace sarsnap::fuzz
