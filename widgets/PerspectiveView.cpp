#include "PerspectiveView.h"

#include "base/Error.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace sarsnap::ui {

PerspectiveView::PerspectiveView(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Left drag: orbit about the patch; wheel: closer or farther"));
}

PerspectiveView::~PerspectiveView() = default;

QImage PerspectiveView::grabView()
{
    if (!scene_.built()) return {};
    const double dpr = devicePixelRatioF();
    const QSize size(std::max(64, static_cast<int>(std::lround(width() * dpr))), std::max(64, static_cast<int>(std::lround(height() * dpr))));
    try {
        if (!window_ || size != windowSize_) {
            window_.reset();
            window_ = std::make_unique<OffscreenWindow>(scene_, size.width(), size.height());
            windowSize_ = size;
        }
        const cv::Mat rgb = window_->grab();
        QImage img(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888);
        QImage out = img.copy();
        out.setDevicePixelRatio(dpr);
        return out;
    } catch (const core::InputError&) {
        return {}; // no display: paintEvent says so
    }
}

void PerspectiveView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    const QImage frame = grabView();
    if (frame.isNull()) {
        p.fillRect(rect(), palette().window());
        p.drawText(rect(), Qt::AlignCenter, scene_.built() ? tr("No OpenGL display for the view") : tr("No scene yet"));
        return;
    }
    p.drawImage(QPointF(0, 0), frame);
}

void PerspectiveView::setScene(const OtwInputs& inputs, const DrapeImage* drape)
{
    scene_.build(inputs, drape);
    update();
    emit cameraMoved();
}

void PerspectiveView::returnToOwnship()
{
    if (!scene_.built()) return;
    scene_.resetToOwnship();
    update();
    emit cameraMoved();
}

void PerspectiveView::orbit(double azimuthDeg, double elevationDeg)
{
    if (!scene_.built()) return;
    scene_.orbit(azimuthDeg, elevationDeg);
    update();
    emit cameraMoved();
}

void PerspectiveView::mousePressEvent(QMouseEvent* e) { last_ = e->position().toPoint(); }

void PerspectiveView::mouseMoveEvent(QMouseEvent* e)
{
    if (!(e->buttons() & Qt::LeftButton)) return;
    const QPoint p = e->position().toPoint();
    const QPoint d = p - last_;
    last_ = p;
    // A drag across the whole view turns the camera half way round the patch.
    orbit(-180.0 * d.x() / std::max(1, width()), 90.0 * d.y() / std::max(1, height()));
}

void PerspectiveView::wheelEvent(QWheelEvent* e)
{
    if (!scene_.built()) return;
    scene_.dolly(std::pow(1.1, e->angleDelta().y() / 120.0));
    update();
    emit cameraMoved();
}

} // namespace sarsnap::ui
