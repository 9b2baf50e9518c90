#pragma once
// The OpenGL host of the out-the-window view: a QOpenGLWidget in which VTK 9.1's
// vtkGenericOpenGLRenderWindow renders with Qt's context, the sequence of VTK's own
// QVTKOpenGLNativeWidget / QVTKRenderWindowAdapter (Debian's VTK Qt module is built for Qt 5, so
// it is re-done here for Qt 6):
//  - Qt's surface format: 3.2 core, depth 24, stencil 8, alpha 8, no multisampling (VTK renders
//    into its own framebuffer object, multisampled when asked, and resolves it itself);
//  - the render window does not own its context (SetOwnContext(false)), answers VTK's
//    WindowMakeCurrentEvent / WindowIsCurrentEvent with Qt's context and turns a frame finished
//    outside paintGL into update() (WindowFrameEvent); OpenGLInitContext() in initializeGL.
//    "Make current" is QOpenGLContext::makeCurrent on the context's own surface, never
//    QOpenGLWidget::makeCurrent(): that also binds Qt's framebuffer object, VTK's state cache
//    does not see it, and VTK then attached its render targets to Qt's framebuffer (both
//    incomplete: the black and garbled frames of the first attempt);
//  - paintGL: vtkOpenGLState Reset() (VTK's cache of GL state made to match what Qt left, without
//    which the depth test and texture units came out wrong), Push(), GL_LEQUAL, Render() with
//    NoBlit, then VTK's display framebuffer blitted into the QOpenGLWidget's own framebuffer object
//    (defaultFramebufferObject(), not 0), alpha cleared to 1 (VTK's clear leaves alpha 0, which Qt
//    would compose as transparent), Pop().
#include <QOpenGLWidget>

#include <functional>

class vtkGenericOpenGLRenderWindow;

namespace sarsnap::ui {

class OtwScene;

class PerspectiveViewGl : public QOpenGLWidget {
public:
    /// Qt's surface format VTK needs (set it as the default before the first window, see main.cpp).
    static QSurfaceFormat surfaceFormat();
    /// Whether a context of that format can be made here (once per process); `why` says why not.
    static bool available(QString* why = nullptr);

    PerspectiveViewGl(OtwScene& scene, QWidget* parent);
    ~PerspectiveViewGl() override;

    /// Multisamples of VTK's own framebuffer (0 or 4, 8); takes effect on the next frame.
    void setMultiSamples(int samples);
    int multiSamples() const;
    /// The GL renderer and version of the context (after the first paint), e.g. "llvmpipe, 4.5".
    QString rendererDescription() const { return renderer_; }
    /// Whether VTK's context was initialised (initializeGL ran with a usable context).
    bool initialised() const { return initialised_; }
    /// Runs `f` with the context current (VTK releases GL objects when the scene is rebuilt).
    void withContext(const std::function<void()>& f);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;

private:
    void releaseGl();

    OtwScene& scene_;
    vtkGenericOpenGLRenderWindow* window_ = nullptr;
    bool initialised_ = false;
    bool inPaint_ = false;
    QString renderer_;
    QMetaObject::Connection contextGone_;
};

} // namespace sarsnap::ui
