// sarsnap-cli validate ...: our geometry against independent tools, with the figures printed.
#include "Commands.h"

#include "CliArgs.h"
#include "CliRequest.h"
#include "Error.h"
#include "SnapshotRequest.h"
#include "Validation.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp =
    "usage: sarsnap-cli validate viewshed --dem RASTER [REQUEST] [--fidelity F] [--flat-earth]\n"
    "       sarsnap-cli validate hillshade --dem PROJECTED_RASTER --azimuth DEG --altitude DEG [--radar-range NMI]\n"
    "       sarsnap-cli validate standard [--data DIR]\n"
    "viewshed:  our unsmoothed shadow mask (no features) against GDAL's viewshed from the radar on the same\n"
    "           void-filled DEM warped to azimuthal equidistant on the observer (-cc 0.75 for 4/3 earth),\n"
    "           sampled at our pixel centres; pixels within one DEM post of a boundary in either mask excluded.\n"
    "hillshade: our collimated I.N on the DEM's own grid against gdaldem hillshade -alg Horn (grey levels).\n"
    "standard:  the cases of the test suite on ../shared/data (São Tomé, Monaco, Mt Hood) for every fidelity.\n";

void printViewshed(const char* label, const ViewshedComparison& v)
{
    std::printf("%-40s agreement %7.3f %% (%ld px, %ld excluded), all pixels %6.2f %%; lit %.1f %% vs visible %.1f %%; ours %.1f ms, viewshed %.1f ms (+%.1f ms warp)\n",
                label, 100 * v.agreement, v.counted, v.excluded, 100 * v.rawAgreement, 100 * v.litFraction, 100 * v.visibleFraction, v.oursMs,
                v.viewshedMs, v.warpMs);
}

SnapshotRequest requestFor(LatLon centre, double scaleNmi, int grid, double rangeNmi, double bearingDeg, double altFt, Fidelity f)
{
    SnapshotRequest r;
    r.patch.center = centre;
    r.patch.scaleNmi = scaleNmi;
    r.patch.grid = grid;
    r.patch.ownship.position = pointAtRangeBearingTo(centre, rangeNmi * 1852.0, bearingDeg);
    r.patch.ownship.altFt = altFt;
    r.patch.ownship.headingDeg = bearingDeg + 90;
    r.fidelity = f;
    applyFidelity(f, r.params);
    return r;
}

} // namespace

/// The standard validation cases (shared with the tests through this table).
struct StandardCase {
    const char* name;
    const char* dem;   ///< relative to the data folder
    LatLon centre;
    double scaleNmi, rangeNmi, bearingDeg, altFt;
};

static const StandardCase kCases[] = {
    {"sao_tome N 20 nmi 15000 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.20, 6.62}, 2.6, 20, 180, 15000},
    {"sao_tome N 40 nmi 30000 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.20, 6.62}, 2.6, 40, 180, 30000},
    {"sao_tome NW 5 nmi 3000 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.30, 6.60}, 2.6, 5, 135, 3000},
    {"sao_tome NW 20 nmi 500 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.30, 6.60}, 2.6, 20, 135, 500},
    {"monaco S 20 nmi 10000 ft", "/vsizip/{DATA}/monaco/N43E007.hgt.zip/N43E007.hgt", {43.80, 7.40}, 2.6, 20, 0, 10000},
    {"monaco S 40 nmi 30000 ft", "/vsizip/{DATA}/monaco/N43E007.hgt.zip/N43E007.hgt", {43.80, 7.40}, 2.6, 40, 0, 30000},
    {"mt_hood 5 nmi 12000 ft", "mt_hood/lf_elev_220_mt_hood_utm.tif", {45.37, -121.70}, 2.6, 5, 90, 12000},
};

int validateCommand(const std::vector<std::string>& argv)
{
    auto opts = requestOptions();
    for (const char* o : {"dem", "fidelity", "azimuth", "altitude", "radar-range", "data"}) opts.push_back(o);
    const CliArgs args(argv, opts, {"help", "flat-earth"});
    if (args.flag("help") || args.positional().empty()) {
        std::cout << kHelp;
        return args.flag("help") ? 0 : 2;
    }
    const std::string what = args.positional()[0];
    if (what == "viewshed") {
        const auto dem = args.value("dem");
        if (!dem) throw InputError("validate viewshed needs --dem RASTER");
        const auto scene = Scene::fromFiles(*dem, {});
        SnapshotRequest req;
        req.patch = sceneDefaults(scene.get());
        applyRequestOptions(args, req.patch, true);
        if (auto f = args.value("fidelity")) {
            req.fidelity = parseFidelity(*f);
            applyFidelity(req.fidelity, req.params);
        }
        if (args.flag("flat-earth")) req.params.shadow.curvature = false;
        printViewshed(fidelityName(req.fidelity).c_str(), compareWithViewshed(*dem, req));
        return 0;
    }
    if (what == "hillshade") {
        const auto dem = args.value("dem");
        if (!dem) throw InputError("validate hillshade needs --dem RASTER");
        const double az = CliArgs::number("azimuth", args.value("azimuth").value_or("315"));
        const double alt = CliArgs::number("altitude", args.value("altitude").value_or("45"));
        const double rr = CliArgs::number("radar-range", args.value("radar-range").value_or("40"));
        const HillshadeComparison h = compareWithHillshade(*dem, az, alt, rr);
        std::printf("I.N vs gdaldem hillshade -alg Horn: max %.3f grey levels, RMS %.3f (%ld interior px); ours %.1f ms, gdaldem %.1f ms\n",
                    h.maxDiffGrey, h.rmsGrey, h.pixels, h.oursMs, h.gdaldemMs);
        std::printf("per-pixel radar direction at %.0f nmi vs collimated: max %.2f grey levels, RMS %.2f\n", rr,
                    h.perPixelVsCollimatedMaxGrey, h.perPixelVsCollimatedRmsGrey);
        return 0;
    }
    if (what == "standard") {
        const std::string data = args.value("data").value_or(SARSNAP_DEFAULT_DATA_DIR);
        if (!std::filesystem::exists(data)) throw InputError("validate standard: data folder " + data + " not found");
        for (const StandardCase& c : kCases) {
            std::string dem = c.dem;
            if (auto p = dem.find("{DATA}"); p != std::string::npos) dem.replace(p, 6, data);
            else dem = data + "/" + dem;
            for (Fidelity f : {Fidelity::Reference, Fidelity::Default, Fidelity::Fast, Fidelity::Report1989}) {
                const auto req = requestFor(c.centre, c.scaleNmi, 256, c.rangeNmi, c.bearingDeg, c.altFt, f);
                const std::string label = std::string(c.name) + " " + fidelityName(f);
                printViewshed(label.c_str(), compareWithViewshed(dem, req));
            }
        }
        const std::string hood = data + "/mt_hood/lf_elev_220_mt_hood_utm.tif";
        const HillshadeComparison h = compareWithHillshade(hood, 270, 10, 40);
        std::printf("mt_hood I.N vs gdaldem hillshade (az 270, alt 10): max %.3f grey, RMS %.3f; per-pixel at 40 nmi vs collimated: max %.2f, RMS %.2f grey\n",
                    h.maxDiffGrey, h.rmsGrey, h.perPixelVsCollimatedMaxGrey, h.perPixelVsCollimatedRmsGrey);
        return 0;
    }
    throw InputError("unknown validate command '" + what + "' (viewshed, hillshade, standard)");
}

} // namespace sarsnap::cli
