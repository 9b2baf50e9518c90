#pragma once
// The out-the-window perspective view: shows an OtwScene (terrain mesh, buildings, patch outline,
// line of sight) rendered by VTK 9.1. The camera starts at the ownship looking at the patch; left
// drag orbits about the patch centre, the wheel dollies, returnToOwnship() (a button of the panel)
// puts it back.
//
// How VTK gets into Qt: a QOpenGLWidget child (PerspectiveViewGl) in whose context VTK's
// vtkGenericOpenGLRenderWindow renders, as VTK's own QVTKOpenGLNativeWidget does (see
// PerspectiveViewGl.h). Where no OpenGL 3.2 context can be made for a widget (or
// SARSNAP_OTW_READBACK is set), the view renders through VTK's offscreen window (OffscreenWindow,
// the one sarsnap-cli render uses) and paints the read-back frame; hosting() says which.
#include "OtwScene.h"

#include <QImage>
#include <QPoint>
#include <QWidget>

#include <memory>

namespace sarsnap::ui {

class PerspectiveViewGl;

class PerspectiveView : public QWidget {
    Q_OBJECT
public:
    enum class Hosting { Auto, OpenGLWidget, Readback };
    /// `hosting`: Auto takes the OpenGL widget where a context can be made, else the read-back.
    explicit PerspectiveView(QWidget* parent = nullptr, Hosting hosting = Hosting::Auto);
    ~PerspectiveView() override;

    /// Builds the scene from prepared inputs (GUI thread; the preparation is not). `drape`: an RGB
    /// image with its georeference in the patch frame laid over the terrain (the patch's plan view
    /// materials, or a visual or IR plan view).
    void setScene(const OtwInputs& inputs, const DrapeImage* drape = nullptr);
    bool hasScene() const { return scene_.built(); }
    OtwScene& otwScene() { return scene_; }
    /// The camera back at the ownship, looking at the patch centre.
    void returnToOwnship();
    /// Orbit (degrees) as a left drag does; for keyboard use and tests.
    void orbit(double azimuthDeg, double elevationDeg);
    /// Renders the current view at the widget's size (device pixels) and returns it (the OpenGL
    /// widget's framebuffer, grabFramebuffer(), or the read-back frame).
    QImage grabView();

    /// Which path draws the frames, and (for the panel) a sentence saying so and why.
    Hosting hosting() const { return hosting_; }
    QString hostingDescription() const;
    /// VTK's multisamples (0: none; 4: smooth edges, about half the frame rate under llvmpipe).
    void setMultiSamples(int samples);
    int multiSamples() const { return samples_; }
    /// The OpenGL child (null on the read-back path, and until the view is first shown).
    PerspectiveViewGl* glWidget() const { return gl_; }

signals:
    void cameraMoved();

protected:
    void paintEvent(QPaintEvent* e) override;
    void showEvent(QShowEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    QImage grabReadback();
    void redraw();

    OtwScene scene_;
    Hosting hosting_ = Hosting::Readback;
    QString whyReadback_;
    PerspectiveViewGl* gl_ = nullptr;
    std::unique_ptr<OffscreenWindow> window_; // read-back path only
    QSize windowSize_;
    int windowSamples_ = -1;
    int samples_ = 0;
    QPoint last_;
};

} // namespace sarsnap::ui
