#include "TerrainOverview.h"

#include "base/Geo.h"
#include "base/Horn.h"
#include "scene/Scene.h"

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
    // Post spacing in metres along the extent's middle parallel and meridian (geodesics on WGS84).
    const double midLon = (b[0] + b[2]) / 2;
    const double dx = core::geodesicInverse({midLat, b[0]}, {midLat, b[2]}).distanceM / width;
    const double dy = core::geodesicInverse({b[1], midLon}, {b[3], midLon}).distanceM / height;
    std::vector<double> z(el.size());
    for (std::size_t i = 0; i < el.size(); ++i) z[i] = el[i].elevationM;
    auto row = [&](int r) { return z.data() + static_cast<std::size_t>(std::clamp(r, 0, height - 1)) * width; };
    QImage img(width, height, QImage::Format_RGB32);
    const double az = 315 * M_PI / 180, alt = 45 * M_PI / 180;
    for (int r = 0; r < height; ++r) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(r));
        const double *up = row(r - 1), *mid = row(r), *dn = row(r + 1);
        for (int c = 0; c < width; ++c) {
            const core::Gradient h =
                core::hornGradient(up, mid, dn, std::max(c - 1, 0), c, std::min(c + 1, width - 1), 1 / (8 * dx), 1 / (8 * dy));
            const double gx = h.dzdx, gy = -h.dzdy; // gy: rise towards increasing rows (south)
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
