#include "sensors/VisualView.h"

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

namespace {
double srgbToLinear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double linearToSrgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }
} // namespace

cv::Mat renderVisual(const SensorSurface& s, const std::vector<std::array<unsigned char, 3>>& slotColours, const cv::Mat& sunLit,
                     const SunState& sun)
{
    const int N = s.normalU.rows;
    cv::Mat out(N, N, CV_8UC3);
    // Linear colours per slot (B, G, R) and the sRGB encoding as a table over linear 0..1.
    std::vector<std::array<float, 3>> lin(slotColours.size());
    for (std::size_t i = 0; i < slotColours.size(); ++i)
        for (int k = 0; k < 3; ++k) lin[i][2 - k] = static_cast<float>(srgbToLinear(slotColours[i][k] / 255.0));
    constexpr int kEnc = 4096;
    std::vector<std::uint8_t> enc(kEnc + 1);
    for (int i = 0; i <= kEnc; ++i) enc[i] = static_cast<std::uint8_t>(std::lround(255 * linearToSrgb(static_cast<double>(i) / kEnc)));
    const double el = sun.position.elevationDeg * 3.14159265358979323846 / 180.0,
                 az = sun.position.azimuthDeg * 3.14159265358979323846 / 180.0;
    const float sE = static_cast<float>(std::cos(el) * std::sin(az)), sN = static_cast<float>(std::cos(el) * std::cos(az)),
                sU = static_cast<float>(std::sin(el));
    const bool up = sun.position.elevationDeg > 0;
    const float beam = static_cast<float>(sun.irradiance.directNormalWm2 / kVisualReferenceWm2);
    const float diffuse = static_cast<float>(sun.irradiance.diffuseHorizontalWm2 / kVisualReferenceWm2);
    const float ground = static_cast<float>(0.2 * sun.irradiance.globalHorizontalWm2 / kVisualReferenceWm2);
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            const float* nE = s.normalE.ptr<float>(r);
            const float* nN = s.normalN.ptr<float>(r);
            const float* nU = s.normalU.ptr<float>(r);
            const float* sky = s.skyView.ptr<float>(r);
            const std::uint16_t* slot = s.slot.ptr<std::uint16_t>(r);
            const std::uint8_t* lit = sunLit.ptr<std::uint8_t>(r);
            cv::Vec3b* o = out.ptr<cv::Vec3b>(r);
            for (int c = 0; c < N; ++c) {
                const float cosI = up && lit[c] ? std::max(0.f, nE[c] * sE + nN[c] * sN + nU[c] * sU) : 0.f;
                const float e = beam * cosI + diffuse * sky[c] + ground * (1 - sky[c]) + static_cast<float>(kVisualNightFloor);
                const auto& col = lin[slot[c]];
                for (int k = 0; k < 3; ++k) o[c][k] = enc[static_cast<int>(std::min(1.f, col[k] * e) * kEnc + 0.5f)];
            }
        }
    });
    return out;
}

} // namespace sarsnap::core
