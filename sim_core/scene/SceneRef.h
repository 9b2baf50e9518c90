#pragma once
// Which scene a request names, without the scene database itself (requests, sessions and the
// GUI's recent-scene list carry it).
#include <string>
#include <vector>

namespace sarsnap::core {

/// Which scene: a manifest path or "default"; or a bare DEM with feature sources.
struct SceneRef {
    std::string manifest; ///< "default", a manifest path, or empty when dem is set
    std::string dem;
    std::vector<std::string> features;
    bool operator==(const SceneRef&) const = default;
};

} // namespace sarsnap::core
