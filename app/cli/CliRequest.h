#pragma once
// The options every request-taking command shares: which scene, which patch, which ownship.
#include "CliArgs.h"
#include "PatchGeometry.h"
#include "Scene.h"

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

/// The request from the options, with the scene's defaults where options are omitted.
core::PatchRequest buildRequest(const CliArgs& args, const core::Scene* scene);

/// Refuses an ownship below the terrain at its position (clear message naming both heights).
void checkOwnshipAboveTerrain(const core::Scene& scene, const core::Ownship& own);

} // namespace sarsnap::cli
