#include "scene/DefaultScene.h"

#include "base/Error.h"
#include "base/Geo.h"
#include "base/JsonUtil.h"
#include "base/Random.h"
#include "base/Units.h"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <vector>

namespace sarsnap::core {

namespace fs = std::filesystem;

namespace {

// ---- the recipe (units: km in a local east/north frame from the south-west corner) ----
constexpr double kLat0 = 46.6, kLon0 = -40.6; // south-west corner, open Atlantic (no real land)
constexpr double kSpanLatDeg = 1.4, kSpanLonDeg = 2.0;
constexpr int kPostsPerDeg = 1200; // 3 arc-second posts, as DTED level 1
constexpr double kKmPerDegLat = 111.2;
const double kKmPerDegLon = 111.32 * std::cos((kLat0 + kSpanLatDeg / 2) * kDegToRad);

double kmX(double lon) { return (lon - kLon0) * kKmPerDegLon; }
double kmY(double lat) { return (lat - kLat0) * kKmPerDegLat; }
LatLon toLatLon(double x, double y) { return {kLat0 + y / kKmPerDegLat, kLon0 + x / kKmPerDegLon}; }

/// The shared splitmix64 (base/Random.h) with the ranges the generator draws.
struct Rng : SplitMix64 {
    using SplitMix64::SplitMix64;
    double uniform(double a, double b) { return a + (b - a) * SplitMix64::uniform(); }
    int integer(int a, int b) { return a + static_cast<int>(next() % static_cast<std::uint64_t>(b - a + 1)); }
};

double hash2(int ix, int iy, int seed)
{
    std::uint64_t h = static_cast<std::uint64_t>(ix) * 0x8da6b343ull ^ static_cast<std::uint64_t>(iy) * 0xd8163841ull ^
                      static_cast<std::uint64_t>(seed) * 0xcb1ab31full;
    Rng r{h};
    return r.uniform(-1.0, 1.0);
}

/// Smooth value noise in [-1, 1] with unit feature size.
double valueNoise(double x, double y, int seed)
{
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    const double fx = x - ix, fy = y - iy;
    const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
    const double a = hash2(ix, iy, seed), b = hash2(ix + 1, iy, seed);
    const double c = hash2(ix, iy + 1, seed), d = hash2(ix + 1, iy + 1, seed);
    return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

double fbm(double x, double y, int octaves, int seed)
{
    double sum = 0, amp = 0.5, f = 1;
    for (int o = 0; o < octaves; ++o) {
        sum += amp * valueNoise(x * f, y * f, seed + o);
        f *= 2.03;
        amp *= 0.5;
    }
    return sum;
}

double smoothstep(double a, double b, double v)
{
    const double t = std::clamp((v - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

double coastX(double y) { return 45.0 + 4.0 * std::sin(y / 9.0) + 2.0 * std::sin(y / 3.1); }

// The river: from the mountains (east) to the sea, km.
const std::vector<std::pair<double, double>>& riverPath()
{
    static const std::vector<std::pair<double, double>> path = [] {
        std::vector<std::pair<double, double>> p;
        for (int i = 0; i <= 60; ++i) {
            const double t = i / 60.0;
            const double x = 105.0 - t * (105.0 - coastX(52.0) + 1.5);
            const double y = 82.0 - 30.0 * t + 3.0 * std::sin(t * 9.0);
            p.emplace_back(x, y);
        }
        return p;
    }();
    return path;
}

constexpr double kLakeX = 68.0, kLakeY = 100.0, kLakeRx = 3.0, kLakeRy = 1.8; // km
constexpr double kTownX0 = 1.2, kTownY = 49.4; // town starts 1.2 km inland of the coast, south of the river mouth

double distToRiver(double x, double y, double* along = nullptr)
{
    const auto& p = riverPath();
    double best = 1e9, bestT = 0, acc = 0, total = 0;
    for (std::size_t i = 1; i < p.size(); ++i) total += std::hypot(p[i].first - p[i - 1].first, p[i].second - p[i - 1].second);
    for (std::size_t i = 1; i < p.size(); ++i) {
        const double ax = p[i - 1].first, ay = p[i - 1].second, bx = p[i].first, by = p[i].second;
        const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
        const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0);
        const double d = std::hypot(x - ax - t * dx, y - ay - t * dy);
        const double len = std::sqrt(len2);
        if (d < best) {
            best = d;
            bestT = (acc + t * len) / total;
        }
        acc += len;
    }
    if (along) *along = bestT;
    return best;
}

double lakeLevelM()
{
    static const double level = 118.0;
    return level;
}

/// Terrain elevation in metres at local (x, y) km.
double terrainM(double x, double y)
{
    const double d = x - coastX(y); // km inland
    if (d < 0) return 0.0;          // the open sea is stored as 0 m, as DTED and SRTM do
    double h = 1.0 + 6.0 * d + 40.0 * smoothstep(0, 6, d) * (0.5 + fbm(x / 3.0, y / 3.0, 4, 11));
    // Mountains: sharp north-south ridges, rising from 22 km inland; their spacing and crest
    // heights wander so that no two ridges look alike.
    const double m = 1700.0 * smoothstep(22.0, 48.0, d);
    if (m > 0) {
        const double warp = 2.2 * fbm(x / 14.0, y / 14.0, 3, 3) + 1.2 * std::sin(y / 7.0);
        const double phase = 2 * kPi * (x / 5.5) + warp * 2.0;
        const double ridge = 1.0 - std::abs(std::sin(phase));
        const double crest = 0.55 + 0.45 * fbm(x / 9.0 + 40, y / 9.0, 3, 5);
        h += m * (0.65 * crest * std::pow(ridge, 1.8) + 0.35 * (0.5 + 0.5 * fbm(x / 3.0, y / 3.0, 5, 7)));
    }
    // A steep hill beside the town, so the default patch holds terrain shadow of its own.
    const double hx = coastX(kTownY) + kTownX0 + 2.3, hy = kTownY + 1.2;
    h += 220.0 * std::exp(-((x - hx) * (x - hx) + (y - hy) * (y - hy)) / (2 * 0.35 * 0.35));
    // The river valley: carved down to a bed that falls from 300 m to sea level.
    double t = 0;
    const double dr = distToRiver(x, y, &t);
    if (dr < 4.0) {
        const double bed = 2.0 + 300.0 * std::pow(1.0 - t, 1.5);
        h = std::min(h, bed + 180.0 * std::pow(dr, 1.5));
    }
    // The lake: a flat surface in a basin with a rim.
    const double e = std::hypot((x - kLakeX) / kLakeRx, (y - kLakeY) / kLakeRy);
    if (e < 1.0) h = lakeLevelM();
    else if (e < 1.6) h = std::max(h, lakeLevelM() + 2.0 + 30.0 * (e - 1.0));
    return std::max(h, d > 0.05 ? 0.5 : 0.0);
}

// ---- writing ----

void check(bool ok, const std::string& path, const std::string& what)
{
    if (!ok) throw InputError(describe(path, "", what + ": " + CPLGetLastErrorMsg()));
}

/// OGR calls return an error code that must not pass silently.
void mustOk(OGRErr err, const std::string& what)
{
    if (err != OGRERR_NONE) throw InputError("default scene: " + what + " failed: " + CPLGetLastErrorMsg());
}

void writeDem(const std::string& path)
{
    const int W = static_cast<int>(kSpanLonDeg * kPostsPerDeg) + 1;
    const int H = static_cast<int>(kSpanLatDeg * kPostsPerDeg) + 1;
    std::vector<float> v(static_cast<std::size_t>(W) * H);
    const double step = 1.0 / kPostsPerDeg;
    for (int r = 0; r < H; ++r) {
        const double lat = kLat0 + kSpanLatDeg - r * step;
        for (int c = 0; c < W; ++c) v[static_cast<std::size_t>(r) * W + c] = static_cast<float>(terrainM(kmX(kLon0 + c * step), kmY(lat)));
    }
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    char** opts = nullptr;
    opts = CSLSetNameValue(opts, "COMPRESS", "DEFLATE");
    opts = CSLSetNameValue(opts, "PREDICTOR", "3");
    opts = CSLSetNameValue(opts, "TILED", "YES");
    GDALDatasetUniquePtr ds(drv->Create(path.c_str(), W, H, 1, GDT_Float32, opts));
    CSLDestroy(opts);
    check(ds != nullptr, path, "cannot create the DEM");
    // Posts at integer multiples of 3": the pixel-is-area geotransform puts them at pixel centres.
    double gt[6] = {kLon0 - step / 2, step, 0, kLat0 + kSpanLatDeg + step / 2, 0, -step};
    ds->SetGeoTransform(gt);
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    ds->SetSpatialRef(&srs);
    GDALRasterBand* b = ds->GetRasterBand(1);
    b->SetUnitType("m");
    check(b->RasterIO(GF_Write, 0, 0, W, H, v.data(), W, H, GDT_Float32, 0, 0) == CE_None, path, "cannot write the DEM");
}

struct GpkgWriter {
    GDALDatasetUniquePtr ds;
    OGRSpatialReference srs;
    std::string path;
    explicit GpkgWriter(const std::string& p) : path(p)
    {
        GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GPKG");
        ds.reset(drv->Create(p.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
        check(ds != nullptr, p, "cannot create the GeoPackage");
        srs.importFromEPSG(4326);
        srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    }
    OGRLayer* layer(const char* name, OGRwkbGeometryType type, const std::vector<std::pair<const char*, OGRFieldType>>& fields)
    {
        OGRLayer* l = ds->CreateLayer(name, &srs, type, nullptr);
        check(l != nullptr, path, std::string("cannot create layer ") + name);
        for (const auto& [n, t] : fields) {
            OGRFieldDefn fd(n, t);
            mustOk(l->CreateField(&fd), "CreateField");
        }
        mustOk(l->StartTransaction(), "StartTransaction");
        return l;
    }
};

OGRLinearRing ringOf(const std::vector<std::pair<double, double>>& km)
{
    OGRLinearRing ring;
    for (const auto& [x, y] : km) {
        const LatLon p = toLatLon(x, y);
        ring.addPoint(p.lonDeg, p.latDeg);
    }
    ring.closeRings();
    return ring;
}

void addPolygon(OGRLayer* l, const std::vector<std::pair<double, double>>& km,
                const std::vector<std::pair<const char*, std::string>>& attrs)
{
    OGRFeature f(l->GetLayerDefn());
    for (const auto& [k, v] : attrs)
        if (!v.empty()) f.SetField(k, v.c_str());
    OGRPolygon poly;
    OGRLinearRing ring = ringOf(km);
    poly.addRing(&ring);
    f.SetGeometry(&poly);
    mustOk(l->CreateFeature(&f), "CreateFeature");
}

void addLine(OGRLayer* l, const std::vector<std::pair<double, double>>& km, const char* key, const char* value, const char* name = "")
{
    OGRFeature f(l->GetLayerDefn());
    f.SetField(key, value);
    if (*name) f.SetField("name", name);
    OGRLineString ls;
    for (const auto& [x, y] : km) {
        const LatLon p = toLatLon(x, y);
        ls.addPoint(p.lonDeg, p.latDeg);
    }
    f.SetGeometry(&ls);
    mustOk(l->CreateFeature(&f), "CreateFeature");
}

std::vector<std::pair<double, double>> rect(double x0, double y0, double w, double h, double angle = 0)
{
    const double c = std::cos(angle), s = std::sin(angle), cx = x0 + w / 2, cy = y0 + h / 2;
    std::vector<std::pair<double, double>> r;
    for (auto [dx, dy] : {std::pair{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}})
        r.emplace_back(cx + c * dx - s * dy, cy + s * dx + c * dy);
    return r;
}

std::vector<std::pair<double, double>> blob(double cx, double cy, double r, int seed)
{
    std::vector<std::pair<double, double>> p;
    for (int i = 0; i < 24; ++i) {
        const double a = 2 * kPi * i / 24;
        const double rr = r * (1.0 + 0.3 * valueNoise(std::cos(a) * 2 + seed, std::sin(a) * 2, seed));
        p.emplace_back(cx + rr * std::cos(a), cy + rr * std::sin(a));
    }
    return p;
}

void writeFeatures(const std::string& path, LatLon& patchCentre)
{
    GpkgWriter w(path);
    Rng rng{20261212};

    // Water: the lake.
    OGRLayer* water = w.layer("water", wkbPolygon, {{"natural", OFTString}, {"name", OFTString}});
    {
        std::vector<std::pair<double, double>> lake;
        for (int i = 0; i < 48; ++i) {
            const double a = 2 * kPi * i / 48;
            lake.emplace_back(kLakeX + kLakeRx * 0.99 * std::cos(a), kLakeY + kLakeRy * 0.99 * std::sin(a));
        }
        addPolygon(water, lake, {{"natural", "water"}, {"name", "Lake Snapshot"}});
    }
    mustOk(water->CommitTransaction(), "CommitTransaction");

    OGRLayer* ways = w.layer("waterways", wkbLineString, {{"waterway", OFTString}, {"name", OFTString}});
    addLine(ways, riverPath(), "waterway", "river", "Radar River");
    mustOk(ways->CommitTransaction(), "CommitTransaction");

    // The town: a street grid on the plain north of the river mouth, buildings in its blocks.
    const double tx0 = coastX(kTownY) + kTownX0, ty0 = kTownY;
    constexpr int kBlocksX = 12, kBlocksY = 10;
    constexpr double kBlock = 0.16; // km between street centre lines
    // The default patch: the town's north side, the coast (sea on the radar side, for far-shore
    // enhancement), the river mouth and the hill east of the town, all in one 2.6 nmi view.
    patchCentre = toLatLon(coastX(50.6) + 2.0, 50.6);
    OGRLayer* roads = w.layer("roads", wkbLineString, {{"highway", OFTString}, {"name", OFTString}});
    for (int i = 0; i <= kBlocksX; ++i)
        addLine(roads, {{tx0 + i * kBlock, ty0}, {tx0 + i * kBlock, ty0 + kBlocksY * kBlock}}, "highway",
                i == kBlocksX / 2 ? "primary" : "residential");
    for (int j = 0; j <= kBlocksY; ++j)
        addLine(roads, {{tx0, ty0 + j * kBlock}, {tx0 + kBlocksX * kBlock, ty0 + j * kBlock}}, "highway",
                j == kBlocksY / 2 ? "primary" : "residential");
    // The main road inland to the mountains, and the coast road.
    {
        std::vector<std::pair<double, double>> inland;
        for (int i = 0; i <= 40; ++i) {
            const double x = tx0 + kBlocksX * kBlock + i * 1.5;
            inland.emplace_back(x, ty0 + kBlocksY * kBlock / 2 + 6.0 * std::sin(i / 8.0) + i * 0.6);
        }
        addLine(roads, inland, "highway", "primary", "Mountain Road");
        std::vector<std::pair<double, double>> coast;
        for (int i = 0; i <= 80; ++i) {
            const double y = 10.0 + i * 1.6;
            coast.emplace_back(coastX(y) + 0.6, y);
        }
        addLine(roads, coast, "highway", "secondary", "Coast Road");
    }
    mustOk(roads->CommitTransaction(), "CommitTransaction");

    OGRLayer* bld = w.layer("buildings", wkbPolygon, {{"building", OFTString}, {"height", OFTString}, {"building:levels", OFTString}});
    static const char* kClasses[] = {"house", "apartments", "commercial", "industrial", "residential"};
    for (int i = 0; i < kBlocksX; ++i)
        for (int j = 0; j < kBlocksY; ++j) {
            const double bx = tx0 + i * kBlock + 0.012, by = ty0 + j * kBlock + 0.012;
            const double inner = kBlock - 0.024; // 12 m street half-width
            const bool centre = std::abs(i - kBlocksX / 2) <= 1 && std::abs(j - kBlocksY / 2) <= 1;
            const int n = centre ? 2 : 3;
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    if (rng.uniform(0, 1) < 0.15) continue; // a gap: yard or car park
                    const double cell = inner / n;
                    const double bw = cell * rng.uniform(0.55, 0.85), bh = cell * rng.uniform(0.55, 0.85);
                    const double x = bx + a * cell + (cell - bw) / 2, y = by + b * cell + (cell - bh) / 2;
                    std::string cls = kClasses[rng.integer(0, 4)], height, levels;
                    const int rule = rng.integer(0, 3);
                    if (centre) {
                        cls = "commercial";
                        height = std::to_string(rng.integer(25, 60)); // downtown towers, explicit height
                    } else if (rule == 0) {
                        height = std::to_string(rng.integer(6, 30));
                    } else if (rule == 1) {
                        levels = std::to_string(rng.integer(1, 8));
                    } // else: no height, no levels: the per-class default applies
                    addPolygon(bld, rect(x, y, bw, bh), {{"building", cls}, {"height", height}, {"building:levels", levels}});
                }
        }
    // A church with a tall spire by the main square, and a harbour warehouse row.
    addPolygon(bld, rect(tx0 + kBlocksX * kBlock / 2 + 0.03, ty0 - 0.08, 0.03, 0.05), {{"building", "church"}, {"height", "45"}});
    for (int k = 0; k < 6; ++k) addPolygon(bld, rect(tx0 - 0.9, ty0 + 0.2 + k * 0.12, 0.05, 0.09), {{"building", "warehouse"}});
    mustOk(bld->CommitTransaction(), "CommitTransaction");

    // Land use: fields on the plain around the town, forest on the mountain flanks.
    OGRLayer* lu = w.layer("landuse", wkbPolygon, {{"landuse", OFTString}});
    for (int i = 0; i < 14; ++i)
        for (int j = 0; j < 10; ++j) {
            const double x = tx0 + 2.6 + i * 0.9, y = ty0 - 4.5 + j * 0.9;
            if (distToRiver(x + 0.4, y + 0.4) < 0.8) continue;
            if (rng.uniform(0, 1) < 0.2) continue;
            addPolygon(lu, rect(x, y, rng.uniform(0.5, 0.8), rng.uniform(0.5, 0.8), rng.uniform(-0.2, 0.2)),
                       {{"landuse", rng.uniform(0, 1) < 0.2 ? "meadow" : "farmland"}});
        }
    for (int k = 0; k < 40; ++k) {
        const double y = 15.0 + k * 3.1, x = coastX(y) + rng.uniform(18.0, 60.0);
        addPolygon(lu, blob(x, y, rng.uniform(1.0, 3.0), k + 1), {{"landuse", "forest"}});
    }
    mustOk(lu->CommitTransaction(), "CommitTransaction");
}

void writeManifest(const std::string& path, LatLon townCentre)
{
    // The default request: the patch on the town, the ownship over the sea to the south-west,
    // broadside (heading 330 with the town at a bearing of 60 degrees).
    const LatLon own = pointAtRangeBearingTo(townCentre, nmiToM(15.0), 60.0);
    Json m = {
        {"name", "sarsnap default scene (generated)"},
        {"comment", "Generated by sarsnap (DefaultScene.cpp, recipe version " + std::to_string(kDefaultSceneVersion) +
                        "): coast, town, river, lake, fields, forest and ridges. Sea by the sea rule on the bare DEM."},
        {"dems", Json::array({{{"path", "terrain.tif"}}})},
        {"features", Json::array({{{"path", "features.gpkg"}, {"mapping", "osm"}}})},
        {"terrain", {{"fallbackElevationM", 0.0}, {"seaRule", true}}},
        {"defaults",
         {{"patch", {{"lat", townCentre.latDeg}, {"lon", townCentre.lonDeg}, {"scaleNmi", 2.6}, {"grid", 512}}},
          {"ownship", {{"lat", own.latDeg}, {"lon", own.lonDeg}, {"altFt", 15000.0}, {"headingDeg", 330.0}}}}},
    };
    std::ofstream out(path);
    out << m.dump(2) << "\n";
    if (!out) throw InputError(describe(path, "", "cannot write the manifest"));
}

} // namespace

std::string writeDefaultScene(const std::string& folder)
{
    GDALAllRegister();
    fs::create_directories(folder);
    // GeoPackage stamps the current time into every file: fix it for reproducible bytes.
    CPLSetThreadLocalConfigOption("OGR_CURRENT_DATE", "2026-01-01T00:00:00.000Z");
    const std::string dem = (fs::path(folder) / "terrain.tif").string();
    const std::string gpkg = (fs::path(folder) / "features.gpkg").string();
    const std::string manifest = (fs::path(folder) / "scene.json").string();
    fs::remove(gpkg); // GPKG Create refuses an existing file
    writeDem(dem);
    LatLon town;
    writeFeatures(gpkg, town);
    CPLSetThreadLocalConfigOption("OGR_CURRENT_DATE", nullptr);
    writeManifest(manifest, town);
    return manifest;
}

std::string cacheFolder()
{
    if (const char* d = std::getenv("SARSNAP_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "sarsnap").string();
    if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "sarsnap").string();
    return (fs::temp_directory_path() / "sarsnap-cache").string();
}

std::string defaultSceneManifest()
{
    const fs::path dir = fs::path(cacheFolder()) / ("default-scene-v" + std::to_string(kDefaultSceneVersion));
    const fs::path manifest = dir / "scene.json";
    if (fs::exists(manifest)) return manifest.string();
    // Generate into a private folder and rename it into place, so a concurrent process (tests
    // run in parallel) never sees a half-written scene.
    const fs::path tmp = dir.string() + ".tmp-" + std::to_string(::getpid());
    fs::remove_all(tmp);
    writeDefaultScene(tmp.string());
    std::error_code ec;
    fs::create_directories(dir.parent_path());
    fs::rename(tmp, dir, ec);
    if (ec) fs::remove_all(tmp); // another process won the race; its scene is identical
    if (!fs::exists(manifest)) throw InputError(describe(manifest.string(), "", "could not create the default scene"));
    return manifest.string();
}

} // namespace sarsnap::core
