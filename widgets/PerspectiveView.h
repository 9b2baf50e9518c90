#pragma once
// The out-the-window perspective view: a QOpenGLWidget hosting VTK 9.1's
// vtkGenericOpenGLRenderWindow (ARCHITECTURE.md's recipe; Debian's VTK Qt module is Qt 5, so it is
// not used): VTK renders into Qt's context and framebuffer inside paintGL. Shows an OtwScene
// (terrain mesh, buildings, patch outline, line of sight). The camera starts at the ownship looking
// at the patch; left drag orbits about the patch centre, the wheel dollies, returnToOwnship() (a
// button of the panel) puts it back.
#include "OtwScene.h"

#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>

class vtkGenericOpenGLRenderWindow;

namespace sarsnap::ui {

class PerspectiveView : public QOpenGLWidget {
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

signals:
    void cameraMoved();

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    OtwScene scene_;
    vtkGenericOpenGLRenderWindow* window_ = nullptr;
    bool initialised_ = false;
    QPoint last_;
};

} // namespace sarsnap::ui
