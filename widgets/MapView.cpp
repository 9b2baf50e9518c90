#include "MapView.h"

#include "base/Units.h"
#include "scene/Scene.h"
#include "sensors/MaterialColours.h"
#include "TerrainOverview.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace sarsnap::ui {

using core::LatLon;

namespace {
/// The map draws materials in the visual database's colours (resources/colours.json), so the
/// map, the visual view and the out-the-window view agree.
QColor materialColour(const std::string& m)
{
    const auto c = core::ColourTable::defaults().forMaterial(m);
    return {c[0], c[1], c[2]};
}
} // namespace

MapView::MapView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(360, 300);
    setToolTip(tr("Left click: place the patch. Drag the aircraft to move the ownship. "
                  "Wheel or +/-: zoom. Right drag or arrow keys: pan."));
}

QImage MapView::renderSceneImage(const core::Scene& scene, int width)
{
    QImage img = renderTerrainOverview(scene, width).convertToFormat(QImage::Format_ARGB32_Premultiplied);
    const auto b = scene.dems().front()->boundsWgs84();
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    auto toPx = [&](LatLon q) {
        return QPointF((q.lonDeg - b[0]) / (b[2] - b[0]) * img.width(), (b[3] - q.latDeg) / (b[3] - b[1]) * img.height());
    };
    // Area features first, then lines, then buildings, by priority as the plan view does.
    std::vector<const core::Feature*> order;
    for (const auto& f : scene.features()) order.push_back(&f);
    std::stable_sort(order.begin(), order.end(), [](auto* a, auto* c) { return a->priority < c->priority; });
    for (const core::Feature* f : order) {
        const QColor col = materialColour(scene.materials().material(f->material).name);
        if (f->kind == core::GeometryKind::Polygon) {
            QPainterPath path;
            for (const auto& ring : f->rings) {
                QPolygonF poly;
                for (const LatLon& q : ring) poly << toPx(q);
                path.addPolygon(poly);
                path.closeSubpath();
            }
            p.fillPath(path, QColor(col.red(), col.green(), col.blue(), 170));
        } else if (f->kind == core::GeometryKind::Line) {
            QPolygonF line;
            for (const LatLon& q : f->rings.front()) line << toPx(q);
            p.setPen(QPen(col, 1.2));
            p.drawPolyline(line);
        } else {
            p.setPen(Qt::NoPen);
            p.setBrush(col);
            p.drawEllipse(toPx(f->rings.front().front()), 1.5, 1.5);
        }
    }
    return img;
}

void MapView::setScene(std::shared_ptr<const core::Scene> scene, const QImage& rendered)
{
    scene_ = std::move(scene);
    bounds_ = scene_->dems().front()->boundsWgs84();
    painter_.setBasemap(rendered, bounds_);
    view_.lat0 = (bounds_[1] + bounds_[3]) / 2;
    view_.lon0 = (bounds_[0] + bounds_[2]) / 2;
    fitScene();
}

void MapView::clearScene()
{
    scene_.reset();
    painter_.clearBasemap();
    update();
}

void MapView::setRequest(const core::PatchRequest& request, double maxRangeNmi)
{
    painter_.setRequest(request, maxRangeNmi);
    update();
}

void MapView::setLayer(int slot, std::shared_ptr<const MapLayer> layer)
{
    painter_.setLayer(slot, std::move(layer));
    update();
}

void MapView::setBasemapDim(double dim)
{
    painter_.setBasemapDim(dim);
    update();
}

MapViewport MapView::viewport() const
{
    MapViewport v = view_;
    v.size = size();
    return v;
}

void MapView::fitScene()
{
    const MapViewport v = viewport();
    view_.centre = v.projected({v.lat0, v.lon0});
    const double w = (bounds_[2] - bounds_[0]) * std::cos(v.lat0 * core::kDegToRad), h = bounds_[3] - bounds_[1];
    view_.zoom = std::min(width() / std::max(1e-9, w), height() / std::max(1e-9, h)) * 0.95;
    update();
}

void MapView::frameRequest()
{
    const MapViewport v = viewport();
    const QPointF a = v.projected(request().ownship.position), b = v.projected(request().center);
    view_.centre = (a + b) / 2;
    // The ownship-patch distance plus a margin of 5 nmi each side, in projected degrees.
    const double spanDeg = std::hypot(a.x() - b.x(), a.y() - b.y()) + 2 * 5.0 / 60.0;
    view_.zoom = std::clamp(std::min(width(), height()) / spanDeg, 1.0, 1e7);
    update();
}

bool MapView::isOnScreen(LatLon p, double marginPx) const
{
    return QRectF(rect()).adjusted(marginPx, marginPx, -marginPx, -marginPx).contains(toScreen(p));
}

QPointF MapView::toScreen(LatLon p) const { return viewport().toScreen(p); }

LatLon MapView::toLatLon(QPointF s) const { return viewport().toLatLon(s); }

void MapView::zoomBy(double factor, QPointF anchor)
{
    const LatLon before = toLatLon(anchor);
    view_.zoom = std::clamp(view_.zoom * factor, 1.0, 1e7);
    const QPointF after = toScreen(before);
    view_.centre += QPointF((after.x() - anchor.x()) / view_.zoom, -(after.y() - anchor.y()) / view_.zoom);
    update();
}

void MapView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    painter_.paint(p, viewport());
}

void MapView::mousePressEvent(QMouseEvent* e)
{
    lastMouse_ = e->position();
    if (e->button() == Qt::RightButton || e->button() == Qt::MiddleButton) {
        drag_ = Drag::Pan;
        return;
    }
    if (e->button() != Qt::LeftButton || !scene_) return;
    const QPointF o = toScreen(request().ownship.position);
    if (QLineF(o, e->position()).length() < 14) {
        drag_ = Drag::Ownship;
        return;
    }
    drag_ = Drag::Patch;
    emit patchCenterPicked(toLatLon(e->position()));
}

void MapView::mouseMoveEvent(QMouseEvent* e)
{
    const QPointF d = e->position() - lastMouse_;
    lastMouse_ = e->position();
    switch (drag_) {
    case Drag::Pan:
        view_.centre -= QPointF(d.x() / view_.zoom, -d.y() / view_.zoom);
        update();
        break;
    case Drag::Patch: emit patchCenterPicked(toLatLon(e->position())); break;
    case Drag::Ownship: emit ownshipDragged(toLatLon(e->position())); break;
    case Drag::None: break;
    }
    if (scene_) {
        const LatLon q = toLatLon(e->position());
        const auto el = scene_->elevation(q);
        emit cursorMoved(q, el.elevationM, el.onDem);
    }
}

void MapView::mouseReleaseEvent(QMouseEvent*) { drag_ = Drag::None; }

void MapView::wheelEvent(QWheelEvent* e) { zoomBy(std::pow(1.0015, e->angleDelta().y()), e->position()); }

void MapView::keyPressEvent(QKeyEvent* e)
{
    const double step = 60.0 / view_.zoom;
    switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(1.25, QPointF(width() / 2.0, height() / 2.0)); break;
    case Qt::Key_Minus: zoomBy(0.8, QPointF(width() / 2.0, height() / 2.0)); break;
    case Qt::Key_Left:
        view_.centre.rx() -= step;
        update();
        break;
    case Qt::Key_Right:
        view_.centre.rx() += step;
        update();
        break;
    case Qt::Key_Up:
        view_.centre.ry() += step;
        update();
        break;
    case Qt::Key_Down:
        view_.centre.ry() -= step;
        update();
        break;
    case Qt::Key_0: fitScene(); break;
    default: QWidget::keyPressEvent(e);
    }
}

void MapView::resizeEvent(QResizeEvent*)
{
    if (scene_ && view_.zoom <= 1.0) fitScene();
}

} // namespace sarsnap::ui
