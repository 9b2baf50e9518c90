#pragma once
// The instructor's map: hillshaded terrain with features drawn by material, pan and zoom (mouse
// wheel, drag with the right button, keyboard +/-/arrows), the ownship as a draggable aircraft
// symbol, range rings every 10 nmi to 40 nmi, the patch footprint as the rotated line-of-sight-up
// square it really is (left click places it, left drag moves it) and the line of sight.
//
// Model/painter/widget split: the widget holds a MapViewport value and a MapPainter
// (MapPainter.h), which draws into any QPainter without reading the widget, so tests and
// exports need no window. Positions are WGS84; the view is an equirectangular projection about
// the scene's centre (display only: every distance shown comes from sim_core's geodesy).
#include "MapPainter.h"
#include "patch/PatchGeometry.h"

#include <QImage>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <optional>

namespace sarsnap::core {
class Scene;
}

namespace sarsnap::ui {

class MapView : public QWidget {
    Q_OBJECT
public:
    explicit MapView(QWidget* parent = nullptr);

    /// A new scene: renders its terrain and features once (off the GUI thread by the caller via
    /// renderSceneImage) and resets the view to show it whole.
    void setScene(std::shared_ptr<const core::Scene> scene, const QImage& rendered);
    /// No scene (a failed start): nothing but the background.
    void clearScene();
    /// The request to draw (ownship, patch) and the range limit ring. Does not emit.
    void setRequest(const core::PatchRequest& request, double maxRangeNmi = 40.0);
    const core::PatchRequest& request() const { return painter_.request(); }
    /// Basemap dimming under the symbols, 0..0.9.
    void setBasemapDim(double dim);
    double basemapDim() const { return painter_.basemapDim(); }
    /// A layer over the basemap, under the symbols (MapPainter::setLayer); repaints.
    void setLayer(int slot, std::shared_ptr<const MapLayer> layer);
    /// The current view as a value (what MapPainter paints) and the painter itself.
    MapViewport viewport() const;
    const MapPainter& painter() const { return painter_; }

    /// Renders the scene's terrain (hillshade, sea blue) with features by material on top.
    static QImage renderSceneImage(const core::Scene& scene, int width);

    /// Screen <-> WGS84 in the current view.
    QPointF toScreen(core::LatLon p) const;
    core::LatLon toLatLon(QPointF screen) const;

    /// Centres the view on the ownship and the patch, with the range rings they need around them.
    void frameRequest();
    /// Whether `p` is inside the widget, `marginPx` clear of its edges.
    bool isOnScreen(core::LatLon p, double marginPx = 12) const;
    double zoom() const { return view_.zoom; }
    void zoomBy(double factor, QPointF anchor);

signals:
    void patchCenterPicked(sarsnap::core::LatLon centre); ///< click or drag on the map
    void ownshipDragged(sarsnap::core::LatLon position);  ///< the aircraft symbol dragged
    void cursorMoved(sarsnap::core::LatLon position, double elevationM, bool onDem);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void keyPressEvent(QKeyEvent*) override;
    void resizeEvent(QResizeEvent*) override;

private:
    enum class Drag { None, Patch, Ownship, Pan };
    void fitScene();

    std::shared_ptr<const core::Scene> scene_;
    std::array<double, 4> bounds_{-1, -1, 1, 1}; ///< west, south, east, north of the basemap
    MapPainter painter_;
    MapViewport view_; ///< its size follows the widget
    Drag drag_ = Drag::None;
    QPointF lastMouse_;
};

} // namespace sarsnap::ui
