#include "TerrainOverview.h"

#include "Scene.h"


#include <algorithm>
#include <cmath>
#include <vector>

namespace sarsnap::ui {

QImage renderTerrainOverview(const core::Scene& scene, int width)
{
    const auto b = scene.dems().front()->boundsWgs84();
    const double midLat = (b[1] + b[3]) / 2;
    const double aspect = (b[3] - b[1]) / ((b[2] - b[0]) * std::cos(midLat * M_PI / 180));
    const int height = std::max(1, static_cast<int>(width * aspect));
    std::vector<core::LatLon> pts(static_cast<std::size_t>(width) * height);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c)
            pts[static_cast<std::size_t>(r) * width + c] = {b[3] - (r + 0.5) * (b[3] - b[1]) / height,
                                                            b[0] + (c + 0.5) * (b[2] - b[0]) / width};
    std::vector<core::ElevationSample> el(pts.size());
    scene.elevations(pts.data(), pts.size(), el.data());
    const double dx = (b[2] - b[0]) / width * 111320 * std::cos(midLat * M_PI / 180);
    const double dy = (b[3] - b[1]) / height * 111320;
    QImage img(width, height, QImage::Format_RGB32);
    auto z = [&](int r, int c) {
        r = std::clamp(r, 0, height - 1);
        c = std::clamp(c, 0, width - 1);
        return el[static_cast<std::size_t>(r) * width + c].elevationM;
    };
    const double az = 315 * M_PI / 180, alt = 45 * M_PI / 180;
    for (int r = 0; r < height; ++r) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(r));
        for (int c = 0; c < width; ++c) {
            // Horn's 3x3 gradient, as gdaldem hillshade.
            const double gx = ((z(r - 1, c + 1) + 2 * z(r, c + 1) + z(r + 1, c + 1)) -
                               (z(r - 1, c - 1) + 2 * z(r, c - 1) + z(r + 1, c - 1))) / (8 * dx);
            const double gy = ((z(r + 1, c - 1) + 2 * z(r + 1, c) + z(r + 1, c + 1)) -
                               (z(r - 1, c - 1) + 2 * z(r - 1, c) + z(r - 1, c + 1))) / (8 * dy);
            const double slope = std::atan(std::hypot(gx, gy));
            const double aspectA = std::atan2(gy, -gx);
            double shade = std::sin(alt) * std::cos(slope) + std::cos(alt) * std::sin(slope) * std::cos(az - M_PI / 2 - aspectA);
            shade = std::clamp(shade, 0.0, 1.0);
            const int g = static_cast<int>(60 + 195 * shade);
            const bool sea = scene.isSea(pts[static_cast<std::size_t>(r) * width + c]);
            line[c] = sea ? qRgb(40, 70, 120) : qRgb(g, g, std::min(255, g + 10));
        }
    }
    return img;
}

} // namespace sarsnap::ui
