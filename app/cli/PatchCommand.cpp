// sarsnap-cli patch ...: the geometry of a request, without simulating.
#include "Commands.h"

#include "base/Error.h"
#include "base/Units.h"
#include "CliArgs.h"
#include "CliRequest.h"
#include "patch/PatchGeometry.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

int patchCommand(const std::vector<std::string>& argv)
{
    auto opts = sceneOptions();
    for (const auto& o : requestOptions()) opts.push_back(o);
    opts.push_back("max-range");
    const CliArgs args(argv, opts, {"help", "flat-earth"});
    if (args.flag("help")) {
        std::cout << "usage: sarsnap-cli patch [SCENE] [REQUEST] [--flat-earth] [--max-range NMI]\n"
                     "Prints the geometry of a request: radar position, ranges to the near and far edges,\n"
                     "squint, depression and grazing angles (4/3 earth unless --flat-earth).\n"
                  << kSceneHelp << kRequestHelp << "  --max-range NMI            range limit (default 40 nmi, the report's)\n";
        return 0;
    }
    if (!args.positional().empty()) throw InputError("unexpected argument '" + args.positional()[0] + "'");
    const auto scene = loadScene(args, false);
    PatchRequest req = sceneDefaults(scene.get());
    applyRequestOptions(args, req, scene != nullptr);
    GeometryLimits limits;
    if (auto m = args.value("max-range")) limits.maxRangeNmi = CliArgs::number("max-range", *m);
    if (scene) validateAgainstScene(req, *scene);
    const PatchGeometry g(req, limits);
    EarthModel earth;
    earth.curved = !args.flag("flat-earth");

    const double hC = scene ? scene->elevation(req.center).elevationM : 0.0;
    const int N = g.grid();
    const double nearM = g.groundRangeOfRowM(N - 1) + g.pixelSizeM() / 2, farM = g.groundRangeOfRowM(0) - g.pixelSizeM() / 2;
    std::printf("patch centre     %.7f, %.7f (terrain %.1f m)\n", req.center.latDeg, req.center.lonDeg, hC);
    std::printf("scale            %.3f nmi = %.1f m, grid %d, pixel %.3f m\n", req.scaleNmi, g.sideM(), N, g.pixelSizeM());
    std::printf("ownship          %.7f, %.7f, %.0f ft (%.1f m) MSL, heading %.2f deg\n", req.ownship.position.latDeg,
                req.ownship.position.lonDeg, req.ownship.altFt, g.radarAltM(), req.ownship.headingDeg);
    std::printf("radar in patch   x %.2f m, y %.2f m (cross-range, range from centre)\n", g.radarX(), g.radarY());
    std::printf("ground range     centre %.2f m (%.4f nmi), near edge %.2f m, far edge %.2f m\n", g.centerRangeM(),
                mToNmi(g.centerRangeM()), nearM, farM);
    std::printf("bearing          %.4f deg from the ownship; line of sight at the patch %.4f deg\n", g.bearingFromOwnshipDeg(),
                g.losAzimuthDeg());
    std::printf("squint           %.3f deg (folded 0..90, 90 broadside)\n", g.squintDeg());
    std::printf("earth            %s\n", earth.curved ? "curved, 4/3 effective radius (radar refraction)" : "flat (report 1989)");
    std::printf("depression       near %.4f, centre %.4f, far %.4f deg (at the centre's terrain height)\n",
                g.depressionDeg(nearM, hC, earth), g.depressionDeg(g.centerRangeM(), hC, earth), g.depressionDeg(farM, hC, earth));
    std::printf("grazing          near %.4f, centre %.4f, far %.4f deg\n", g.grazingDeg(nearM, hC, earth),
                g.grazingDeg(g.centerRangeM(), hC, earth), g.grazingDeg(farM, hC, earth));
    const LatLon corners[4] = {g.pixelToLatLon(0, 0), g.pixelToLatLon(0, N), g.pixelToLatLon(N, N), g.pixelToLatLon(N, 0)};
    const char* names[4] = {"far-left", "far-right", "near-right", "near-left"};
    for (int i = 0; i < 4; ++i) std::printf("corner %-10s %.7f, %.7f\n", names[i], corners[i].latDeg, corners[i].lonDeg);
    return 0;
}

} // namespace sarsnap::cli
