#pragma once
// The SAR display: one 8-bit layer of a snapshot, line of sight up, with zoom (wheel, +/-) and
// pan (drag), the receiver-gain LUT applied live (never re-simulates: a LUT on the stored 8-bit
// image, well inside one frame at 1024 x 1024) and the pixel under the cursor reported.
#include <QImage>
#include <QWidget>

#include <opencv2/core.hpp>

namespace sarsnap::ui {

class SarView : public QWidget {
    Q_OBJECT
public:
    explicit SarView(QWidget* parent = nullptr);

    /// The 8-bit layer to show (CV_8U). `applyGain`: the receiver gain acts on it (the final
    /// image); other layers are shown as they are.
    void setLayer(const cv::Mat& image8, bool applyGain);
    void setGain(double slope, double intercept);
    double gainSlope() const { return slope_; }
    double gainIntercept() const { return intercept_; }
    /// What is on screen: the layer after the gain LUT (Format_Grayscale8).
    const QImage& displayed() const { return shown_; }
    bool hasImage() const { return !shown_.isNull(); }
    void resetView();

signals:
    void cursorOverPixel(int row, int col); ///< -1, -1 when off the image
    void gainChanged(double slope, double intercept);

protected:
    void paintEvent(QPaintEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void keyPressEvent(QKeyEvent*) override;

private:
    void refresh();
    QRectF imageRect() const;
    cv::Mat layer_;
    bool gainApplies_ = true;
    double slope_ = 1.0, intercept_ = 0.0;
    QImage shown_;
    double zoom_ = 1.0; ///< relative to fit-to-window
    QPointF pan_;       ///< widget pixels
    QPointF last_;
};

} // namespace sarsnap::ui
