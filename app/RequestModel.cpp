#include "RequestModel.h"

#include "base/Error.h"
#include "base/Units.h"
#include "sar/RequestValidation.h"
#include "scene/Scene.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace sarsnap::app {

RequestModel::RequestModel(QObject* parent) : QObject(parent) {}

void RequestModel::setModeTable(const core::RadarModeTable* modes)
{
    if (modes) modes_ = *modes;
    else modes_.reset();
}

void RequestModel::setScene(std::shared_ptr<const core::Scene> scene, const core::SceneRef& ref, const core::SnapshotRequest& request)
{
    scene_ = std::move(scene);
    request_ = request;
    request_.scene = ref;
    emit sceneChanged();
    emit changed();
    const auto p = problems(request_);
    if (!p.empty()) {
        QStringList all;
        for (const auto& s : p) all << QString::fromStdString(s);
        emit refused(tr("The scene's request breaks a rule: %1").arg(all.join(QLatin1Char('\n'))));
    }
}

double RequestModel::rangeNmi() const
{
    return core::mToNmi(core::geodesicInverse(request_.patch.ownship.position, request_.patch.center).distanceM);
}

double RequestModel::bearingDeg() const
{
    const double az = core::geodesicInverse(request_.patch.ownship.position, request_.patch.center).azimuth1Deg;
    const double b = std::fmod(az + 360.0, 360.0);
    return b >= 360.0 ? 0.0 : b;
}

core::NoiseInUse RequestModel::noiseInUse() const
{
    // A mode the table lacks is refused by the validation; until then, the mode gives nothing.
    core::RadarMode mode;
    if (modes_) {
        try {
            mode = core::modeOf(*modes_, request_);
        } catch (const core::InputError&) {
        }
    }
    return core::noiseInUse(request_.params.noise.sigma, request_.params.noise.threshold, mode);
}

double RequestModel::sigmaInUse() const { return noiseInUse().sigma; }

double RequestModel::thresholdInUse() const { return noiseInUse().threshold; }

std::vector<std::string> RequestModel::problems(const core::SnapshotRequest& c) const
{
    std::vector<std::string> p = core::requestProblems(c, modeTable());
    if (scene_) {
        try {
            core::validateAgainstScene(c.patch, *scene_);
        } catch (const core::InputError& e) {
            p.push_back(e.what());
        }
    }
    return p;
}

bool RequestModel::apply(core::SnapshotRequest candidate)
{
    candidate.scene = request_.scene;
    // A change may not add a problem; problems the request already had (a scene's own defaults)
    // do not block edits that leave them as they are or fix them.
    const std::vector<std::string> before = problems(request_);
    std::vector<std::string> added;
    for (const std::string& p : problems(candidate))
        if (std::find(before.begin(), before.end(), p) == before.end()) added.push_back(p);
    if (!added.empty()) {
        QStringList all;
        for (const auto& s : added) all << QString::fromStdString(s);
        emit refused(tr("Not applied: %1").arg(all.join(QLatin1Char('\n'))));
        emit changed(); // views showing the refused value go back to the request's
        return false;
    }
    if (requestToJson(candidate) == requestToJson(request_)) return true;
    request_ = std::move(candidate);
    emit accepted();
    emit changed();
    return true;
}

bool RequestModel::setRequest(const core::SnapshotRequest& request) { return apply(request); }

bool RequestModel::setPatchCentre(core::LatLon centre)
{
    auto c = request_;
    c.patch.center = centre;
    return apply(c);
}

bool RequestModel::setRangeBearing(double rangeNmi, double bearingDeg)
{
    if (!std::isfinite(rangeNmi) || !std::isfinite(bearingDeg) || rangeNmi < 0) {
        emit refused(tr("Not applied: range %1 nmi, bearing %2° are not a position").arg(rangeNmi).arg(bearingDeg));
        emit changed();
        return false;
    }
    auto c = request_;
    c.patch.center = core::geodesicDirect(c.patch.ownship.position, bearingDeg, core::nmiToM(rangeNmi));
    return apply(c);
}

bool RequestModel::setOwnshipPosition(core::LatLon position)
{
    auto c = request_;
    c.patch.ownship.position = position;
    return apply(c);
}

bool RequestModel::setAltitude(double altFt)
{
    auto c = request_;
    c.patch.ownship.altFt = altFt;
    return apply(c);
}

bool RequestModel::setHeading(double headingDeg)
{
    auto c = request_;
    c.patch.ownship.headingDeg = headingDeg;
    return apply(c);
}

bool RequestModel::setScale(double scaleNmi)
{
    auto c = request_;
    c.patch.scaleNmi = scaleNmi;
    return apply(c);
}

bool RequestModel::setGrid(int grid)
{
    auto c = request_;
    c.patch.grid = grid;
    return apply(c);
}

bool RequestModel::setFidelity(core::Fidelity fidelity)
{
    auto c = request_;
    c.fidelity = fidelity;
    core::applyFidelity(fidelity, c.params);
    return apply(c);
}

bool RequestModel::setMode(const std::string& mode)
{
    auto c = request_;
    c.mode = mode;
    return apply(c);
}

bool RequestModel::setNoise(std::optional<double> sigma, std::optional<double> threshold)
{
    auto c = request_;
    c.params.noise.sigma = sigma.value_or(-1.0);
    c.params.noise.threshold = threshold.value_or(-1.0);
    return apply(c);
}

bool RequestModel::setSeed(std::uint64_t seed)
{
    auto c = request_;
    c.seed = seed;
    return apply(c);
}

bool RequestModel::setGain(double slope, double intercept)
{
    auto c = request_;
    c.params.gain = {slope, intercept};
    return apply(c);
}

namespace {
nlohmann::json withoutDisplay(const core::SnapshotRequest& r)
{
    nlohmann::json j = core::requestToJson(r);
    if (j.contains("params")) j["params"].erase("gain");
    return j;
}
} // namespace

std::string requestKey(const core::SnapshotRequest& r) { return withoutDisplay(r).dump(); }

std::string geometryKey(const core::SnapshotRequest& r)
{
    nlohmann::json j = withoutDisplay(r);
    if (j.contains("params")) j["params"].erase("noise");
    j.erase("mode");
    j.erase("seed");
    return j.dump();
}

} // namespace sarsnap::app
