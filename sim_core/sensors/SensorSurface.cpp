#include "sensors/SensorSurface.h"

#include "base/Horn.h"
#include "base/Units.h"
#include "sensors/ThermalTables.h"

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

SensorSurface buildSensorSurface(const Scene& scene, const PatchGeometry& g, const PlanView& pv)
{
    const int N = pv.elevation.rows;
    SensorSurface s;
    const cv::Mat surface = pv.elevation + pv.height;
    s.normalE.create(N, N, CV_32F);
    s.normalN.create(N, N, CV_32F);
    s.normalU.create(N, N, CV_32F);
    s.skyView.create(N, N, CV_32F);
    s.slot.create(N, N, CV_16U);
    s.classes.resize(static_cast<std::size_t>(N) * N);
    s.weights.resize(s.classes.size());
    // Material slots: the patch's materials only (the tables are built for these).
    std::vector<int> slotOf(scene.materials().materials().size() + 1, -1);
    for (int r = 0; r < N; ++r) {
        const std::uint16_t* m = pv.material.ptr<std::uint16_t>(r);
        std::uint16_t* o = s.slot.ptr<std::uint16_t>(r);
        for (int c = 0; c < N; ++c) {
            const int id = std::min<int>(m[c], static_cast<int>(slotOf.size()) - 1);
            if (slotOf[id] < 0) {
                slotOf[id] = static_cast<int>(s.slotMaterials.size());
                s.slotMaterials.push_back(id < static_cast<int>(scene.materials().materials().size()) ? scene.materials().material(id).name
                                                                                                      : "default");
            }
            o[c] = static_cast<std::uint16_t>(slotOf[id]);
        }
    }
    const double pix = g.sideM() / N, inv8 = 1.0 / (8 * pix);
    const auto ax = g.axes();
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            const float* up = surface.ptr<float>(std::max(r - 1, 0));
            const float* mid = surface.ptr<float>(r);
            const float* dn = surface.ptr<float>(std::min(r + 1, N - 1));
            for (int c = 0; c < N; ++c) {
                const int cl = std::max(c - 1, 0), cr = std::min(c + 1, N - 1);
                const Gradient gr = hornGradient(up, mid, dn, cl, c, cr, inv8, inv8);
                // The normal (-dz/dx, -dz/dy, 1) in the patch frame, turned into (east, north).
                const double len = std::sqrt(gr.dzdx * gr.dzdx + gr.dzdy * gr.dzdy + 1);
                const double nx = -gr.dzdx / len, ny = -gr.dzdy / len, nu = 1 / len;
                const double nE = nx * ax.xEast + ny * ax.yEast, nN = nx * ax.xNorth + ny * ax.yNorth;
                s.normalE.at<float>(r, c) = static_cast<float>(nE);
                s.normalN.at<float>(r, c) = static_cast<float>(nN);
                s.normalU.at<float>(r, c) = static_cast<float>(nu);
                s.skyView.at<float>(r, c) = static_cast<float>(0.5 * (1 + nu));
                // Orientation: slope and the azimuth the slope faces, bilinear between classes.
                const double slope = std::acos(std::clamp(nu, -1.0, 1.0)) * kRadToDeg;
                double aspect = std::atan2(nE, nN) * kRadToDeg;
                if (aspect < 0) aspect += 360;
                const double fs = std::clamp(slope / OrientationClasses::kSlopeStepDeg, 0.0, OrientationClasses::kSlopes - 1.0);
                const int s0 = std::min(static_cast<int>(fs), OrientationClasses::kSlopes - 2);
                const double ws = fs - s0;
                const double fa = aspect / (360.0 / OrientationClasses::kAspects);
                const int a0 = static_cast<int>(std::floor(fa));
                const double wa = fa - a0;
                const std::size_t i = static_cast<std::size_t>(r) * N + c;
                s.classes[i] = {static_cast<std::uint8_t>(OrientationClasses::id(s0, a0)),
                                static_cast<std::uint8_t>(OrientationClasses::id(s0, a0 + 1)),
                                static_cast<std::uint8_t>(OrientationClasses::id(s0 + 1, a0)),
                                static_cast<std::uint8_t>(OrientationClasses::id(s0 + 1, a0 + 1))};
                s.weights[i] = {static_cast<float>((1 - ws) * (1 - wa)), static_cast<float>((1 - ws) * wa),
                                static_cast<float>(ws * (1 - wa)), static_cast<float>(ws * wa)};
            }
        }
    });
    return s;
}

} // namespace sarsnap::core
