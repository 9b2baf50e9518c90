#pragma once
// The instructor's map without its widget (Marble's MarbleMap vs MarbleWidget): a viewport value
// (projection origin, centre, zoom, size) and a painter that draws the basemap, range rings, the
// ownship, the patch footprint, the line of sight, the north arrow and the scale bar into any
// QPainter for that viewport. Symbols are drawn with dark halos so they stay visible on light
// hillshade; the basemap can be dimmed under them.
//
// Positions are WGS84. The projection is equirectangular about (lat0, lon0) with x scaled by
// cos(lat0) (display only: every distance shown comes from sim_core's geodesy).
#include "patch/PatchGeometry.h"

#include <QImage>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QSize>

#include <array>
#include <map>
#include <memory>

class QFont;
class QPainter;

namespace sarsnap::ui {

class MapLayer;
/// Map layer slots (MapPainter::setLayer), drawn in this order.
inline constexpr int kCoverageLayer = 10, kExerciseLayer = 20;

struct MapViewport {
    double lat0 = 0, lon0 = 0; ///< projection origin, degrees
    QPointF centre;            ///< projected coordinates (degrees, x scaled by cos lat0) at the middle
    double zoom = 1;           ///< pixels per projected degree
    QSize size{1, 1};          ///< pixels

    QPointF projected(core::LatLon p) const;
    QPointF toScreen(core::LatLon p) const;
    core::LatLon toLatLon(QPointF screen) const;
    /// Ground metres per screen pixel at the viewport's centre, east-west (geodesic).
    double metresPerPixel() const;
};

class MapPainter {
public:
    /// The basemap (terrain and features) covering `bounds` (west, south, east, north, degrees).
    void setBasemap(const QImage& image, const std::array<double, 4>& bounds);
    void clearBasemap();
    bool hasBasemap() const { return !basemap_.isNull(); }
    /// Dims the basemap under the symbols: 0 as rendered .. 0.9 nearly black.
    void setBasemapDim(double dim);
    double basemapDim() const { return dim_; }
    /// The request to draw and the radar's range limit (drawn as its own ring).
    void setRequest(const core::PatchRequest& request, double maxRangeNmi);
    const core::PatchRequest& request() const { return request_; }
    void setShowRequest(bool on) { showRequest_ = on; }
    /// Layers drawn over the (dimmed) basemap and under the symbols, by slot in increasing order
    /// (kCoverageLayer, kExerciseLayer); nullptr removes the slot's layer.
    void setLayer(int slot, std::shared_ptr<const MapLayer> layer);

    void paint(QPainter& p, const MapViewport& v) const;

    /// Where the scale bar is drawn: the first of the bottom-left, bottom-right and top-left
    /// corners that keeps clear of the ownship and the patch centre.
    QRectF scaleBarRect(const MapViewport& v) const;
    /// The scale bar's length in nautical miles for this viewport.
    double scaleBarNmi(const MapViewport& v) const;
    /// Where the label of the range ring at `nmi` goes (its text's rectangle on screen, in
    /// `font`): the first of a few bearings from north round that keeps it clear of the patch
    /// footprint and the aircraft, on screen if it can be.
    QRectF ringLabelRect(const MapViewport& v, double nmi, const QFont& font) const;
    /// The patch footprint on screen (empty if the request has no geometry).
    QPolygonF footprint(const MapViewport& v) const;

private:
    QImage basemap_;
    std::array<double, 4> bounds_{-1, -1, 1, 1};
    double dim_ = 0.25;
    core::PatchRequest request_;
    double maxRangeNmi_ = 40;
    bool showRequest_ = false;
    std::map<int, std::shared_ptr<const MapLayer>> layers_;
};

} // namespace sarsnap::ui
