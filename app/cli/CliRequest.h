#pragma once
// The options every request-taking command shares: which scene, which patch, which ownship.
#include "CliArgs.h"
#include "patch/PatchGeometry.h"
#include "sar/SnapshotRequest.h"
#include "scene/Scene.h"

#include <memory>
#include <string>
#include <vector>

namespace sarsnap::cli {

/// Option names shared by `patch` and `snapshot`.
std::vector<std::string> sceneOptions();
std::vector<std::string> requestOptions();
extern const char* const kSceneHelp;
extern const char* const kRequestHelp;

/// --scene MANIFEST|default or --dem RASTER [--features SOURCE]...; nullptr when neither given
/// and `required` is false.
std::shared_ptr<core::Scene> loadScene(const CliArgs& args, bool required);

/// Loads the scene `ref` names after refusing every output path that is an input of the run
/// (`requestFile`, the manifest, DEM and feature files, a --preset file): before any work, and
/// again once the scene has named its own files (a manifest's DEMs and feature sources).
std::shared_ptr<core::Scene> loadSceneRefusingOutputs(const CliArgs& args, const core::SceneRef& ref, const std::string& requestFile,
                                                      const std::vector<std::string>& outputs);

/// The scene's default request (patch and ownship), or an empty one without a scene.
core::PatchRequest sceneDefaults(const core::Scene* scene);

/// Applies the patch and ownship options over `r`. `complete` says whether r already holds a
/// usable patch and ownship (from a scene or a request file); if not, the options must give them.
void applyRequestOptions(const CliArgs& args, core::PatchRequest& r, bool complete);

/// --correlation high-density|correlated and --polygons N (snapshot and render).
std::vector<std::string> correlationOptions();
void applyCorrelationOptions(const CliArgs& args, core::SnapshotRequest& r);

} // namespace sarsnap::cli
