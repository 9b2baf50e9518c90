#pragma once
// The snapshot request being edited and its scene, without widgets: every edit of the request
// (panel, map, session, history recall) goes through a setter here, and every rule is applied
// once, through sim_core's request validation (sar/RequestValidation.h: ranges with units, the
// range limit, grid and scale against the request's limits, noise parameters, the radar mode)
// and, with a scene, the ownship above the terrain. A refused change leaves the request as it
// was and emits refused() with the reason (field, value and what is allowed).
#include "sar/RadarModes.h"
#include "sar/SnapshotRequest.h"
#include "scene/SceneRef.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>
#include <string>

namespace sarsnap::core {
class Scene;
}

namespace sarsnap::app {

class RequestModel : public QObject {
    Q_OBJECT
public:
    explicit RequestModel(QObject* parent = nullptr);

    /// The radar modes a request may name (nullptr: the mode is not checked and its sigma and
    /// threshold are unknown). The table is copied.
    void setModeTable(const core::RadarModeTable* modes);
    const core::RadarModeTable* modeTable() const { return modes_ ? &*modes_ : nullptr; }

    /// A new scene with the request to edit on it (the scene's defaults or a loaded session).
    /// The request is taken even where it breaks a rule (a manifest's defaults are the scene's);
    /// its problems are reported through refused() and later edits must not add new ones.
    void setScene(std::shared_ptr<const core::Scene> scene, const core::SceneRef& ref, const core::SnapshotRequest& request);
    std::shared_ptr<const core::Scene> scene() const { return scene_; }
    const core::SceneRef& sceneRef() const { return request_.scene; }
    bool hasScene() const { return scene_ != nullptr; }

    const core::SnapshotRequest& request() const { return request_; }

    /// Ground range ownship -> patch centre (geodesic), nautical miles; bearing at the ownship,
    /// degrees true in [0, 360).
    double rangeNmi() const;
    double bearingDeg() const;
    /// The noise scale and threshold the pipeline will use (the mode's where the request says -1),
    /// and whether each comes from the mode. Grey levels.
    core::NoiseInUse noiseInUse() const;
    double sigmaInUse() const;
    double thresholdInUse() const;
    bool sigmaFromMode() const { return request_.params.noise.sigma < 0; }
    bool thresholdFromMode() const { return request_.params.noise.threshold < 0; }

    /// Every problem of `candidate` (validation and scene rules), as sim_core words them.
    std::vector<std::string> problems(const core::SnapshotRequest& candidate) const;

    // Setters: each returns whether the change was applied; refused changes emit refused().
    bool setRequest(const core::SnapshotRequest& request); ///< whole request (recall); scene kept
    bool setPatchCentre(core::LatLon centre);
    bool setRangeBearing(double rangeNmi, double bearingDeg); ///< the patch from the ownship
    bool setOwnshipPosition(core::LatLon position);           ///< the patch stays where it is
    bool setAltitude(double altFt);
    bool setHeading(double headingDeg);
    bool setScale(double scaleNmi);
    bool setGrid(int grid);
    bool setFidelity(core::Fidelity fidelity); ///< applies the preset's accuracy knobs
    bool setMode(const std::string& mode);
    /// Noise scale and threshold in grey levels; -1 (or std::nullopt) takes the mode's value.
    bool setNoise(std::optional<double> sigma, std::optional<double> threshold);
    bool setSeed(std::uint64_t seed);
    /// Display gain kept with the request (a session stores it); never re-simulates.
    bool setGain(double slope, double intercept);

signals:
    /// The request may have changed (also after a refusal: views showing the refused value go
    /// back to the request's).
    void changed();
    /// A change was applied.
    void accepted();
    void refused(const QString& reason);
    void sceneChanged();

private:
    bool apply(core::SnapshotRequest candidate);

    std::shared_ptr<const core::Scene> scene_;
    std::optional<core::RadarModeTable> modes_;
    core::SnapshotRequest request_;
};

/// The request without what is display-only (gain) as a stable string: equal keys are identical
/// snapshots. geometryKey also leaves out the noise, mode and seed (the variants of one geometry).
std::string requestKey(const core::SnapshotRequest& r);
std::string geometryKey(const core::SnapshotRequest& r);

} // namespace sarsnap::app
