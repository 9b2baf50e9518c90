#include "NoiseHistogram.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace sarsnap::ui {

NoiseHistogram::NoiseHistogram(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(220, 110);
    setToolTip(tr("Histogram of the noise added to each pixel that got noise (grey bars, as a density) and the Rayleigh "
                  "density for the sigma in use (yellow)."));
}

void NoiseHistogram::setNoise(const cv::Mat& prenoise, const cv::Mat& noisy, double threshold, double sigma)
{
    density_.clear();
    samples_ = 0;
    mean_ = 0;
    sigma_ = sigma;
    if (prenoise.empty() || noisy.empty() || prenoise.size() != noisy.size() || prenoise.type() != CV_32F || noisy.type() != CV_32F) {
        update();
        return;
    }
    // Up to 5 sigma (the Rayleigh tail beyond holds 4e-6 of the mass), 60 bins.
    const double top = std::max(1.0, 5.0 * sigma);
    const int bins = 60;
    binWidth_ = top / bins;
    std::vector<double> h(bins, 0.0);
    double sum = 0;
    for (int r = 0; r < prenoise.rows; ++r) {
        const float* a = prenoise.ptr<float>(r);
        const float* b = noisy.ptr<float>(r);
        for (int c = 0; c < prenoise.cols; ++c) {
            if (!(a[c] >= threshold)) continue;
            const double d = double(b[c]) - double(a[c]);
            ++samples_;
            sum += d;
            const int i = static_cast<int>(d / binWidth_);
            if (i >= 0 && i < bins) h[static_cast<std::size_t>(i)] += 1;
        }
    }
    if (samples_ > 0) {
        mean_ = sum / static_cast<double>(samples_);
        for (double& x : h) x /= static_cast<double>(samples_) * binWidth_;
        density_ = h;
    }
    update();
}

double NoiseHistogram::rayleighDensity(double x) const
{
    if (!(sigma_ > 0) || x < 0) return 0;
    return x / (sigma_ * sigma_) * std::exp(-x * x / (2 * sigma_ * sigma_));
}

void NoiseHistogram::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 42, 46));
    const QRectF a = QRectF(rect()).adjusted(8, 8, -8, -22);
    p.setPen(QColor(200, 200, 200));
    if (density_.empty()) {
        p.drawText(a, Qt::AlignCenter, sigma_ > 0 ? tr("no pixel got noise") : tr("no noise (sigma 0)"));
        return;
    }
    const double peakR = sigma_ > 0 ? 1.0 / sigma_ * std::exp(-0.5) : 0.0; // the density's maximum, at x = sigma
    const double peak = std::max(peakR, *std::max_element(density_.begin(), density_.end())) * 1.1;
    const double bw = a.width() / static_cast<double>(density_.size());
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(150, 150, 160));
    for (std::size_t i = 0; i < density_.size(); ++i) {
        const double h = density_[i] / peak * a.height();
        p.drawRect(QRectF(a.left() + static_cast<double>(i) * bw, a.bottom() - h, std::max(1.0, bw - 1), h));
    }
    p.setRenderHint(QPainter::Antialiasing);
    if (sigma_ > 0) {
        QPainterPath path;
        const double xMax = binWidth_ * static_cast<double>(density_.size());
        for (int k = 0; k <= 200; ++k) {
            const double x = xMax * k / 200;
            const QPointF pt(a.left() + a.width() * k / 200, a.bottom() - rayleighDensity(x) / peak * a.height());
            if (k == 0) path.moveTo(pt);
            else path.lineTo(pt);
        }
        p.setPen(QPen(QColor(250, 200, 70), 2));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
    }
    p.setPen(QColor(200, 200, 200));
    p.drawText(QRectF(a.left(), a.bottom() + 3, a.width(), 18), Qt::AlignLeft,
               tr("0 .. %1 grey levels; %2 pixels, mean %3 (Rayleigh: %4)")
                   .arg(binWidth_ * static_cast<double>(density_.size()), 0, 'f', 0)
                   .arg(samples_)
                   .arg(mean_, 0, 'f', 2)
                   .arg(1.2533 * sigma_, 0, 'f', 2));
}

} // namespace sarsnap::ui
