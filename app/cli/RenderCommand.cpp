// sarsnap-cli render ...: the out-the-window perspective view of a request (the visual database's
// terrain mesh, buildings, the patch outline and the line of sight, from the ownship) rendered
// offscreen with VTK to a PNG; --bench prints the frame rate at 4,000 and 1,000,000 polygons, the
// mesh build time and error, and the SAR image difference between correlated and high-density.
#include "Commands.h"

#include "CliArgs.h"
#include "CliRequest.h"
#include "OtwScene.h"
#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "sar/SnapshotRequest.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp = "usage: sarsnap-cli render (--scene MANIFEST|default | --dem RASTER [--features SOURCE]...)\n"
                    "    [--center LAT,LON] [--scale NMI] [--grid N]\n"
                    "    [--ownship LAT,LON,ALT_FT --heading DEG | --range NMI --bearing DEG --alt FT --heading DEG]\n"
                    "    [--params FILE.json] [--polygons N] [--correlation high-density|correlated] [--size WxH]\n"
                    "    [--drape materials|none] (--out PREFIX_otw.png | --bench [--frames N])\n"
                    "Renders the out-the-window view from the ownship at the patch offscreen (VTK, OpenGL with Mesa;\n"
                    "needs an X display: run under xvfb-run): the visual database's terrain mesh of at most --polygons\n"
                    "triangles (default 4000, the AVTS budget; up to 1000000) in material colours, buildings extruded\n"
                    "from their footprints, the patch outlined (far edge red) and the line of sight. --drape materials\n"
                    "(the default) lays the patch's plan-view materials over it at the snapshot grid.\n"
                    "--bench prints frames per second at 4,000 and 1,000,000 polygons, the mesh build time and error,\n"
                    "and the SAR image difference between correlated and high-density modes.\n";

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Inputs {
    std::shared_ptr<Scene> scene;
    SnapshotRequest request;
    std::string paramsFile;
};

Inputs readInputs(const CliArgs& args)
{
    Inputs in;
    Json file;
    SnapshotRequest fromFile;
    if (auto p = args.value("params")) {
        in.paramsFile = *p;
        file = requestJsonOf(readJsonFile(*p));
        fromFile = requestFromJson(file, *p);
        const auto& m = fromFile.scene.manifest;
        if (!m.empty() && m != "default" && std::filesystem::path(m).is_relative())
            fromFile.scene.manifest = (std::filesystem::path(*p).parent_path() / m).string();
    }
    SceneRef ref = fromFile.scene;
    if (auto s = args.value("scene")) ref = {*s, "", {}};
    if (auto d = args.value("dem")) ref = {"", *d, args.values("features")};
    if (ref.manifest.empty() && ref.dem.empty())
        throw InputError("no scene: give --scene MANIFEST|default, --dem RASTER, or a --params file naming one");
    in.scene = Scene::load(ref);
    in.request.scene = ref;
    in.request.patch = sceneDefaults(in.scene.get());
    if (!in.paramsFile.empty()) {
        in.request = requestFromJson(file, in.paramsFile, in.request);
        in.request.scene = ref;
    }
    applyRequestOptions(args, in.request.patch, true);
    applyCorrelationOptions(args, in.request);
    validateRequest(in.request);
    validateAgainstScene(in.request.patch, *in.scene);
    return in;
}

void sizeOption(const CliArgs& args, int& w, int& h)
{
    if (auto s = args.value("size")) {
        const auto x = s->find('x');
        if (x == std::string::npos) throw InputError("option --size: expected WxH, got '" + *s + "'");
        const double a = CliArgs::number("size", s->substr(0, x)), b = CliArgs::number("size", s->substr(x + 1));
        if (a < 64 || b < 64 || a > 4096 || b > 4096 || a != std::floor(a) || b != std::floor(b))
            throw InputError("option --size: width and height must be whole numbers 64..4096, got '" + *s + "'");
        w = static_cast<int>(a);
        h = static_cast<int>(b);
    }
}

/// The scene for a request: mesh, inputs, drape of the patch's plan-view materials.
void buildScene(ui::OtwScene& otw, const Scene& scene, const SnapshotRequest& req, bool drape,
                std::shared_ptr<const TerrainMesh>* meshOut = nullptr)
{
    const PatchGeometry g(req.patch, req.limits);
    auto mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(scene, g, req.polygons));
    const ui::OtwInputs in = ui::prepareOtw(scene, g, mesh);
    if (drape) {
        PlanViewParams p;
        p.texture = false;
        const PlanView pv = buildPlanView(scene, g, p, PlanViewSource{nullptr, true});
        const ui::DrapeImage d = ui::drapeOnPatch(g, ui::materialColours(pv, scene.materials()));
        otw.build(in, &d);
    } else {
        otw.build(in);
    }
    if (meshOut) *meshOut = mesh;
}

int bench(const Inputs& in, int width, int height, int frames)
{
    std::printf("out-the-window view, %dx%d, %d frames a budget, scene %s\n", width, height, frames, in.scene->name().c_str());
    std::printf("| polygons (budget) | terrain triangles | building triangles | mesh build ms | prepare ms | VTK build ms | fps (no MSAA) "
                "| fps (4x MSAA) | mesh max err m | RMS m | in patch max m | RMS m |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int budget : {kAvtsPolygonBudget, kMaxPolygonBudget}) {
        SnapshotRequest req = in.request;
        req.polygons = budget;
        const PatchGeometry g(req.patch, req.limits);
        // Mesh build: median of three.
        std::vector<double> ms;
        std::shared_ptr<const TerrainMesh> mesh;
        for (int i = 0; i < 3; ++i) {
            const auto t0 = Clock::now();
            mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(*in.scene, g, budget));
            ms.push_back(msSince(t0));
        }
        std::sort(ms.begin(), ms.end());
        const ui::OtwInputs oi = ui::prepareOtw(*in.scene, g, mesh);
        ui::OtwScene otw;
        otw.build(oi);
        double fps[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
            ui::OffscreenWindow win(otw, width, height, k == 0 ? 0 : 4);
            win.renderFrame(); // the first frame uploads the buffers and textures
            const auto t0 = Clock::now();
            for (int f = 0; f < frames; ++f) {
                otw.orbit(0.25, 0); // a new view each frame, as a pilot's head or the mouse would
                win.renderFrame();
            }
            fps[k] = frames / (msSince(t0) / 1000.0);
            otw.resetToOwnship();
        }
        std::printf("| %d | %ld | %ld | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f | %.2f |\n", budget, otw.terrainTriangles(),
                    otw.buildingTriangles(), ms[1], oi.prepareMs, otw.buildMs(), fps[0], fps[1], mesh->maxErrorM, mesh->rmsErrorM,
                    mesh->patchMaxErrorM, mesh->patchRmsErrorM);
        std::fflush(stdout);
    }

    // The radar image in the two modes.
    std::printf("\nSAR image, correlated against high-density (same request, seed and noise):\n");
    std::printf("| polygons | RMS grey | max grey | pixels differing > 16 grey %% | elevation RMS m | elevation max m | correlated "
                "snapshot ms | high-density ms |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    SnapshotRequest hd = in.request;
    hd.correlation = Correlation::HighDensity;
    SnapshotPipeline ph(in.scene);
    const Snapshot a = ph.run(hd);
    for (int budget : {kAvtsPolygonBudget, 100000, kMaxPolygonBudget}) {
        SnapshotRequest cr = in.request;
        cr.correlation = Correlation::Correlated;
        cr.polygons = budget;
        SnapshotPipeline pc(in.scene);
        const Snapshot b = pc.run(cr);
        cv::Mat ia, ib, diff;
        a.image.convertTo(ia, CV_32F);
        b.image.convertTo(ib, CV_32F);
        cv::absdiff(ia, ib, diff);
        double maxD = 0;
        cv::minMaxLoc(diff, nullptr, &maxD);
        const double rms = std::sqrt(cv::mean(diff.mul(diff))[0]);
        const double over = 100.0 * cv::countNonZero(diff > 16) / diff.total();
        cv::Mat ed;
        cv::absdiff(a.planView->elevation, b.planView->elevation, ed);
        double emax = 0;
        cv::minMaxLoc(ed, nullptr, &emax);
        const double erms = std::sqrt(cv::mean(ed.mul(ed))[0]);
        std::printf("| %d | %.2f | %.0f | %.2f | %.2f | %.2f | %.1f | %.1f |\n", budget, rms, maxD, over, erms, emax, b.totalMs, a.totalMs);
    }
    return 0;
}

} // namespace

int renderCommand(const std::vector<std::string>& argv)
{
    auto opts = sceneOptions();
    for (const auto& o : requestOptions()) opts.push_back(o);
    for (const auto& o : correlationOptions()) opts.push_back(o);
    for (const char* o : {"params", "out", "size", "drape", "frames"}) opts.push_back(o);
    const CliArgs args(argv, opts, {"help", "bench"});
    if (args.flag("help")) {
        std::cout << kHelp << kSceneHelp << kRequestHelp;
        return 0;
    }
    if (!args.positional().empty()) throw InputError("unexpected argument '" + args.positional()[0] + "'");
    const auto out = args.value("out");
    if (!out && !args.flag("bench")) throw InputError("--out PREFIX_otw.png (or --bench) is required");
    int width = 1280, height = 800;
    sizeOption(args, width, height);
    bool drape = true;
    if (auto d = args.value("drape")) {
        if (*d == "none") drape = false;
        else if (*d != "materials") throw InputError("option --drape: must be 'materials' or 'none', got '" + *d + "'");
    }
    if (out) {
        if (std::filesystem::path(*out).extension() != ".png")
            throw InputError("--out " + *out + ": the view is written as PNG (name it .png)");
        const auto dir = std::filesystem::path(*out).parent_path();
        if (!dir.empty() && !std::filesystem::exists(dir))
            throw InputError("--out " + *out + ": folder " + dir.string() + " does not exist");
        std::vector<std::string> inputs = {args.value("params").value_or(""), args.value("scene").value_or(""),
                                           args.value("dem").value_or("")};
        for (const auto& f : args.values("features")) inputs.push_back(f);
        refuseOutputsThatAreInputs({*out}, inputs);
    }
    ui::requireDisplay(); // before any work
    const Inputs in = readInputs(args);
    if (args.flag("bench")) {
        int frames = 60;
        if (auto f = args.value("frames")) {
            const double v = CliArgs::number("frames", *f);
            if (v < 1 || v > 10000 || v != std::floor(v)) throw InputError("option --frames: must be 1..10000, got " + *f);
            frames = static_cast<int>(v);
        }
        return bench(in, width, height, frames);
    }
    const auto t0 = Clock::now();
    ui::OtwScene otw;
    std::shared_ptr<const TerrainMesh> mesh;
    buildScene(otw, *in.scene, in.request, drape, &mesh);
    const cv::Mat rgb = ui::renderOffscreen(otw, width, height);
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    AtomicFiles files;
    if (!cv::imwrite(files.add(*out), bgr)) throw InputError(describe(*out, "", "cannot write the PNG (is the disk full?)"));
    files.commit();
    std::printf("out-the-window view %dx%d of %s in %.0f ms: %ld terrain triangles (budget %d), %d buildings (%ld triangles); "
                "mesh error against the DEM max %.2f m, RMS %.2f m (in the patch %.2f / %.2f m); view angle %.1f deg\n",
                width, height, in.scene->name().c_str(), msSince(t0), otw.terrainTriangles(), in.request.polygons, otw.buildings(),
                otw.buildingTriangles(), mesh->maxErrorM, mesh->rmsErrorM, mesh->patchMaxErrorM, mesh->patchRmsErrorM,
                otw.ownshipCamera().viewAngleDeg);
    std::printf("wrote %s\n", out->c_str());
    return 0;
}

} // namespace sarsnap::cli
