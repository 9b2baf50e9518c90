// sarsnap-cli scene info SOURCE: what a scene, DEM or feature file holds.
#include "Commands.h"

#include "base/Error.h"
#include "CliArgs.h"
#include "scene/DefaultScene.h"
#include "scene/FeatureSource.h"
#include "scene/Scene.h"

#include <gdal_priv.h>

#include <cstdio>
#include <iostream>
#include <map>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp = "usage: sarsnap-cli scene info SOURCE\n"
                    "  SOURCE is a scene manifest (.json), 'default' (the embedded default scene), a DEM raster\n"
                    "  (DTED, SRTM .hgt or .hgt.zip, GeoTIFF, VRT) or a feature source (GeoPackage, Shapefile,\n"
                    "  GeoJSON, OSM .osm/.osm.gz/.pbf, SQLite).\n"
                    "  Prints CRS, extent, size, resolution, elevation range, void count and feature counts by material.\n";

void printDem(const Dem& dem)
{
    const auto b = dem.boundsWgs84();
    const auto& gt = dem.geoTransform();
    const DemScan scan = scanDem(dem.path());
    std::printf("DEM %s\n", dem.path().c_str());
    std::printf("  driver        %s\n", dem.driver().c_str());
    std::printf("  CRS           %s\n", dem.crsName().c_str());
    std::printf("  size          %d x %d posts\n", dem.width(), dem.height());
    std::printf("  resolution    %.9g x %.9g %s (about %.1f m)\n", gt[1], -gt[5], dem.geographic() ? "deg" : "CRS units",
                dem.postSpacingM());
    if (dem.geographic()) std::printf("  resolution    %.3f x %.3f arc-seconds\n", gt[1] * 3600, -gt[5] * 3600);
    std::printf("  extent WGS84  lon %.6f .. %.6f, lat %.6f .. %.6f\n", b[0], b[2], b[1], b[3]);
    std::printf("  elevation     %.1f .. %.1f m\n", scan.minM, scan.maxM);
    std::printf("  voids         %lld posts (%.3f %%)\n", static_cast<long long>(scan.voidPosts),
                100.0 * scan.voidPosts / std::max<std::int64_t>(1, scan.voidPosts + scan.validPosts));
}

void printFeatures(const Scene& scene)
{
    std::map<std::string, std::pair<long, long>> byMaterial; // material -> (features, with height)
    std::map<std::string, long> byCode;
    long sarOnly = 0;
    for (const Feature& f : scene.features()) {
        auto& m = byMaterial[scene.materials().material(f.material).name];
        ++m.first;
        if (f.heightM > 0) ++m.second;
        ++byCode[f.code];
        if (f.sarOnly) ++sarOnly;
    }
    for (const auto& r : scene.featureReports())
        std::printf("features %s: %lld read, %lld SAR features, %lld unmapped, %lld heights from a default rule\n", r.path.c_str(),
                    static_cast<long long>(r.read), static_cast<long long>(r.mapped), static_cast<long long>(r.unmapped),
                    static_cast<long long>(r.heightFromDefault));
    std::printf("features by material (%zu total, %ld SAR-only):\n", scene.features().size(), sarOnly);
    for (const auto& [name, n] : byMaterial) std::printf("  %-18s %7ld  (%ld with SAR height)\n", name.c_str(), n.first, n.second);
    std::printf("features by code:\n");
    for (const auto& [code, n] : byCode) std::printf("  %-18s %7ld\n", code.c_str(), n);
    for (const auto& lc : scene.landCovers()) {
        std::printf("land cover %s: %d x %d cells\n", lc->path().c_str(), lc->width(), lc->height());
        for (const auto& [code, n] : lc->codeCounts()) std::printf("  class %-5d %9lld cells\n", code, static_cast<long long>(n));
    }
}

bool opensAsRaster(const std::string& path)
{
    GDALAllRegister();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    GDALDatasetUniquePtr ds(GDALDataset::Open(gdalPathFor(path).c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    CPLPopErrorHandler();
    return ds && ds->GetRasterCount() > 0;
}

bool endsWith(const std::string& s, const std::string& e)
{
    return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

} // namespace

int sceneCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {}, {"help"});
    if (args.flag("help") || args.positional().empty()) {
        std::cout << kHelp;
        return args.flag("help") ? 0 : 2;
    }
    if (args.positional()[0] != "info") throw InputError("unknown scene command '" + args.positional()[0] + "' (try: scene info SOURCE)");
    if (args.positional().size() != 2) throw InputError("scene info takes exactly one SOURCE");
    const std::string src = args.positional()[1];

    if (src == "default" || endsWith(src, ".json")) {
        const auto scene = Scene::loadManifest(src == "default" ? defaultSceneManifest() : src);
        std::printf("scene '%s' (%s)\n", scene->name().c_str(), scene->sourcePath().c_str());
        for (const auto& dem : scene->dems()) printDem(*dem);
        printFeatures(*scene);
        const auto& d = scene->defaults();
        std::printf("default patch  %.6f, %.6f  scale %.2f nmi  grid %d\n", d.patchCenter.latDeg, d.patchCenter.lonDeg, d.scaleNmi, d.grid);
        std::printf("default ownship %.6f, %.6f  %.0f ft  heading %.1f\n", d.ownship.position.latDeg, d.ownship.position.lonDeg,
                    d.ownship.altFt, d.ownship.headingDeg);
        for (const auto& note : scene->notes()) std::printf("note: %s\n", note.c_str());
        return 0;
    }
    if (opensAsRaster(src)) {
        const auto dem = Dem::open(gdalPathFor(src));
        printDem(*dem);
        return 0;
    }
    // A feature source on its own: map it with the guessed mapping.
    const MaterialTable materials = MaterialTable::loadDefault();
    const std::string mappingName = guessMappingName(src);
    const FeatureMapping mapping = FeatureMapping::loadNamedOrFile(mappingName, materials);
    FeatureLoadReport rep;
    const auto features = loadFeatures(src, mapping, {}, false, &rep);
    std::printf("feature source %s (mapping '%s')\n", src.c_str(), mappingName.c_str());
    std::printf("  %lld read, %lld SAR features, %lld unmapped, %lld heights from a default rule\n", static_cast<long long>(rep.read),
                static_cast<long long>(rep.mapped), static_cast<long long>(rep.unmapped), static_cast<long long>(rep.heightFromDefault));
    std::map<std::string, long> byMaterial;
    for (const Feature& f : features) ++byMaterial[materials.material(f.material).name];
    for (const auto& [name, n] : byMaterial) std::printf("  %-18s %7ld\n", name.c_str(), n);
    return 0;
}

} // namespace sarsnap::cli
