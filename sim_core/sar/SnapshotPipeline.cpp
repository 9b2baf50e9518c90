#include "sar/SnapshotPipeline.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "base/Units.h"
#include "sar/Noise.h"
#include "sar/RequestFields.h"
#include "sar/RequestValidation.h"

#include <chrono>
#include <sstream>

namespace sarsnap::core {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

} // namespace

struct SnapshotPipeline::Cache {
    std::string meshKey;
    std::shared_ptr<const TerrainMesh> mesh; ///< correlated mode's terrain (visual database)
    std::string geometryKey, planKey, shadowKey, dotKey, incidenceKey, blurKey, noiseKey;
    cv::Mat iDotN; ///< I.N: depends on the surface and the earth model only
    // Parts of the incidence stage, each with its own inputs, so an edit recomputes only its
    // part and the merge: Ro (reflectivity, I.N, incidence parameters), the brightening mask
    // (feature heights, brightening parameters), the far-shore mask (water, reflectivity,
    // far-shore parameters).
    IncidenceParts incidenceParts;
    std::shared_ptr<const PatchGeometry> geometry;
    std::shared_ptr<const PlanView> planView;
    std::shared_ptr<const ShadowResult> shadows;
    std::shared_ptr<const IncidenceResult> incidence;
    cv::Mat prenoise, noisy, image;
    std::string fieldKey;
    cv::Mat rayleighField; ///< the noise's unit Rayleigh field: seed and grid only (sar/Noise.h)
    BlurChoice blur = BlurChoice::None;
    double sigma = 0, threshold = 0;
};

SnapshotPipeline::SnapshotPipeline(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)), modes_(RadarModeTable::loadDefault()), cache_(std::make_shared<Cache>())
{
}

Snapshot SnapshotPipeline::run(const SnapshotRequest& req, const Progress* progress)
{
    const auto t0 = Clock::now();
    Cache& c = *cache_;
    // Every field checked before any stage runs (sar/RequestValidation.h).
    validateRequest(req, &modes_);
    validateAgainstScene(req.patch, *scene_);
    Snapshot s;
    s.request = req;
    const RadarMode mode = modeOf(modes_, req);

    // Keys: the fields each stage and the stages before it read (sar/RequestFields.h).
    const bool correlated = req.correlation == Correlation::Correlated;
    const std::string gKey = stageKey(req, Stage::Geometry);
    const std::string mKey = stageKey(req, Stage::TerrainMesh);
    const std::string pKey = stageKey(req, Stage::PlanView);
    const std::string sKey = stageKey(req, Stage::Shadows);
    const std::string iKey = stageKey(req, Stage::Incidence);
    const std::string bKey = stageKey(req, Stage::Blur);
    // The mode's values too: an edit of the radar-mode table re-runs the noise.
    const std::string nKey = stageKey(req, Stage::Noise) + Json{mode.sigma, mode.threshold}.dump();

    auto stage = [&](const char* name, bool cached, auto&& work) {
        if (progress && !cached) progress->stage(name);
        StageTiming t;
        t.stage = name;
        t.cached = cached;
        const auto ts = Clock::now();
        if (!cached) work(t);
        t.ms = cached ? 0.0 : msSince(ts);
        s.timings.push_back(t);
        checkCancel(progress);
    };

    // Geometry (validation included).
    stage("geometry", gKey == c.geometryKey, [&](StageTiming&) {
        c.geometry = std::make_shared<PatchGeometry>(req.patch, req.limits);
        c.geometryKey = gKey;
        c.planKey.clear();
    });
    s.geometry = c.geometry;
    const PatchGeometry& g = *c.geometry;
    if (progress) progress->update(5);

    if (correlated) {
        stage("terrainMesh", mKey == c.meshKey, [&](StageTiming& t) {
            c.mesh = std::make_shared<TerrainMesh>(buildTerrainMesh(*scene_, g, req.polygons, progress));
            c.meshKey = mKey;
            std::ostringstream note;
            note << c.mesh->triangles.size() << " triangles (budget " << req.polygons << "), error against the DEM: max "
                 << c.mesh->maxErrorM << " m, RMS " << c.mesh->rmsErrorM << " m; inside the patch max " << c.mesh->patchMaxErrorM
                 << " m, RMS " << c.mesh->patchRmsErrorM << " m";
            t.note = note.str();
        });
        s.mesh = c.mesh;
    }

    stage("planView", pKey == c.planKey, [&](StageTiming& t) {
        PlanViewSource source;
        if (correlated) source = {c.mesh.get(), true};
        auto pv = std::make_shared<PlanView>(buildPlanView(*scene_, g, req.params.planView, source, progress, 5, 30));
        if (pv->fallbackFraction > 0.999) {
            std::ostringstream m;
            m << "the patch at " << req.patch.center.latDeg << ", " << req.patch.center.lonDeg
              << " lies entirely off the DEM or on void terrain (no elevation data to simulate)";
            throw InputError(describe("request", "patch", m.str()));
        }
        std::ostringstream note;
        note << pv->featuresDrawn << " features drawn, " << pv->featuresCulled << " culled; " << 100 * pv->fallbackFraction
             << " % on fallback elevation";
        t.note = note.str();
        c.planView = pv;
        c.planKey = pKey;
        c.shadowKey.clear();
    });
    s.planView = c.planView;
    if (progress) progress->update(30);

    stage("shadows", sKey == c.shadowKey, [&](StageTiming& t) {
        auto sh = std::make_shared<ShadowResult>(computeShadows(*scene_, g, *c.planView, req.params.shadow, progress, 30, 60));
        std::ostringstream note;
        note << sh->intervening.rayTangents.size() << " intervening rays, " << 100 * sh->intervening.offDemFraction
             << " % of ray length off the DEM, " << sh->intervening.skipped
             << " samples skipped (rays stopped once they could no longer rise); " << sh->shadowedPixels << " shadow pixels";
        if (sh->rayStride > 1) note << " (one per " << sh->rayStride << " pixel rays, horizons interpolated between)";
        if (sh->outerFeatures > 0)
            note << "; " << sh->outerFeatures << " features outside the patch within their longest shadow (" << sh->outerReachM << " m"
                 << (sh->outerCapped ? ", frame capped at half the patch side" : "") << ") raise " << sh->raysShadedByOuter
                 << " rays' horizons";
        if (sh->intrapatchSkipped) note << "; intrapatch sweep skipped (radar above every back-facing slope)";
        if (!sh->interveningOccludes) note << "; intervening terrain casts no shadow into the patch";
        if (!c.planView->any3d) note << "; no 3-D features (terrain only)";
        t.note = note.str();
        c.shadows = sh;
        c.shadowKey = sKey;
        c.incidenceKey.clear();
    });
    s.shadows = c.shadows;
    s.timings.push_back({"intrapatchSweep", 0.0, c.shadows->intrapatchSkipped, s.timings.back().cached,
                         c.shadows->intrapatchSkipped ? "the radar is above every back-facing slope and there are no 3-D features"
                                                      : "included in shadows"});
    if (progress) progress->update(60);

    const EarthModel earth = earthModelOf(req.params.shadow);
    const bool incidenceCached = iKey == c.incidenceKey;
    // Why a sub-stage had nothing to do, for the timings and the bench.
    const std::string brighteningSkip = req.params.brightening.enabled ? "no 3-D features in the patch" : "switched off";
    const std::string farShoreSkip = !req.params.farShore.enabled || req.params.farShore.pixels <= 0
                                         ? "switched off"
                                         : "no water in the patch (water source: " + waterSourceName(req.params.farShore.waterSource) + ")";
    stage("incidence", incidenceCached, [&](StageTiming& t) {
        const std::string dotKey =
            pKey + (req.params.incidence.collimated ? "c" : "r") + (earth.curved ? "k" : "f") + std::to_string(earth.kFactor);
        if (dotKey != c.dotKey) {
            c.iDotN = incidenceDot(g, *c.planView, req.params.incidence, earth);
            c.dotKey = dotKey;
        }
        const IncidenceKeys keys{dotKey, pKey, fieldsKey(req, "params.incidence."), fieldsKey(req, "params.brightening."),
                                 fieldsKey(req, "params.farShore.")};
        auto inc = std::make_shared<IncidenceResult>(applyIncidence(g, *c.planView, *c.shadows, c.iDotN, req.params.incidence,
                                                                    req.params.brightening, req.params.farShore, &c.incidenceParts, &keys));
        if (inc->brighteningSkipped) t.note += "vertical-surface brightening skipped (" + brighteningSkip + "); ";
        if (inc->farShoreSkipped) t.note += "far-shore enhancement skipped (" + farShoreSkip + "); ";
        c.incidence = inc;
        c.incidenceKey = iKey;
        c.blurKey.clear();
    });
    s.incidence = c.incidence;
    // Sub-stages reported separately so the timings show what was skipped.
    s.timings.push_back({"brightening", 0.0, c.incidence->brighteningSkipped, incidenceCached,
                         c.incidence->brighteningSkipped ? brighteningSkip : "included in incidence"});
    s.timings.push_back({"farShore", 0.0, c.incidence->farShoreSkipped, incidenceCached,
                         c.incidence->farShoreSkipped ? farShoreSkip : "included in incidence"});
    if (progress) progress->update(80);

    stage("blur", bKey == c.blurKey, [&](StageTiming& t) {
        c.blur = chooseBlur(g.squintDeg(), req.params.blur);
        c.prenoise = applyBlur(c.incidence->image, c.blur, req.params.blur);
        t.note = std::string("kernel ") + blurName(c.blur);
        t.skipped = c.blur == BlurChoice::None;
        c.blurKey = bKey;
        c.noiseKey.clear();
    });
    if (c.blur == BlurChoice::None) s.timings.back().skipped = true;

    stage("noise", nKey == c.noiseKey, [&](StageTiming& t) {
        const NoiseInUse n = noiseInUse(req.params.noise.sigma, req.params.noise.threshold, mode);
        c.sigma = n.sigma;
        c.threshold = n.threshold;
        if (c.sigma != 0) {
            const std::string fieldKey =
                std::to_string(req.seed) + "/" + std::to_string(c.prenoise.rows) + "x" + std::to_string(c.prenoise.cols);
            if (fieldKey != c.fieldKey) {
                c.rayleighField = rayleighUnitField(req.seed, c.prenoise.rows, c.prenoise.cols);
                c.fieldKey = fieldKey;
            }
        }
        c.noisy = c.sigma == 0 ? applyNoise(c.prenoise, req.seed, 0.0, c.threshold)
                               : applyNoise(c.prenoise, c.rayleighField, c.sigma, c.threshold);
        c.image = quantize(c.noisy);
        t.skipped = c.sigma == 0;
        t.note = "mode " + req.mode + ", sigma " + std::to_string(c.sigma) + ", threshold " + std::to_string(c.threshold);
        c.noiseKey = nKey;
    });
    s.blur = c.blur;
    s.prenoise = c.prenoise;
    s.noisy = c.noisy;
    s.image = c.image;
    s.sigma = c.sigma;
    s.noiseThreshold = c.threshold;

    // Depression range over the rows, at the patch's terrain.
    double dmin = 90, dmax = -90;
    for (int r = 0; r < g.grid(); r += std::max(1, g.grid() / 64)) {
        const double h = c.planView->elevation.at<float>(r, g.grid() / 2);
        const double d = g.depressionDeg(std::abs(g.groundRangeOfRowM(r)), h, earth);
        dmin = std::min(dmin, d);
        dmax = std::max(dmax, d);
    }
    s.depressionMinDeg = dmin;
    s.depressionMaxDeg = dmax;
    s.totalMs = msSince(t0);
    if (progress) progress->update(100);
    return s;
}

} // namespace sarsnap::core
