#include "sensors/IrView.h"

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

IrImage renderIr(const SensorSurface& s, const ThermalTables& tables, const std::vector<ThermalMaterial>& slotMaterials,
                 const cv::Mat& sunLit, const SunState& sun, const BandRadianceTable& band)
{
    const int N = s.normalU.rows;
    IrImage im;
    im.surfaceK.create(N, N, CV_32F);
    im.radiance.create(N, N, CV_32F);
    const std::vector<float> now = tables.slice(sun.secondsIntoDay);
    const double skyBand = sun.skyEmissivity * band(sun.airK);
    std::vector<float> eps(slotMaterials.size());
    for (std::size_t i = 0; i < eps.size(); ++i) eps[i] = static_cast<float>(slotMaterials[i].emissivity);
    constexpr int K = OrientationClasses::kCount;
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            const std::uint16_t* slot = s.slot.ptr<std::uint16_t>(r);
            const std::uint8_t* lit = sunLit.ptr<std::uint8_t>(r);
            float* tk = im.surfaceK.ptr<float>(r);
            float* rad = im.radiance.ptr<float>(r);
            for (int c = 0; c < N; ++c) {
                const std::size_t i = static_cast<std::size_t>(r) * N + c;
                const auto& cl = s.classes[i];
                const auto& w = s.weights[i];
                const float* base = &now[static_cast<std::size_t>(slot[c]) * K * 2 + (lit[c] ? 1 : 0)];
                const float t = w[0] * base[cl[0] * 2] + w[1] * base[cl[1] * 2] + w[2] * base[cl[2] * 2] + w[3] * base[cl[3] * 2];
                tk[c] = t;
                const float e = eps[slot[c]];
                rad[c] = static_cast<float>(e * band(t) + (1 - e) * skyBand);
            }
        }
    });
    return im;
}

void autoLevelGain(const cv::Mat& values, double& level, double& gain)
{
    std::vector<float> v;
    v.reserve(values.total() / 16 + 1);
    for (int r = 0; r < values.rows; r += 4)
        for (int c = 0; c < values.cols; c += 4) v.push_back(values.at<float>(r, c));
    if (v.empty()) {
        level = 0;
        gain = 1;
        return;
    }
    auto pct = [&](double p) {
        const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1)));
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
        return static_cast<double>(v[k]);
    };
    const double lo = pct(0.01), hi = pct(0.99);
    level = 0.5 * (lo + hi);
    gain = hi > lo ? 255.0 / (hi - lo) : 1.0;
}

cv::Mat irDisplay(const cv::Mat& values, IrPalette palette, double level, double gain)
{
    cv::Mat out(values.rows, values.cols, CV_8U);
    for (int r = 0; r < values.rows; ++r) {
        const float* v = values.ptr<float>(r);
        std::uint8_t* o = out.ptr<std::uint8_t>(r);
        for (int c = 0; c < values.cols; ++c) {
            const double g = std::clamp(127.5 + gain * (v[c] - level), 0.0, 255.0);
            const int q = static_cast<int>(std::lround(g));
            o[c] = static_cast<std::uint8_t>(palette == IrPalette::WhiteHot ? q : 255 - q);
        }
    }
    return out;
}

} // namespace sarsnap::core
