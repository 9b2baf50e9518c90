#include "sensors/SensorPipeline.h"

#include "base/Error.h"
#include "patch/RadialShadows.h"
#include "sensors/BandRadiance.h"
#include "sensors/IrView.h"
#include "sensors/MaterialColours.h"
#include "sensors/SensorSurface.h"
#include "sensors/ThermalTables.h"
#include "sensors/VisualView.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

namespace sarsnap::core {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
} // namespace

SunState sunStateFor(const Environment& env, const PatchGeometry& g)
{
    const LatLon c = g.request().center;
    SunState s;
    s.time = parseIsoTime(env.time, c.lonDeg, "environment.time");
    s.position = solarPosition(s.time, c.latDeg, c.lonDeg);
    s.irradiance = solarIrradiance(s.position.elevationDeg, s.position.earthSunAu, env.cloud);
    s.secondsIntoDay = s.time.unixSeconds - localDayStartUnixS(s.time, c.lonDeg);
    const double utcH = std::fmod(s.time.unixSeconds / 3600.0, 24.0);
    const double solarHour = std::fmod(utcH + c.lonDeg / 15.0 + s.position.equationOfTimeMin / 60.0 + 48.0, 24.0);
    s.airK = airTemperatureK(env, solarHour);
    s.skyEmissivity = skyEmissivity(s.airK, env.humidityPct, env.cloud);
    return s;
}

cv::Mat sunShadowMask(const Scene& scene, const PatchGeometry& g, const PlanView& pv, const SolarPosition& sun,
                      const ShadowParams& radarShadow, const Progress* progress)
{
    const int N = pv.elevation.rows;
    if (sun.elevationDeg <= 0) return cv::Mat::zeros(N, N, CV_8U);
    ShadowParams p = radarShadow;
    p.kFactor = 1.0; // light travels straight (the radar's 4/3 is radio refraction)
    // Half-pixel steps through the patch (the reference's finer steps buy the radar's referee
    // agreement; a sun shadow's edge is smoothed by the sun's half-degree disc anyway).
    p.raySamplesPerPost = std::min(p.raySamplesPerPost, 1.0);
    const cv::Mat surface = pv.elevation + pv.height;
    return visibilityMask(scene, g, surface, VisibilitySource::sunAt(g, sun.azimuthDeg, sun.elevationDeg), p, progress).mask;
}

struct SensorPipeline::Cache {
    const PlanView* surfacePlan = nullptr;
    std::shared_ptr<const PlanView> planHold; // keeps the address unique while cached
    std::optional<SensorSurface> surface;
    std::vector<ThermalMaterial> slotThermal;
    std::vector<std::array<unsigned char, 3>> slotColours;
    std::string tableKey;
    ThermalTables tables;
    std::string shadowKey;
    cv::Mat sunLit;
    std::optional<BandRadianceTable> band;
    ThermalTable thermal;
    ColourTable colours;
};

SensorPipeline::SensorPipeline(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)), cache_(std::make_shared<Cache>())
{
    cache_->thermal = ThermalTable::loadDefault();
    cache_->colours = ColourTable::loadDefault();
}

SensorViews SensorPipeline::run(std::shared_ptr<const PatchGeometry> geometry, std::shared_ptr<const PlanView> planView,
                                const Environment& env, const SensorSet& which, const ShadowParams& shadow, const Progress* progress)
{
    const auto t0 = Clock::now();
    Cache& c = *cache_;
    const PatchGeometry& g = *geometry;
    SensorViews v;
    v.geometry = geometry;
    v.planView = planView;
    v.environment = env;
    v.sensors = which;
    v.sun = sunStateFor(env, g);
    if (!which.visual && !which.ir) return v;
    auto stage = [&](const char* name, bool cached, auto&& work) {
        if (progress && !cached) progress->stage(name);
        StageTiming t;
        t.stage = name;
        t.cached = cached;
        const auto ts = Clock::now();
        if (!cached) work(t);
        t.ms = cached ? 0.0 : msSince(ts);
        v.timings.push_back(t);
        checkCancel(progress);
    };

    const bool samePlan = c.surfacePlan == planView.get() && c.surface;
    stage("sensorSurface", samePlan, [&](StageTiming& t) {
        c.surface = buildSensorSurface(*scene_, g, *planView);
        c.surfacePlan = planView.get();
        c.planHold = planView;
        c.slotColours.clear();
        for (const std::string& m : c.surface->slotMaterials) c.slotColours.push_back(c.colours.forMaterial(m));
        c.tableKey.clear();
        c.shadowKey.clear();
        t.note = std::to_string(c.surface->slotMaterials.size()) + " materials in the patch";
    });

    std::ostringstream sk;
    sk.precision(12);
    sk << v.sun.position.azimuthDeg << ' ' << v.sun.position.elevationDeg << ' ' << shadow.raySamplesPerPost << ' ' << shadow.curvature;
    stage("sunShadows", sk.str() == c.shadowKey, [&](StageTiming& t) {
        c.sunLit = sunShadowMask(*scene_, g, *planView, v.sun.position, shadow, progress);
        c.shadowKey = sk.str();
        std::ostringstream n;
        n.precision(3);
        n << "sun at azimuth " << v.sun.position.azimuthDeg << ", elevation " << v.sun.position.elevationDeg << " deg";
        if (v.sun.position.elevationDeg <= 0) n << " (below the horizon: no direct sun)";
        t.note = n.str();
    });
    v.sunLit = c.sunLit;

    // The patch's thermal entries with the request's overrides (a few materials: every run).
    const ThermalTable thermal = env.thermal.empty() ? c.thermal : c.thermal.withOverrides(env.thermal);
    c.slotThermal.clear();
    for (const std::string& m : c.surface->slotMaterials) c.slotThermal.push_back(thermal.forMaterial(m));

    if (which.visual) stage("visual", false, [&](StageTiming&) { v.visual = renderVisual(*c.surface, c.slotColours, c.sunLit, v.sun); });

    if (which.ir) {
        // Tables: per local solar day, place (0.1 degree) and weather, for the patch's materials.
        const LatLon ctr = g.request().center;
        const DayForcing probe; // for the step only
        std::ostringstream tk;
        tk.precision(10);
        tk << localDayStartUnixS(v.sun.time, ctr.lonDeg) << ' ' << std::round(ctr.latDeg * 10) << ' ' << std::round(ctr.lonDeg * 10) << ' '
           << env.airTempC << ' ' << env.airSwingK << ' ' << env.humidityPct << ' ' << env.windMs << ' ' << env.cloud;
        for (const std::string& m : c.surface->slotMaterials) tk << ' ' << m;
        for (const auto& [name, m] : env.thermal) tk << ' ' << name << thermalMaterialJson(m).dump();
        stage("thermalTables", tk.str() == c.tableKey, [&](StageTiming& t) {
            const DayForcing f =
                buildDayForcing(env, v.sun.time, std::round(ctr.latDeg * 10) / 10, std::round(ctr.lonDeg * 10) / 10, probe.stepS);
            c.tables = ThermalTables::build(c.slotThermal, f);
            c.tableKey = tk.str();
            std::ostringstream n;
            n << c.tables.columns << " columns x " << f.steps.size() << " steps, largest energy residual " << c.tables.maxResidualWm2
              << " W/m^2";
            t.note = n.str();
            v.tableBuildMs = c.tables.buildMs;
        });
        v.tableColumns = c.tables.columns;
        v.tableMaxResidualWm2 = c.tables.maxResidualWm2;
        if (!c.band || c.band->band() != env.band) c.band.emplace(env.band);
        stage("ir", false, [&](StageTiming& t) {
            IrImage im = renderIr(*c.surface, c.tables, c.slotThermal, c.sunLit, v.sun, *c.band);
            v.surfaceK = im.surfaceK;
            v.radiance = im.radiance;
            t.note = std::string("band ") + bandName(env.band);
        });
    }
    v.totalMs = msSince(t0);
    return v;
}

} // namespace sarsnap::core
