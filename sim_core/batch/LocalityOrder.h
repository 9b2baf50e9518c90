#pragma once
// The order a shard's jobs run in: grouped by scene, then by terrain block of the patch centre
// (blocks of blockDeg degrees, rows south to north, serpentine west-east / east-west so
// consecutive blocks touch), then by job index. Neighbouring patches then reuse the DEM blocks
// and the scene already in memory. It orders jobs within a shard only: which shard a job
// belongs to is fixed by its index before (batch/Shard.h).
#include <cstddef>
#include <string>
#include <vector>

namespace sarsnap::core {

struct LocalityKey {
    std::string scene;             ///< batch/SceneCache.h sceneKey; empty for a job that failed to resolve
    double latDeg = 0, lonDeg = 0; ///< patch centre
    std::size_t index = 0;         ///< job index (the tie-break, so the order is total and stable)
};

/// A permutation of 0..keys.size()-1: the order to run the jobs in. Jobs with an empty scene go
/// last, by index.
std::vector<std::size_t> localityOrder(const std::vector<LocalityKey>& keys, double blockDeg = 0.125);

} // namespace sarsnap::core
