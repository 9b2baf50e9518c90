#pragma once
// The noise actually added by the noise stage against the law it should follow: the histogram
// of (after noise - before noise) over the pixels that got noise (pre-noise intensity at or
// above the threshold), as a density, with the Rayleigh density x / sigma^2 exp(-x^2 / 2 sigma^2)
// drawn over it.
#include <QWidget>

#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::ui {

class NoiseHistogram : public QWidget {
    Q_OBJECT
public:
    explicit NoiseHistogram(QWidget* parent = nullptr);
    /// CV_32F images before and after noise (sim_core Snapshot::prenoise and ::noisy), the
    /// threshold and sigma used (grey levels). Empty images: nothing to show.
    void setNoise(const cv::Mat& prenoise, const cv::Mat& noisy, double threshold, double sigma);
    /// Bin width (grey levels) and the density per bin (sums to 1 over the bins times the width).
    double binWidth() const { return binWidth_; }
    const std::vector<double>& density() const { return density_; }
    /// Pixels that got noise, and the mean of the noise added there.
    long long samples() const { return samples_; }
    double mean() const { return mean_; }
    /// The Rayleigh density at x for the sigma shown.
    double rayleighDensity(double x) const;
    QSize sizeHint() const override { return {300, 140}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::vector<double> density_;
    double binWidth_ = 1, sigma_ = 0, mean_ = 0;
    long long samples_ = 0;
};

} // namespace sarsnap::ui
