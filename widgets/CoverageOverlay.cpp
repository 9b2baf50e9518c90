#include "CoverageOverlay.h"

#include <QElapsedTimer>
#include <QPainter>
#include <QTransform>

namespace sarsnap::ui {

CoverageOverlay::CoverageOverlay(std::shared_ptr<const core::Coverage> coverage, int opacity) : coverage_(std::move(coverage))
{
    const cv::Mat& m = coverage_->seen;
    image_ = QImage(m.cols, m.rows, QImage::Format_ARGB32_Premultiplied);
    const QRgb hidden = qPremultiply(qRgba(40, 0, 70, opacity));
    const QRgb seen = qPremultiply(qRgba(120, 255, 160, 22)); // a faint tint: "the radar sees this"
    for (int r = 0; r < m.rows; ++r) {
        auto* line = reinterpret_cast<QRgb*>(image_.scanLine(r));
        const std::uint8_t* s = m.ptr<std::uint8_t>(r);
        for (int c = 0; c < m.cols; ++c) line[c] = s[c] == 0 ? hidden : s[c] == 1 ? seen : qRgba(0, 0, 0, 0);
    }
}

void CoverageOverlay::paint(QPainter& p, const MapViewport& v) const
{
    if (!coverage_ || !coverage_->geometry || image_.isNull()) return;
    const bool same = !cache_.isNull() && cachedFor_.size == v.size && cachedFor_.zoom == v.zoom && cachedFor_.centre == v.centre &&
                      cachedFor_.lat0 == v.lat0 && cachedFor_.lon0 == v.lon0;
    QElapsedTimer t;
    t.start();
    if (!same) render(v);
    if (!same && qEnvironmentVariableIsSet("SARSNAP_DEBUG_COVERAGE")) qInfo("overlay render %lld ms", t.elapsed());
    p.drawImage(QPointF(0, 0), cache_);
}

void CoverageOverlay::render(const MapViewport& v) const
{
    cache_ = QImage(v.size, QImage::Format_ARGB32_Premultiplied);
    cache_.fill(Qt::transparent);
    cachedFor_ = v;
    const core::PatchGeometry& g = *coverage_->geometry;
    const int n = image_.width();
    constexpr int kTile = 32;
    const QRectF screen(QPointF(0, 0), QSizeF(v.size));
    QPainter p(&cache_);
    for (int r0 = 0; r0 < n; r0 += kTile)
        for (int c0 = 0; c0 < n; c0 += kTile) {
            const int r1 = std::min(n, r0 + kTile), c1 = std::min(n, c0 + kTile);
            const QPolygonF dst = {v.toScreen(g.pixelToLatLon(r0, c0)), v.toScreen(g.pixelToLatLon(r0, c1)),
                                   v.toScreen(g.pixelToLatLon(r1, c1)), v.toScreen(g.pixelToLatLon(r1, c0))};
            if (!dst.boundingRect().intersects(screen)) continue;
            const QPolygonF src = {QPointF(c0, r0), QPointF(c1, r0), QPointF(c1, r1), QPointF(c0, r1)};
            QTransform t;
            if (!QTransform::quadToQuad(src, dst, t)) continue;
            p.setTransform(t);
            p.drawImage(QRectF(c0, r0, c1 - c0, r1 - r0), image_, QRectF(c0, r0, c1 - c0, r1 - r0));
        }
}

} // namespace sarsnap::ui
