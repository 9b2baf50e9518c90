#include "scene/VoidFill.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace sarsnap::core {

VoidFillResult fillVoids(std::vector<float>& values, const std::vector<std::uint8_t>& isVoid, int width, int height,
                         const VoidPolicy& policy, unsigned openSides, std::vector<PostState>& state)
{
    VoidFillResult result;
    const std::size_t n = static_cast<std::size_t>(width) * height;
    state.assign(n, PostState::Valid);
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<int> region;
    std::vector<int> rim;
    std::deque<int> queue;

    for (std::size_t start = 0; start < n; ++start) {
        if (!isVoid[start] || seen[start]) continue;
        // Breadth-first labelling of one 4-connected void region, collecting its valid rim.
        region.clear();
        rim.clear();
        queue.assign(1, static_cast<int>(start));
        seen[start] = 1;
        int minX = width, maxX = -1, minY = height, maxY = -1;
        bool touchesOpen = false;
        while (!queue.empty()) {
            const int idx = queue.front();
            queue.pop_front();
            region.push_back(idx);
            const int x = idx % width, y = idx / width;
            minX = std::min(minX, x);
            maxX = std::max(maxX, x);
            minY = std::min(minY, y);
            maxY = std::max(maxY, y);
            if ((x == 0 && (openSides & 1u)) || (x == width - 1 && (openSides & 2u)) || (y == 0 && (openSides & 4u)) ||
                (y == height - 1 && (openSides & 8u)))
                touchesOpen = true;
            const int nx[4] = {x - 1, x + 1, x, x};
            const int ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width || ny[k] >= height) continue;
                const int j = ny[k] * width + nx[k];
                if (seen[j]) continue;
                if (isVoid[j]) {
                    seen[j] = 1;
                    queue.push_back(j);
                } else {
                    seen[j] = 2; // rim post; marked so it is collected once
                    rim.push_back(j);
                }
            }
        }
        // Rim posts were marked 2 only to deduplicate; clear the mark for later regions.
        for (int j : rim) seen[j] = 0;

        const bool small =
            !touchesOpen && !rim.empty() && (maxX - minX + 1) <= policy.maxFillSpanPosts && (maxY - minY + 1) <= policy.maxFillSpanPosts;
        if (small) {
            for (int idx : region) {
                const double x = idx % width, y = idx / width;
                double wsum = 0.0, vsum = 0.0;
                for (int j : rim) {
                    const double dx = (j % width) - x, dy = (j / width) - y;
                    const double w = 1.0 / (dx * dx + dy * dy); // inverse distance squared
                    wsum += w;
                    vsum += w * values[j];
                }
                values[idx] = static_cast<float>(vsum / wsum);
                state[idx] = PostState::Filled;
            }
            result.filled += static_cast<std::int64_t>(region.size());
        } else {
            for (int idx : region) {
                values[idx] = static_cast<float>(policy.fallbackElevationM);
                state[idx] = PostState::Fallback;
            }
            result.fallback += static_cast<std::int64_t>(region.size());
        }
    }
    return result;
}

} // namespace sarsnap::core
