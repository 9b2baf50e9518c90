// sarsnap-cli validate ...: our geometry against independent tools, with the figures printed.
#include "Commands.h"

#include "base/Error.h"
#include "base/Resources.h"
#include "CliArgs.h"
#include "CliRequest.h"
#include "referees/Referees.h"
#include "sar/SnapshotRequest.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp =
    "usage: sarsnap-cli validate viewshed --dem RASTER [REQUEST] [--fidelity F] [--flat-earth] [--referee gdal|grass]\n"
    "       sarsnap-cli validate hillshade --dem PROJECTED_RASTER --azimuth DEG --altitude DEG [--radar-range NMI]\n"
    "       sarsnap-cli validate standard [--data DIR]   (default $SARSNAP_DATA, else the build tree's link to ../shared/data)\n"
    "viewshed:  our unsmoothed shadow mask (no features) against GDAL's viewshed from the radar on the same\n"
    "           void-filled DEM warped to azimuthal equidistant on the observer (-cc 0.75 for 4/3 earth),\n"
    "           sampled at our pixel centres; pixels within one DEM post of a boundary in either mask excluded.\n"
    "hillshade: the pipeline's I.N (incidenceDot, collimated) on the DEM's own grid against gdaldem hillshade\n"
    "           -alg Horn (grey levels); --azimuth 0, 90, 180 or 270 (the grid turned by quarter turns).\n"
    "standard:  the cases of the test suite on ../shared/data (São Tomé, Monaco, Mt Hood) for every fidelity.\n";

void printViewshed(const char* label, const ViewshedComparison& v)
{
    std::printf("%-40s agreement %7.3f %% (%ld px, %ld excluded), all pixels %6.2f %%; lit %.1f %% vs visible %.1f %%; ours %.1f ms, "
                "viewshed %.1f ms (+%.1f ms warp)\n",
                label, 100 * v.agreement, v.counted, v.excluded, 100 * v.rawAgreement, 100 * v.litFraction, 100 * v.visibleFraction,
                v.oursMs, v.viewshedMs, v.warpMs);
}

} // namespace

int validateCommand(const std::vector<std::string>& argv)
{
    auto opts = requestOptions();
    for (const char* o : {"dem", "fidelity", "azimuth", "altitude", "radar-range", "data", "referee"}) opts.push_back(o);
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
        const std::string ref = args.value("referee").value_or("gdal");
        if (ref != "gdal" && ref != "grass") throw InputError("option --referee: gdal or grass, got '" + ref + "'");
        printViewshed((fidelityName(req.fidelity) + " vs " + (ref == "gdal" ? "gdal_viewshed" : "r.viewshed")).c_str(),
                      compareWithViewshed(*dem, req, ref == "gdal" ? Referee::GdalViewshed : Referee::GrassViewshed));
        return 0;
    }
    if (what == "hillshade") {
        const auto dem = args.value("dem");
        if (!dem) throw InputError("validate hillshade needs --dem RASTER");
        const double az = CliArgs::number("azimuth", args.value("azimuth").value_or("270"));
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
        const std::string data = args.value("data").value_or(defaultDataDir());
        if (!std::filesystem::exists(data)) throw InputError("validate standard: data folder " + data + " not found");
        for (const ViewshedCase& c : standardViewshedCases()) {
            for (Fidelity f : {Fidelity::Reference, Fidelity::Default, Fidelity::Fast, Fidelity::Report1989}) {
                const std::string label = c.name + " " + fidelityName(f);
                printViewshed(label.c_str(), compareWithViewshed(c.demPath(data), c.request(f)));
            }
        }
        if (grassAvailable()) {
            const ViewshedCase& c = standardViewshedCases().front();
            const std::string label = c.name + " reference vs GRASS r.viewshed";
            printViewshed(label.c_str(), compareWithViewshed(c.demPath(data), c.request(Fidelity::Reference), Referee::GrassViewshed));
        }
        const std::string hood = data + "/mt_hood/lf_elev_220_mt_hood_utm.tif";
        const HillshadeComparison h = compareWithHillshade(hood, 270, 10, 40);
        std::printf("mt_hood I.N vs gdaldem hillshade (az 270, alt 10): max %.3f grey, RMS %.3f; per-pixel at 40 nmi vs collimated: max "
                    "%.2f, RMS %.2f grey\n",
                    h.maxDiffGrey, h.rmsGrey, h.perPixelVsCollimatedMaxGrey, h.perPixelVsCollimatedRmsGrey);
        return 0;
    }
    throw InputError("unknown validate command '" + what + "' (viewshed, hillshade, standard)");
}

} // namespace sarsnap::cli
