// Google Benchmark micro-benchmarks of the hot stages at 1024 x 1024 on the embedded default
// scene (a separate target, not part of ctest): build/tests/sarsnap_microbench.
#include "scene/DefaultScene.h"
#include "base/Memory.h"
#include "patch/OuterFeatures.h"
#include "patch/PlanView.h"
#include "patch/RadialShadows.h"
#include "patch/Shadows.h"
#include "sar/Gain.h"
#include "sar/Blur.h"
#include "sar/FarShore.h"
#include "sar/Incidence.h"
#include "sar/Noise.h"
#include "sar/SnapshotRequest.h"
#include "scene/Scene.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

using namespace sarsnap::core;

namespace {

struct Fixture {
    std::shared_ptr<Scene> scene = Scene::loadManifest(defaultSceneManifest());
    PatchGeometry geometry = [this] {
        PatchRequest r;
        r.center = scene->defaults().patchCenter;
        r.ownship = scene->defaults().ownship;
        r.scaleNmi = 2.6;
        r.grid = 1024;
        return PatchGeometry(r);
    }();
    PlanView plan = buildPlanView(*scene, geometry, PlanViewParams{});
    ShadowResult shadows = computeShadows(*scene, geometry, plan, paramsFor(Fidelity::Default).shadow);
};

Fixture& fixture()
{
    static Fixture f;
    return f;
}

void BM_PlanView(benchmark::State& s)
{
    auto& f = fixture();
    for (auto _ : s) benchmark::DoNotOptimize(buildPlanView(*f.scene, f.geometry, PlanViewParams{}));
}

void BM_PlanViewNoTexture(benchmark::State& s) // what the world-anchored texture costs: BM_PlanView minus this
{
    auto& f = fixture();
    PlanViewParams p;
    p.texture = false;
    for (auto _ : s) benchmark::DoNotOptimize(buildPlanView(*f.scene, f.geometry, p));
}

void BM_ShadowsDefault(benchmark::State& s) // the default preset: radial rays in row order
{
    auto& f = fixture();
    const ShadowParams p = paramsFor(Fidelity::Default).shadow;
    for (auto _ : s) benchmark::DoNotOptimize(computeShadows(*f.scene, f.geometry, f.plan, p));
}

void BM_ShadowsRadialBins(benchmark::State& s) // the same with the per-pixel ray bins
{
    auto& f = fixture();
    ShadowParams p = paramsFor(Fidelity::Default).shadow;
    p.sweep = SweepKind::Radial;
    for (auto _ : s) benchmark::DoNotOptimize(computeShadows(*f.scene, f.geometry, f.plan, p));
}

void BM_SunShadows(benchmark::State& s) // the sun at 115 degrees, 20 up: arg 0 row order (the default), 1 ray bins
{
    auto& f = fixture();
    const cv::Mat surface = f.plan.elevation + f.plan.height;
    ShadowParams p = paramsFor(Fidelity::Default).shadow;
    p.kFactor = 1.0;
    if (s.range(0) == 1) p.sweep = SweepKind::Radial;
    const VisibilitySource sun = VisibilitySource::sunAt(f.geometry, 115, 20);
    for (auto _ : s) benchmark::DoNotOptimize(visibilityMask(*f.scene, f.geometry, surface, sun, p));
}

void BM_IntrapatchCanShadow(benchmark::State& s)
{
    auto& f = fixture();
    const cv::Mat surface = f.plan.elevation + f.plan.height;
    const double twoRe = f.geometry.twoEffectiveRadiusM(EarthModel{});
    for (auto _ : s)
        benchmark::DoNotOptimize(
            intrapatchCanShadow(f.geometry, surface, f.geometry.radarX(), f.geometry.radarY(), f.geometry.radarAltM(), twoRe));
}

void BM_InterveningOnly(benchmark::State& s) // the rays over the DEM, the patch judged against their horizon alone
{
    auto& f = fixture();
    const cv::Mat flat(f.geometry.grid(), f.geometry.grid(), CV_32F, cv::Scalar(-1000));
    const ShadowParams p = paramsFor(Fidelity::Default).shadow;
    for (auto _ : s) benchmark::DoNotOptimize(radialShadows(*f.scene, f.geometry, flat, p));
}

/// The bench's default-scene geometry (app/cli/BenchCommand.cpp): args grid, range nmi.
struct BenchCase {
    PatchGeometry geometry;
    PlanView plan;
};
BenchCase& benchCase(int grid, int rangeNmi)
{
    static std::map<std::pair<int, int>, std::unique_ptr<BenchCase>> cases;
    auto& c = cases[{grid, rangeNmi}];
    if (!c) {
        auto& f = fixture();
        const PatchGeometry g(patchAtRangeBearing(f.scene->defaults().patchCenter, 2.6, grid, rangeNmi, 180, 15000, 270));
        c = std::make_unique<BenchCase>(BenchCase{g, buildPlanView(*f.scene, g, PlanViewParams{})});
    }
    return *c;
}

void BM_ShadowsAt(benchmark::State& s) // the default preset's whole shadow stage at the bench's geometry
{
    auto& f = fixture();
    auto& c = benchCase(static_cast<int>(s.range(0)), static_cast<int>(s.range(1)));
    const ShadowParams p = paramsFor(Fidelity::Default).shadow;
    for (auto _ : s) benchmark::DoNotOptimize(computeShadows(*f.scene, c.geometry, c.plan, p));
}

void BM_InterveningAt(benchmark::State& s) // its intervening rays alone (a surface far below any horizon)
{
    auto& f = fixture();
    auto& c = benchCase(static_cast<int>(s.range(0)), static_cast<int>(s.range(1)));
    const cv::Mat flat(c.geometry.grid(), c.geometry.grid(), CV_32F, cv::Scalar(-1000));
    const ShadowParams p = paramsFor(Fidelity::Default).shadow;
    RadialShadowResult r;
    for (auto _ : s) benchmark::DoNotOptimize(r = radialShadows(*f.scene, c.geometry, flat, p));
    s.counters["rays"] = r.interveningRays;
    s.counters["samples"] = static_cast<double>(r.samples);
    s.counters["skipped"] = static_cast<double>(r.skippedSamples);
    s.counters["fanCells"] = r.fanCells;
    s.counters["fanFailed"] = r.fanFailedCells;
}

void BM_ShadowsReport1989(benchmark::State& s)
{
    auto& f = fixture();
    const ShadowParams p = paramsFor(Fidelity::Report1989).shadow;
    for (auto _ : s) benchmark::DoNotOptimize(computeShadows(*f.scene, f.geometry, f.plan, p));
}

void BM_OuterFeatures(benchmark::State& s) // the features just outside the patch, for its shadows
{
    auto& f = fixture();
    const cv::Mat surface = f.plan.elevation + f.plan.height;
    for (auto _ : s) benchmark::DoNotOptimize(outerFeatureTops(*f.scene, f.geometry, surface));
}

void BM_Incidence(benchmark::State& s)
{
    auto& f = fixture();
    const SnapshotParams p;
    for (auto _ : s) {
        const cv::Mat dot = incidenceDot(f.geometry, f.plan.elevation + f.plan.height, p.incidence, EarthModel{});
        benchmark::DoNotOptimize(applyIncidence(f.geometry, f.plan, f.shadows, dot, p.incidence, p.brightening, p.farShore));
    }
}

void BM_Noise(benchmark::State& s)
{
    const cv::Mat img(1024, 1024, CV_32F, cv::Scalar(100));
    for (auto _ : s) benchmark::DoNotOptimize(applyNoise(img, 7, 10.0, 16.0));
}

void BM_FarShore(benchmark::State& s)
{
    auto& f = fixture();
    FarShoreParams p;
    p.enabled = true;
    for (auto _ : s) benchmark::DoNotOptimize(farShoreMask(f.plan.water, f.plan.reflectivity, p));
}

void BM_BlurLarge(benchmark::State& s)
{
    const cv::Mat img(1024, 1024, CV_32F, cv::Scalar(100));
    const BlurParams p;
    for (auto _ : s) benchmark::DoNotOptimize(applyBlur(img, BlurChoice::Large, p));
}

void BM_GainLut(benchmark::State& s)
{
    const cv::Mat img(1024, 1024, CV_8U, cv::Scalar(100));
    for (auto _ : s) benchmark::DoNotOptimize(applyGain(img, 1.5, 20));
}

} // namespace

BENCHMARK(BM_PlanView)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanViewNoTexture)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShadowsDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShadowsRadialBins)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SunShadows)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IntrapatchCanShadow)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InterveningOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShadowsAt)->ArgsProduct({{256, 1024}, {5, 20, 40}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InterveningAt)->ArgsProduct({{256, 1024}, {5, 20, 40}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShadowsReport1989)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OuterFeatures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Incidence)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Noise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FarShore)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BlurLarge)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GainLut)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
    retainLayerMemory();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
