#include "TargetImageView.h"

#include "sar/Gain.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>

namespace sarsnap::ui {

TargetImageView::TargetImageView(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(320, 320);
    setFocusPolicy(Qt::StrongFocus);
    setCursor(Qt::CrossCursor);
}

void TargetImageView::setImage(const cv::Mat& image8)
{
    image_ = image8.clone();
    answer_.reset();
    truth_.reset();
    zoom_ = 1;
    centre_ = QPointF(image_.cols / 2.0, image_.rows / 2.0);
    refresh();
}

void TargetImageView::clear()
{
    image_ = cv::Mat();
    shown_ = QImage();
    answer_.reset();
    truth_.reset();
    update();
}

void TargetImageView::setGain(double slope, double intercept)
{
    slope_ = slope;
    intercept_ = intercept;
    refresh();
}

void TargetImageView::setZoom(double zoom)
{
    zoom_ = std::clamp(zoom, 1.0, 16.0);
    update();
}

void TargetImageView::clearAnswer()
{
    answer_.reset();
    update();
}

void TargetImageView::setTruth(std::optional<QPointF> truth)
{
    truth_ = truth;
    update();
}

void TargetImageView::refresh()
{
    if (image_.empty()) {
        shown_ = QImage();
    } else {
        const cv::Mat g = core::applyGain(image_, slope_, intercept_);
        shown_ = QImage(g.data, g.cols, g.rows, static_cast<int>(g.step), QImage::Format_Grayscale8).copy();
    }
    update();
}

double TargetImageView::scale() const
{
    if (image_.empty()) return 1;
    return std::min(width() / static_cast<double>(image_.cols), height() / static_cast<double>(image_.rows)) * zoom_;
}

QPointF TargetImageView::toWidget(QPointF image) const { return QPointF(width() / 2.0, height() / 2.0) + (image - centre_) * scale(); }

QPointF TargetImageView::toImage(QPointF widget) const { return centre_ + (widget - QPointF(width() / 2.0, height() / 2.0)) / scale(); }

void TargetImageView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(96, 96, 96));
    if (shown_.isNull()) return;
    const QRectF target(toWidget(QPointF(0, 0)), toWidget(QPointF(image_.cols, image_.rows)));
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    p.drawImage(target, shown_);
    p.setRenderHint(QPainter::Antialiasing);
    if (truth_) {
        const QPointF t = toWidget(*truth_);
        p.setPen(QPen(Qt::black, 4));
        p.drawEllipse(t, 10, 10);
        p.setPen(QPen(QColor(60, 255, 90), 2));
        p.drawEllipse(t, 10, 10);
    }
    if (answer_) {
        const QPointF a = toWidget(*answer_);
        for (auto [w, c] : {std::pair{4.0, QColor(Qt::black)}, std::pair{2.0, QColor(0, 230, 255)}}) {
            p.setPen(QPen(c, w));
            p.drawLine(a - QPointF(9, 0), a + QPointF(9, 0));
            p.drawLine(a - QPointF(0, 9), a + QPointF(0, 9));
        }
    }
}

void TargetImageView::wheelEvent(QWheelEvent* e)
{
    if (image_.empty()) return;
    const QPointF at = e->position(), before = toImage(at);
    zoom_ = std::clamp(zoom_ * (e->angleDelta().y() > 0 ? 1.25 : 0.8), 1.0, 16.0);
    centre_ += before - toImage(at); // the point under the cursor stays put
    update();
}

void TargetImageView::mousePressEvent(QMouseEvent* e)
{
    lastMouse_ = e->position();
    if (e->button() == Qt::LeftButton && !image_.empty()) {
        const QPointF a = toImage(e->position());
        if (a.x() < 0 || a.y() < 0 || a.x() > image_.cols || a.y() > image_.rows) return;
        answer_ = a;
        update();
        emit answerChanged(a);
    }
}

void TargetImageView::mouseMoveEvent(QMouseEvent* e)
{
    if (e->buttons() & Qt::RightButton) {
        centre_ -= (e->position() - lastMouse_) / scale();
        lastMouse_ = e->position();
        update();
    }
}

} // namespace sarsnap::ui
