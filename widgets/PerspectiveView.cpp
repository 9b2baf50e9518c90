#include "PerspectiveView.h"
#include "PerspectiveViewGl.h"

#include "base/Error.h"

#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <cmath>

namespace sarsnap::ui {

PerspectiveView::PerspectiveView(QWidget* parent, Hosting hosting) : QWidget(parent)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setToolTip(tr("Left drag: orbit about the patch; wheel: closer or farther"));
    samples_ = 4; // as the PNGs of sarsnap-cli render
    QString why;
    const bool gl = hosting == Hosting::OpenGLWidget || (hosting == Hosting::Auto && PerspectiveViewGl::available(&why));
    if (gl) {
        hosting_ = Hosting::OpenGLWidget;
        auto* layout = new QVBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        // The OpenGL child is made when the view is first shown (showEvent): a QOpenGLWidget turns
        // its whole window to OpenGL composition, which under software OpenGL made every repaint
        // of the main window slow (test_mainwindow) while the tab was not even open.
    } else {
        hosting_ = Hosting::Readback;
        whyReadback_ = why;
        setAttribute(Qt::WA_OpaquePaintEvent);
    }
}

void PerspectiveView::showEvent(QShowEvent* e)
{
    QWidget::showEvent(e);
    if (hosting_ != Hosting::OpenGLWidget || gl_) return;
    gl_ = new PerspectiveViewGl(scene_, this);
    gl_->setMultiSamples(samples_);
    // The mouse belongs to this view (tests and the panel talk to it), the child only draws.
    gl_->setAttribute(Qt::WA_TransparentForMouseEvents);
    layout()->addWidget(gl_);
    gl_->show();
}

PerspectiveView::~PerspectiveView()
{
    // The GL child lets VTK's GL objects go while the scene (a member, destroyed before the
    // children) is still there.
    delete gl_;
    gl_ = nullptr;
    window_.reset();
}

QString PerspectiveView::hostingDescription() const
{
    if (hosting_ == Hosting::OpenGLWidget) {
        const QString r = gl_ ? gl_->rendererDescription() : QString();
        return r.isEmpty() ? tr("Drawn by VTK in an OpenGL widget") : tr("Drawn by VTK in an OpenGL widget (%1)").arg(r);
    }
    return whyReadback_.isEmpty() ? tr("Drawn by VTK offscreen and read back (no OpenGL widget)")
                                  : tr("Drawn by VTK offscreen and read back: no OpenGL widget (%1)").arg(whyReadback_);
}

void PerspectiveView::setMultiSamples(int samples)
{
    samples_ = samples;
    if (gl_) gl_->setMultiSamples(samples);
    update();
}

QImage PerspectiveView::grabReadback()
{
    const double dpr = devicePixelRatioF();
    const QSize size(std::max(64, static_cast<int>(std::lround(width() * dpr))),
                     std::max(64, static_cast<int>(std::lround(height() * dpr))));
    try {
        if (!window_ || size != windowSize_ || samples_ != windowSamples_) {
            window_.reset();
            window_ = std::make_unique<OffscreenWindow>(scene_, size.width(), size.height(), samples_);
            windowSize_ = size;
            windowSamples_ = samples_;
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

QImage PerspectiveView::grabView()
{
    if (!scene_.built()) return {};
    if (gl_) {
        // Renders a frame into the widget's framebuffer object and reads it (alpha is 1).
        QImage img = gl_->grabFramebuffer();
        return img.convertToFormat(QImage::Format_RGB888);
    }
    return grabReadback();
}

void PerspectiveView::paintEvent(QPaintEvent*)
{
    if (hosting_ == Hosting::OpenGLWidget) return; // the child covers the view
    QPainter p(this);
    const QImage frame = scene_.built() ? grabReadback() : QImage();
    if (frame.isNull()) {
        p.fillRect(rect(), palette().window());
        p.drawText(rect(), Qt::AlignCenter, scene_.built() ? tr("No OpenGL display for the view") : tr("No scene yet"));
        return;
    }
    p.drawImage(QPointF(0, 0), frame);
}

void PerspectiveView::redraw()
{
    if (gl_) gl_->update();
    else update();
}

void PerspectiveView::setScene(const OtwInputs& inputs, const DrapeImage* drape)
{
    // The old scene's GL objects are let go in the context that holds them.
    if (gl_) gl_->withContext([&] { scene_.build(inputs, drape); });
    else scene_.build(inputs, drape);
    redraw();
    emit cameraMoved();
}

void PerspectiveView::returnToOwnship()
{
    if (!scene_.built()) return;
    scene_.resetToOwnship();
    redraw();
    emit cameraMoved();
}

void PerspectiveView::orbit(double azimuthDeg, double elevationDeg)
{
    if (!scene_.built()) return;
    scene_.orbit(azimuthDeg, elevationDeg);
    redraw();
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
    redraw();
    emit cameraMoved();
}

} // namespace sarsnap::ui
