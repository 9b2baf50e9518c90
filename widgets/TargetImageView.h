#pragma once
// The trainee's image for the navigation-update task: the SAR image with the display gain, zoom
// (wheel about the cursor, or setZoom) and pan (right drag); a left click marks the answer (a
// cyan cross), and the instructor's view can add the truth (a green ring). Image coordinates are
// fractional pixels with the top-left corner at (0, 0), so pixel (row, col) has its centre at
// (col + 0.5, row + 0.5), as sim_core's PatchGeometry::pixelToLatLon takes them.
#include <QImage>
#include <QWidget>

#include <opencv2/core.hpp>

#include <optional>

namespace sarsnap::ui {

class TargetImageView : public QWidget {
    Q_OBJECT
public:
    explicit TargetImageView(QWidget* parent = nullptr);

    /// The 8-bit image (CV_8U); clears the answer and the truth; zoom back to fit.
    void setImage(const cv::Mat& image8);
    void clear();
    bool hasImage() const { return !image_.empty(); }
    /// The receiver's gain (sar/Gain.h), applied to what is shown only.
    void setGain(double slope, double intercept);
    double gainSlope() const { return slope_; }
    double gainIntercept() const { return intercept_; }
    /// Zoom relative to fit-to-widget (1..16), about the widget's centre.
    void setZoom(double zoom);
    double zoom() const { return zoom_; }

    /// The answer marked (image coordinates), if any.
    std::optional<QPointF> answer() const { return answer_; }
    void clearAnswer();
    /// Shows a mark at `image` as the answer (the instructor's review), without emitting.
    void setAnswerMark(QPointF image)
    {
        answer_ = image;
        update();
    }
    /// The truth to show (instructor only), or none.
    void setTruth(std::optional<QPointF> truth);

    /// Widget <-> image coordinates in the current view.
    QPointF toWidget(QPointF image) const;
    QPointF toImage(QPointF widget) const;

signals:
    void answerChanged(QPointF image);

protected:
    void paintEvent(QPaintEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;

private:
    double scale() const; ///< widget pixels per image pixel
    void refresh();
    cv::Mat image_;
    QImage shown_;
    double slope_ = 1, intercept_ = 0, zoom_ = 1;
    QPointF centre_; ///< image coordinates at the widget's centre
    std::optional<QPointF> answer_, truth_;
    QPointF lastMouse_;
};

} // namespace sarsnap::ui
