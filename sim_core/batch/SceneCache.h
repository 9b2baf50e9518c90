#pragma once
// Scenes of a batch, loaded once per process and shared by every job naming the same SceneRef,
// each with its own SnapshotPipeline (whose stage cache and the DEMs' block caches then serve the
// next job).
#include "sar/SnapshotPipeline.h"
#include "scene/SceneRef.h"

#include <map>
#include <memory>
#include <string>

namespace sarsnap::core {

class SceneCache {
public:
    /// The pipeline of `ref`, loading the scene on first use. Loading errors (InputError naming
    /// the file) are thrown every time the scene is asked for, so each job naming it fails with
    /// the reason, and the scene is not retried per job.
    SnapshotPipeline& pipeline(const SceneRef& ref);
    /// How many scenes were loaded (the "once per process" check).
    std::size_t loads() const { return loads_; }

private:
    struct Entry {
        std::unique_ptr<SnapshotPipeline> pipeline;
        std::string error;
    };
    std::map<std::string, Entry> entries_;
    std::size_t loads_ = 0;
};

/// A key naming a SceneRef (manifest, DEM and features), for maps and locality order.
std::string sceneKey(const SceneRef& ref);

} // namespace sarsnap::core
