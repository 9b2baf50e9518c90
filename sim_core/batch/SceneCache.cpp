#include "batch/SceneCache.h"

#include "base/Error.h"
#include "scene/Scene.h"

namespace sarsnap::core {

std::string sceneKey(const SceneRef& ref)
{
    std::string k = ref.manifest + '\n' + ref.dem;
    for (const auto& f : ref.features) k += '\n' + f;
    return k;
}

SnapshotPipeline& SceneCache::pipeline(const SceneRef& ref)
{
    const std::string key = sceneKey(ref);
    auto it = entries_.find(key);
    if (it == entries_.end()) {
        Entry e;
        ++loads_;
        try {
            e.pipeline = std::make_unique<SnapshotPipeline>(Scene::load(ref));
        } catch (const InputError& err) {
            e.error = err.what();
        }
        it = entries_.emplace(key, std::move(e)).first;
    }
    if (!it->second.pipeline) throw InputError(it->second.error);
    return *it->second.pipeline;
}

} // namespace sarsnap::core
