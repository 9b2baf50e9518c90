#include "PerspectiveView.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

namespace sarsnap::ui {

namespace {

/// VTK asks "make current" and "is current" of a window whose context it does not own; Qt's
/// context is the answer (VTK may release textures and buffers outside paintGL, e.g. when the
/// scene is rebuilt).
void makeCurrent(vtkObject*, unsigned long, void* clientData, void*)
{
    static_cast<PerspectiveView*>(clientData)->makeCurrent();
}

void isCurrent(vtkObject*, unsigned long, void* clientData, void* callData)
{
    auto* view = static_cast<PerspectiveView*>(clientData);
    *static_cast<bool*>(callData) = view->context() && QOpenGLContext::currentContext() == view->context();
}

} // namespace

PerspectiveView::PerspectiveView(QWidget* parent) : QOpenGLWidget(parent)
{
    // VTK 9.1's OpenGL2 backend needs a 3.2 core profile with a depth buffer.
    QSurfaceFormat f;
    f.setRenderableType(QSurfaceFormat::OpenGL);
    f.setVersion(3, 2);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8);
    f.setSamples(4);
    setFormat(f);
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setToolTip(tr("Left drag: orbit about the patch; wheel: closer or farther"));

    window_ = vtkGenericOpenGLRenderWindow::New();
    window_->SetOwnContext(false);
    window_->SetReadyForRendering(false);
    window_->SetFrameBlitModeToBlitToCurrent();
    window_->SetMultiSamples(0); // Qt's framebuffer carries the samples
    window_->AddRenderer(scene_.renderer());
    vtkNew<vtkCallbackCommand> mc;
    mc->SetCallback(makeCurrent);
    mc->SetClientData(this);
    window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, mc);
    vtkNew<vtkCallbackCommand> ic;
    ic->SetCallback(isCurrent);
    ic->SetClientData(this);
    window_->AddObserver(vtkCommand::WindowIsCurrentEvent, ic);
}

PerspectiveView::~PerspectiveView()
{
    // GPU resources go with Qt's context, which must be current while VTK lets them go.
    makeCurrent();
    window_->RemoveRenderer(scene_.renderer());
    window_->Finalize();
    window_->RemoveAllObservers();
    window_->Delete();
    doneCurrent();
}

void PerspectiveView::initializeGL()
{
    window_->SetIsCurrent(true);
    window_->OpenGLInitContext();
    initialised_ = true;
}

void PerspectiveView::resizeGL(int w, int h)
{
    const double dpr = devicePixelRatioF();
    window_->SetSize(static_cast<int>(std::lround(w * dpr)), static_cast<int>(std::lround(h * dpr)));
}

void PerspectiveView::paintGL()
{
    if (!initialised_) return;
    const double dpr = devicePixelRatioF();
    window_->SetSize(static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr)));
    window_->SetIsCurrent(true);
    scene_.updateMarker();
    window_->SetReadyForRendering(true);
    window_->Render();
    window_->SetReadyForRendering(false);
}

void PerspectiveView::setScene(const OtwInputs& inputs, const DrapeImage* drape)
{
    makeCurrent();
    scene_.build(inputs, drape);
    doneCurrent();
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
