#include "MapPainter.h"

#include "MapLayer.h"

#include "base/Units.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <optional>
#include <cmath>

namespace sarsnap::ui {

using core::LatLon;

QPointF MapViewport::projected(LatLon p) const { return {core::wrap180(p.lonDeg - lon0) * std::cos(lat0 * core::kDegToRad), p.latDeg}; }

QPointF MapViewport::toScreen(LatLon p) const
{
    const QPointF q = projected(p);
    return {size.width() / 2.0 + (q.x() - centre.x()) * zoom, size.height() / 2.0 - (q.y() - centre.y()) * zoom};
}

LatLon MapViewport::toLatLon(QPointF s) const
{
    const double x = centre.x() + (s.x() - size.width() / 2.0) / zoom;
    const double y = centre.y() - (s.y() - size.height() / 2.0) / zoom;
    return {std::clamp(y, -90.0, 90.0), core::wrapLon(lon0 + x / std::cos(lat0 * core::kDegToRad))};
}

double MapViewport::metresPerPixel() const
{
    const QPointF c(size.width() / 2.0, size.height() / 2.0);
    const double d = core::geodesicInverse(toLatLon(c - QPointF(50, 0)), toLatLon(c + QPointF(50, 0))).distanceM;
    return d / 100.0;
}

void MapPainter::setBasemap(const QImage& image, const std::array<double, 4>& bounds)
{
    basemap_ = image;
    bounds_ = bounds;
}

void MapPainter::clearBasemap()
{
    basemap_ = QImage();
    showRequest_ = false;
}

void MapPainter::setBasemapDim(double dim) { dim_ = std::clamp(dim, 0.0, 0.9); }

void MapPainter::setRequest(const core::PatchRequest& request, double maxRangeNmi)
{
    request_ = request;
    maxRangeNmi_ = maxRangeNmi;
    showRequest_ = true;
}

namespace {

const QColor kHalo(0, 0, 0, 190);

void haloPolyline(QPainter& p, const QPolygonF& line, const QColor& colour, double width, Qt::PenStyle style = Qt::SolidLine,
                  bool closed = false)
{
    QPen halo(kHalo, width + 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    QPen pen(colour, width, style, Qt::RoundCap, Qt::RoundJoin);
    p.setBrush(Qt::NoBrush);
    for (const QPen& q : {halo, pen}) {
        p.setPen(q);
        if (closed) p.drawPolygon(line);
        else p.drawPolyline(line);
    }
}

/// Text with a dark outline, `anchor` at the baseline's left end.
void haloText(QPainter& p, QPointF anchor, const QString& text, const QColor& colour = Qt::white)
{
    QPainterPath path;
    path.addText(anchor, p.font(), text);
    p.setPen(QPen(kHalo, 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawPath(path);
}

QString nmiText(double nmi)
{
    return QCoreApplication::translate("sarsnap::ui::MapView", "%1 nmi").arg(QLocale().toString(nmi, 'f', nmi < 1 ? 1 : 0));
}

} // namespace

double MapPainter::scaleBarNmi(const MapViewport& v) const
{
    const double mPerPx = v.metresPerPixel();
    double nmi = 0.1;
    for (double cand : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
        if (core::nmiToM(cand) / mPerPx < v.size.width() / 4.0) nmi = cand;
    return nmi;
}

QRectF MapPainter::scaleBarRect(const MapViewport& v) const
{
    const double px = core::nmiToM(scaleBarNmi(v)) / v.metresPerPixel();
    const QSizeF s(px + 16, 34);
    const double W = v.size.width(), H = v.size.height();
    const QRectF candidates[] = {QRectF(QPointF(10, H - 10 - s.height()), s), QRectF(QPointF(W - 10 - s.width(), H - 10 - s.height()), s),
                                 QRectF(QPointF(10, 10), s)};
    if (!showRequest_) return candidates[0];
    const QPointF own = v.toScreen(request_.ownship.position), patch = v.toScreen(request_.center);
    for (const QRectF& r : candidates) {
        const QRectF clear = r.adjusted(-16, -16, 16, 16);
        if (!clear.contains(own) && !clear.contains(patch)) return r;
    }
    return candidates[0];
}

QPolygonF MapPainter::footprint(const MapViewport& v) const
{
    try {
        core::GeometryLimits wide;
        wide.maxRangeNmi = 1e4; // draw even a refused request, so the instructor sees why
        const core::PatchGeometry g(request_, wide);
        const int N = g.grid();
        QPolygonF square;
        for (auto [r, c] : {std::pair{0, 0}, {0, N}, {N, N}, {N, 0}}) square << v.toScreen(g.pixelToLatLon(r, c));
        return square;
    } catch (const std::exception&) {
        return {}; // an invalid request (grid, scale) is shown by the controls, not the map
    }
}

QRectF MapPainter::ringLabelRect(const MapViewport& v, double nmi, const QFont& font) const
{
    const QString label =
        nmi == maxRangeNmi_ ? QCoreApplication::translate("sarsnap::ui::MapView", "limit %1").arg(nmiText(nmi)) : nmiText(nmi);
    const QFontMetricsF fm(font);
    const QSizeF size(fm.horizontalAdvance(label), fm.height());
    const QPointF own = v.toScreen(request_.ownship.position), centre = v.toScreen(request_.center);
    const QPolygonF square = footprint(v);
    const QRectF patchBox = (square.isEmpty() ? QRectF(centre, QSizeF(0, 0)) : square.boundingRect()).adjusted(-10, -10, 10, 10);
    const QRectF ownBox(own - QPointF(18, 18), QSizeF(36, 36));
    const QRectF screen(QPointF(0, 0), QSizeF(v.size));
    std::optional<QRectF> clearOffScreen, first;
    for (double bearing : {0.0, 35.0, 325.0, 70.0, 290.0, 110.0, 250.0, 145.0, 215.0, 180.0}) {
        const QPointF anchor = v.toScreen(core::geodesicDirect(request_.ownship.position, bearing, core::nmiToM(nmi))) + QPointF(4, -4);
        const QRectF r(QPointF(anchor.x(), anchor.y() - fm.ascent()), size);
        if (!first) first = r;
        if (r.intersects(patchBox) || r.intersects(ownBox)) continue;
        if (screen.contains(r)) return r;
        if (!clearOffScreen) clearOffScreen = r;
    }
    return clearOffScreen ? *clearOffScreen : *first;
}

void MapPainter::setLayer(int slot, std::shared_ptr<const MapLayer> layer)
{
    if (layer) layers_[slot] = std::move(layer);
    else layers_.erase(slot);
}

void MapPainter::paint(QPainter& p, const MapViewport& v) const
{
    const QRectF all(QPointF(0, 0), QSizeF(v.size));
    p.save();
    p.setClipRect(all);
    p.fillRect(all, QColor(24, 28, 34));
    p.setRenderHint(QPainter::Antialiasing);
    if (!basemap_.isNull()) {
        const QPointF tl = v.toScreen({bounds_[3], bounds_[0]}), br = v.toScreen({bounds_[1], bounds_[2]});
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        p.drawImage(QRectF(tl, br), basemap_);
        if (dim_ > 0) p.fillRect(QRectF(tl, br).intersected(all), QColor(0, 0, 0, static_cast<int>(255 * dim_)));
    }
    for (const auto& [slot, layer] : layers_) layer->paint(p, v);
    QFont f = p.font();
    f.setBold(true);
    p.setFont(f);
    if (showRequest_) {
        const auto& own = request_.ownship;
        // Range rings every 10 nmi up to the limit, the limit itself solid: geodesic circles.
        std::vector<double> rings;
        for (double nmi = 10; nmi < maxRangeNmi_ - 1e-9; nmi += 10) rings.push_back(nmi);
        rings.push_back(maxRangeNmi_);
        for (double nmi : rings) {
            const bool limit = nmi == maxRangeNmi_;
            QPolygonF ring;
            for (int a = 0; a <= 120; ++a) ring << v.toScreen(core::geodesicDirect(own.position, a * 3.0, core::nmiToM(nmi)));
            haloPolyline(p, ring, limit ? QColor(255, 150, 40) : QColor(255, 225, 130), limit ? 2.0 : 1.2,
                         limit ? Qt::SolidLine : Qt::DashLine);
            const QString label = limit ? QCoreApplication::translate("sarsnap::ui::MapView", "limit %1").arg(nmiText(nmi)) : nmiText(nmi);
            const QRectF at = ringLabelRect(v, nmi, p.font());
            haloText(p, QPointF(at.left(), at.top() + QFontMetricsF(p.font()).ascent()), label,
                     limit ? QColor(255, 170, 70) : QColor(255, 230, 150));
        }
        // The patch footprint and the line of sight.
        if (const QPolygonF square = footprint(v); !square.isEmpty()) {
            haloPolyline(p, QPolygonF{v.toScreen(own.position), v.toScreen(request_.center)}, QColor(255, 240, 60), 1.5);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(255, 255, 255, 50));
            p.drawPolygon(square);
            haloPolyline(p, square, Qt::white, 2.0, Qt::SolidLine, true);
            // Far edge marked: the top of the snapshot.
            haloPolyline(p, QPolygonF{square[0], square[1]}, QColor(255, 70, 70), 3.0);
            // A centre cross, visible when the patch is only a few pixels wide.
            const QPointF c = v.toScreen(request_.center);
            haloPolyline(p, QPolygonF{c - QPointF(6, 0), c + QPointF(6, 0)}, Qt::white, 1.5);
            haloPolyline(p, QPolygonF{c - QPointF(0, 6), c + QPointF(0, 6)}, Qt::white, 1.5);
        }
        // The ownship: an aircraft symbol pointing along the heading, outlined.
        const QPointF o = v.toScreen(own.position);
        p.save();
        p.translate(o);
        p.rotate(own.headingDeg);
        const QPointF plane[] = {{0, -13}, {3, -3}, {13, 2}, {13, 5},  {3, 3},   {2, 9},  {6, 13},
                                 {-6, 13}, {-2, 9}, {-3, 3}, {-13, 5}, {-13, 2}, {-3, -3}};
        p.setPen(QPen(Qt::black, 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(QColor(255, 225, 0));
        p.drawPolygon(plane, 13);
        p.restore();
    }
    // North arrow (top right) and scale bar (a corner clear of the aircraft and the patch).
    const QPointF n(v.size.width() - 28, 36);
    const QPointF arrow[] = {n + QPointF(0, -18), n + QPointF(8, 7), n + QPointF(0, 1), n + QPointF(-8, 7)};
    p.setPen(QPen(kHalo, 4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(arrow, 4);
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(Qt::white);
    p.drawPolygon(arrow, 4);
    haloText(p, n + QPointF(-5, 24), QCoreApplication::translate("sarsnap::ui::MapView", "N"));

    const QRectF bar = scaleBarRect(v);
    const double nmi = scaleBarNmi(v);
    const double px = core::nmiToM(nmi) / v.metresPerPixel();
    const QPointF s0(bar.left() + 8, bar.bottom() - 8);
    const QPolygonF line{s0 + QPointF(0, -7), s0, s0 + QPointF(px, 0), s0 + QPointF(px, -7)};
    haloPolyline(p, line, Qt::white, 2.0);
    haloText(p, s0 + QPointF(2, -11), nmiText(nmi));
    p.restore();
}

} // namespace sarsnap::ui
