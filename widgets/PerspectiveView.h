#pragma once
// The out-the-window perspective view: shows an OtwScene (terrain mesh, buildings, patch outline,
// line of sight) rendered by VTK 9.1. The camera starts at the ownship looking at the patch; left
// drag orbits about the patch centre, the wheel dollies, returnToOwnship() (a button of the panel)
// puts it back.
//
// How VTK gets into Qt: ARCHITECTURE.md's recipe (a QOpenGLWidget hosting
// vtkGenericOpenGLRenderWindow) was built and tried first; under Xvfb with Mesa here its frames
// came out wrong for this scene (black with a multisampled Qt framebuffer; without, surfaces drawn
// without a working depth test and with the ground colours garbled), while VTK's own offscreen
// render window gives the right picture (the one sarsnap-cli render writes). So the widget renders
// through that window (OffscreenWindow) and paints the frame: one read-back per frame, the same
// pixels as the command line. See README "Out-the-window view" for the figures.
#include "OtwScene.h"

#include <QImage>
#include <QPoint>
#include <QWidget>

#include <memory>

namespace sarsnap::ui {

class PerspectiveView : public QWidget {
    Q_OBJECT
public:
    explicit PerspectiveView(QWidget* parent = nullptr);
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
    /// Renders the current view at the widget's size (device pixels) and returns it.
    QImage grabView();

signals:
    void cameraMoved();

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    OtwScene scene_;
    std::unique_ptr<OffscreenWindow> window_;
    QSize windowSize_;
    QPoint last_;
};

} // namespace sarsnap::ui
