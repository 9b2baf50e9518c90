#include "PerspectiveViewGl.h"

#include "OtwScene.h"

// VTK's GL loader first (its glew refuses to follow gl.h), then Qt's GL classes.
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>

#include <cmath>

namespace sarsnap::ui {

QSurfaceFormat PerspectiveViewGl::surfaceFormat()
{
    QSurfaceFormat f;
    f.setRenderableType(QSurfaceFormat::OpenGL);
    f.setVersion(3, 2); // VTK 9.1's OpenGL2 backend needs 3.2
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    f.setRedBufferSize(8);
    f.setGreenBufferSize(8);
    f.setBlueBufferSize(8);
    f.setAlphaBufferSize(8);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8);
    // Never in Qt's framebuffer: with samples there the frames came out black under Mesa; VTK's own
    // framebuffer object carries them (setMultiSamples).
    f.setSamples(0);
    return f;
}

bool PerspectiveViewGl::available(QString* why)
{
    static int state = -1; // -1 not probed, 0 no, 1 yes
    static QString reason;
    if (state < 0) {
        const QString platform = QGuiApplication::platformName();
        if (qEnvironmentVariableIsSet("SARSNAP_OTW_READBACK")) {
            reason = QStringLiteral("SARSNAP_OTW_READBACK is set");
            state = 0;
        } else if (platform == "offscreen" || platform == "minimal" || platform == "vnc" || platform == "linuxfb") {
            // These make GL contexts (offscreen does, with GLX) but cannot compose a QOpenGLWidget.
            reason = QStringLiteral("the Qt platform '%1' has no OpenGL widgets").arg(platform);
            state = 0;
        } else {
            QOpenGLContext ctx;
            ctx.setFormat(surfaceFormat());
            QOffscreenSurface surface;
            surface.setFormat(surfaceFormat());
            surface.create();
            if (!ctx.create()) {
                reason = QStringLiteral("no OpenGL context can be made on this display");
                state = 0;
            } else if (!ctx.makeCurrent(&surface)) {
                reason = QStringLiteral("the OpenGL context cannot be made current");
                state = 0;
            } else {
                const auto v = ctx.format().version();
                if (v < qMakePair(3, 2)) {
                    reason = QStringLiteral("OpenGL %1.%2 only; VTK needs 3.2").arg(v.first).arg(v.second);
                    state = 0;
                } else {
                    state = 1;
                }
                ctx.doneCurrent();
            }
        }
    }
    if (why) *why = reason;
    return state == 1;
}

namespace {

struct Observers {
    // Qt's context on its own surface, as QVTKRenderWindowAdapter does: not the widget's
    // makeCurrent(), which also binds the widget's framebuffer object behind the back of VTK's
    // state cache (VTK would then attach its own render targets to Qt's framebuffer and draw there).
    static void makeCurrent(vtkObject*, unsigned long, void* view, void*)
    {
        QOpenGLContext* c = static_cast<PerspectiveViewGl*>(view)->context();
        if (c && QOpenGLContext::currentContext() != c) c->makeCurrent(c->surface());
    }
    static void isCurrent(vtkObject*, unsigned long, void* view, void* callData)
    {
        auto* v = static_cast<PerspectiveViewGl*>(view);
        QOpenGLContext* c = QOpenGLContext::currentContext();
        *static_cast<bool*>(callData) = c && c == v->context();
    }
};

} // namespace

PerspectiveViewGl::PerspectiveViewGl(OtwScene& scene, QWidget* parent) : QOpenGLWidget(parent), scene_(scene)
{
    setFormat(surfaceFormat());
    // Every frame is rendered whole (VTK clears); Qt need not keep the old one.
    setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
    window_ = vtkGenericOpenGLRenderWindow::New();
    window_->SetOwnContext(false);
    window_->SetReadyForRendering(false); // until initializeGL
    window_->SetFrameBlitModeToNoBlit();  // paintGL blits into Qt's framebuffer object
    window_->SetMultiSamples(0);
    window_->SetForceMaximumHardwareLineWidth(1);
    window_->AddRenderer(scene_.renderer());
    vtkNew<vtkCallbackCommand> mc;
    mc->SetCallback(Observers::makeCurrent);
    mc->SetClientData(this);
    window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, mc);
    vtkNew<vtkCallbackCommand> ic;
    ic->SetCallback(Observers::isCurrent);
    ic->SetClientData(this);
    window_->AddObserver(vtkCommand::WindowIsCurrentEvent, ic);
    vtkNew<vtkCallbackCommand> fr;
    fr->SetCallback([](vtkObject*, unsigned long, void* view, void*) {
        // A frame VTK finished outside paintGL (it renders only there here): show it.
        auto* v = static_cast<PerspectiveViewGl*>(view);
        if (!v->inPaint_) v->update();
    });
    fr->SetClientData(this);
    window_->AddObserver(vtkCommand::WindowFrameEvent, fr);
}

PerspectiveViewGl::~PerspectiveViewGl()
{
    // QOpenGLWidget's destructor (after this one) destroys the context, whose aboutToBeDestroyed
    // would still reach the lambda of initializeGL: Qt drops a connection with its context object
    // only in ~QObject, later still, so the lambda ran on the destroyed PerspectiveViewGl
    // (UBSan: member call on an object that is by then a QOpenGLWidget, test_perspective).
    // This destructor releases VTK's GL objects itself.
    disconnect(contextGone_);
    // GL objects go with Qt's context, which must be current while VTK lets them go.
    if (context()) makeCurrent();
    releaseGl();
    window_->RemoveRenderer(scene_.renderer());
    window_->RemoveAllObservers();
    window_->Delete();
    if (context()) doneCurrent();
}

void PerspectiveViewGl::releaseGl()
{
    if (!initialised_) return;
    window_->Finalize(); // releases the renderers' buffers, textures and shaders
    window_->SetReadyForRendering(false);
    initialised_ = false;
}

void PerspectiveViewGl::setMultiSamples(int samples)
{
    window_->SetMultiSamples(samples);
    update();
}

int PerspectiveViewGl::multiSamples() const { return window_->GetMultiSamples(); }

void PerspectiveViewGl::withContext(const std::function<void()>& f)
{
    const bool gl = initialised_ && context();
    if (gl) makeCurrent();
    f();
    if (gl) doneCurrent();
}

void PerspectiveViewGl::initializeGL()
{
    // A new context (first show, or the widget moved to another window): VTK starts over in it.
    disconnect(contextGone_);
    contextGone_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGl();
        doneCurrent();
    });
    vtkOpenGLState* st = window_->GetState();
    st->Reset();
    st->vtkglDepthFunc(GL_LEQUAL); // Qt leaves GL_LESS; VTK expects GL_LEQUAL
    window_->SetReadyForRendering(true);
    window_->OpenGLInitContext();
    const QOpenGLContext* c = context();
    const char* r = reinterpret_cast<const char*>(c->functions()->glGetString(GL_RENDERER));
    renderer_ = QStringLiteral("%1, OpenGL %2.%3").arg(r ? r : "?").arg(c->format().majorVersion()).arg(c->format().minorVersion());
    initialised_ = true;
}

void PerspectiveViewGl::resizeGL(int w, int h)
{
    const double dpr = devicePixelRatioF();
    window_->SetSize(static_cast<int>(std::lround(w * dpr)), static_cast<int>(std::lround(h * dpr)));
}

void PerspectiveViewGl::paintGL()
{
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    if (!initialised_) {
        f->glClearColor(0.8f, 0.87f, 0.94f, 1.0f);
        f->glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    inPaint_ = true;
    const double dpr = devicePixelRatioF();
    const int w = static_cast<int>(std::lround(width() * dpr)), h = static_cast<int>(std::lround(height() * dpr));
    window_->SetSize(w, h);
    vtkOpenGLState* st = window_->GetState();
    // What Qt did since the last frame (its own framebuffer object bound, depth test, blending,
    // texture unit, program) is read back into VTK's cache, which VTK otherwise trusts.
    st->Reset();
    st->Push();
    st->vtkglDepthFunc(GL_LEQUAL);
    window_->Render();
    if (scene_.tuneTextures()) window_->Render(); // the first frame: again with the final filter
    // A progress event during the render may have made another context current.
    if (QOpenGLContext::currentContext() != context()) makeCurrent();
    // VTK's resolved frame into the QOpenGLWidget's framebuffer object (not 0: that is the window's).
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    const GLenum bufs[1] = {GL_COLOR_ATTACHMENT0};
    f->glDrawBuffers(1, bufs);
    const bool scissor = f->glIsEnabled(GL_SCISSOR_TEST);
    if (scissor) {
        st->vtkglDisable(GL_SCISSOR_TEST);
        f->glDisable(GL_SCISSOR_TEST);
    }
    int* src = window_->GetRenderFramebuffer()->GetLastSize();
    window_->BlitDisplayFramebuffer(0, 0, 0, src[0], src[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    // Alpha to 1: VTK's clear leaves the sky's alpha at 0, and Qt would compose it as transparent.
    GLboolean mask[4];
    f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    GLfloat clear[4];
    f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    GLint vp[4];
    f->glGetIntegerv(GL_VIEWPORT, vp);
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0, 0, 0, 1);
    f->glViewport(0, 0, w, h);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
    f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
    f->glViewport(vp[0], vp[1], vp[2], vp[3]);
    if (scissor) {
        st->vtkglEnable(GL_SCISSOR_TEST);
        f->glEnable(GL_SCISSOR_TEST);
    }
    st->Pop();
    inPaint_ = false;
}

} // namespace sarsnap::ui
