// sarsnap-cli coverage ...: the ground the radar sees from the ownship, as a GeoTIFF.
#include "Commands.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/Units.h"
#include "CliArgs.h"
#include "output/CoverageWriter.h"
#include "patch/Coverage.h"
#include "scene/DefaultScene.h"
#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

namespace sarsnap::cli {

using namespace core;

int coverageCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"scene", "dem", "ownship", "radius", "cells", "out", "repeat", "k-factor"}, {"help", "flat-earth"});
    if (args.flag("help")) {
        std::cout << "usage: sarsnap-cli coverage (--scene MANIFEST|default | --dem RASTER) --ownship LAT,LON,ALT_FT\n"
                     "                            [--radius NMI] [--cells N] [--flat-earth] [--repeat K] --out COV.tif\n"
                     "Radar coverage: the ground the radar sees from the ownship (the snapshot's visibility engine:\n"
                     "radial rays, 4/3 earth, intervening terrain, the radio horizon), on a north-up grid centred on\n"
                     "the ownship. Writes a GeoTIFF (1 seen, 0 hidden, 255 = nodata outside the radius) in the\n"
                     "azimuthal-equidistant CRS on the ownship.\n"
                     "  --ownship LAT,LON,ALT_FT   degrees, feet MSL\n"
                     "  --radius NMI               1..40 (default 40, the range limit)\n"
                     "  --cells N                  cells a side, 64..4096 (default 512)\n"
                     "  --k-factor K               effective earth radius factor (default 4/3)\n"
                     "  --flat-earth               no curvature (no radio horizon)\n"
                     "  --repeat K                 compute K times and print the fastest and median times (benchmark)\n";
        return 0;
    }
    if (!args.positional().empty()) throw InputError("unexpected argument '" + args.positional()[0] + "'");
    const auto out = args.value("out");
    const auto own = args.value("ownship");
    if (!own) throw InputError("option --ownship LAT,LON,ALT_FT is required");
    if (!out) throw InputError("option --out COV.tif is required");
    const auto scn = args.value("scene");
    const auto dem = args.value("dem");
    if (scn && dem) throw InputError("give --scene or --dem, not both");
    if (!scn && !dem) throw InputError("no scene: give --scene MANIFEST|default or --dem RASTER");
    std::vector<std::string> inputs = {scn.value_or(""), dem.value_or("")};
    refuseOutputsThatAreInputs({*out}, inputs);
    const auto scene = scn ? Scene::loadManifest(*scn == "default" ? defaultSceneManifest() : *scn) : Scene::fromFiles(*dem, {});
    for (const auto& d : scene->dems()) inputs.push_back(d->path());
    refuseOutputsThatAreInputs({*out}, inputs);

    CoverageRequest req;
    const auto v = CliArgs::numbers("ownship", *own, 3);
    req.ownship = {v[0], v[1]};
    req.altFt = v[2];
    if (auto r = args.value("radius")) req.radiusNmi = CliArgs::number("radius", *r);
    if (auto c = args.value("cells")) {
        const double n = CliArgs::number("cells", *c);
        if (n != std::floor(n)) throw InputError("option --cells: '" + *c + "' is not an integer");
        req.cells = static_cast<int>(std::clamp(n, -1e9, 1e9));
    }
    if (auto k = args.value("k-factor")) req.kFactor = CliArgs::number("k-factor", *k);
    req.curvature = !args.flag("flat-earth");
    int repeat = 1;
    if (auto k = args.value("repeat")) {
        const double n = CliArgs::number("repeat", *k);
        if (n < 1 || n > 1000 || n != std::floor(n)) throw InputError("option --repeat: must be an integer 1..1000, got " + *k);
        repeat = static_cast<int>(n);
    }

    Coverage cov;
    std::vector<double> ms, cpu;
    for (int i = 0; i < repeat; ++i) {
        cov = computeCoverage(*scene, req);
        ms.push_back(cov.totalMs);
        cpu.push_back(cov.cpuMs);
    }
    writeCoverageTiff(cov, *out);
    std::printf("coverage         %s\n", out->c_str());
    std::printf("ownship          %.6f, %.6f, %.0f ft MSL (terrain below %.1f m)\n", req.ownship.latDeg, req.ownship.lonDeg, req.altFt,
                cov.groundUnderOwnshipM);
    std::printf("grid             %d x %d cells of %.1f m, radius %.2f nmi\n", req.cells, req.cells, cov.geometry->pixelSizeM(),
                req.radiusNmi);
    std::printf("earth            %s\n", req.curvature ? "curved, k-factor effective radius (radar refraction)" : "flat");
    if (req.curvature) std::printf("radio horizon    %.0f m (%.2f nmi) over sea level\n", cov.horizonM, mToNmi(cov.horizonM));
    std::printf("seen             %.2f %% of the disc\n", 100 * cov.seenFraction);
    std::printf("rays             %d\n", cov.rays);
    std::printf("time             %.1f ms (terrain %.1f ms, visibility %.1f ms), processor time %.1f ms\n", cov.totalMs, cov.terrainMs,
                cov.sweepMs, cov.cpuMs);
    if (repeat > 1) {
        std::sort(ms.begin(), ms.end());
        std::sort(cpu.begin(), cpu.end());
        std::printf("bench            %d runs at %d x %d cells: wall fastest %.1f ms, median %.1f ms; processor time median %.1f ms"
                    " (%u threads)\n",
                    repeat, req.cells, req.cells, ms.front(), ms[ms.size() / 2], cpu[cpu.size() / 2], std::thread::hardware_concurrency());
    }
    return 0;
}

} // namespace sarsnap::cli
