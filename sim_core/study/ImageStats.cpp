#include "study/ImageStats.h"

#include "base/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sarsnap::core {

ImageStats imageStats(const cv::Mat& image, const cv::Mat& shadowMask)
{
    if (image.type() != CV_8UC1) throw InputError("image statistics: need an 8-bit single-channel image");
    if (!shadowMask.empty() && (shadowMask.size() != image.size() || shadowMask.type() != CV_8UC1))
        throw InputError("image statistics: the shadow mask must be 8-bit and the image's size");
    ImageStats st;
    st.pixels = static_cast<long long>(image.total());
    long long shadow = 0;
    for (int r = 0; r < image.rows; ++r) {
        const std::uint8_t* row = image.ptr<std::uint8_t>(r);
        for (int c = 0; c < image.cols; ++c) ++st.histogram[row[c]];
        if (!shadowMask.empty()) {
            const std::uint8_t* m = shadowMask.ptr<std::uint8_t>(r);
            for (int c = 0; c < image.cols; ++c) shadow += m[c] == 0;
        }
    }
    // From the histogram: exact sums in integers, then one division.
    long double sum = 0, sum2 = 0;
    for (int v = 0; v < 256; ++v) {
        sum += static_cast<long double>(st.histogram[v]) * v;
        sum2 += static_cast<long double>(st.histogram[v]) * v * v;
    }
    if (st.pixels > 0) {
        const long double n = static_cast<long double>(st.pixels);
        st.mean = static_cast<double>(sum / n);
        st.stdDev = std::sqrt(std::max(0.0, static_cast<double>(sum2 / n - (sum / n) * (sum / n))));
        st.saturatedFraction = static_cast<double>(st.histogram[255]) / st.pixels;
        st.shadowFraction = shadowMask.empty() ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(shadow) / st.pixels;
    } else {
        st.shadowFraction = std::numeric_limits<double>::quiet_NaN();
    }
    return st;
}

ImageStats snapshotStats(const Snapshot& s) { return imageStats(s.displayed(), s.shadows ? s.shadows->mask : cv::Mat()); }

namespace {

cv::Mat differenceOf(const cv::Mat& a, const cv::Mat& b)
{
    if (a.size() != b.size() || a.channels() != 1 || b.channels() != 1)
        throw InputError("image difference: need two single-channel images of one size (got " + std::to_string(a.cols) + "x" +
                         std::to_string(a.rows) + " and " + std::to_string(b.cols) + "x" + std::to_string(b.rows) + ")");
    cv::Mat fa, fb;
    a.convertTo(fa, CV_64F);
    b.convertTo(fb, CV_64F);
    return fb - fa;
}

} // namespace

ImageDifference imageDifference(const cv::Mat& a, const cv::Mat& b, double tolerance)
{
    const cv::Mat d = differenceOf(a, b);
    ImageDifference out;
    out.pixels = static_cast<long long>(d.total());
    if (out.pixels == 0) return out;
    double sum2 = 0, maxAbs = 0;
    long long changed = 0;
    for (int r = 0; r < d.rows; ++r) {
        const double* row = d.ptr<double>(r);
        for (int c = 0; c < d.cols; ++c) {
            const double v = std::abs(row[c]);
            sum2 += v * v;
            maxAbs = std::max(maxAbs, v);
            changed += v > tolerance;
        }
    }
    out.rmse = std::sqrt(sum2 / out.pixels);
    out.maxAbs = maxAbs;
    out.changedFraction = static_cast<double>(changed) / out.pixels;
    return out;
}

cv::Vec3b divergingColour(double t)
{
    t = std::clamp(t, -1.0, 1.0);
    const auto fade = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - std::abs(t))));
    // BGR: towards blue below 0, towards red above.
    if (t < 0) return {255, fade, fade};
    return {fade, fade, 255};
}

cv::Mat differenceImage(const cv::Mat& a, const cv::Mat& b, double limit)
{
    const cv::Mat d = differenceOf(a, b);
    if (limit <= 0) {
        double lo = 0, hi = 0;
        if (!d.empty()) cv::minMaxLoc(d, &lo, &hi);
        limit = std::max({1.0, std::abs(lo), std::abs(hi)});
    }
    cv::Mat out(d.size(), CV_8UC3);
    for (int r = 0; r < d.rows; ++r) {
        const double* row = d.ptr<double>(r);
        cv::Vec3b* o = out.ptr<cv::Vec3b>(r);
        for (int c = 0; c < d.cols; ++c) o[c] = divergingColour(row[c] / limit);
    }
    return out;
}

} // namespace sarsnap::core
