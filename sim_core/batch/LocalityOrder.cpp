#include "batch/LocalityOrder.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace sarsnap::core {

std::vector<std::size_t> localityOrder(const std::vector<LocalityKey>& keys, double blockDeg)
{
    struct Sortable {
        bool unresolved;
        std::string scene;
        long row, col;
        std::size_t index, position;
    };
    std::vector<Sortable> s;
    s.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const auto& k = keys[i];
        const long row = static_cast<long>(std::floor(k.latDeg / blockDeg));
        long col = static_cast<long>(std::floor(k.lonDeg / blockDeg));
        if (row % 2 != 0) col = -col; // serpentine: odd rows run east to west
        s.push_back({k.scene.empty(), k.scene, row, col, k.index, i});
    }
    std::sort(s.begin(), s.end(), [](const Sortable& a, const Sortable& b) {
        return std::tie(a.unresolved, a.scene, a.row, a.col, a.index) < std::tie(b.unresolved, b.scene, b.row, b.col, b.index);
    });
    std::vector<std::size_t> order;
    order.reserve(s.size());
    for (const auto& x : s) order.push_back(x.position);
    return order;
}

} // namespace sarsnap::core
