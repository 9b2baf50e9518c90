#include "SarView.h"

#include "base/Units.h"
#include "sar/Gain.h"

#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <cmath>
#include <vector>

namespace sarsnap::ui {

namespace {
// Room around the image for the marks: range labels left, near/far labels above and below,
// look direction and scale bar underneath.
constexpr double kLeft = 64, kRight = 16, kTop = 26, kBottom = 52;
const QColor kMarks(235, 235, 225);
} // namespace

QColor SarView::surroundColour() { return {88, 92, 98}; }

SarView::SarView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 320);
    setToolTip(tr("SAR snapshot, line of sight up (far range at the top). Wheel or +/-: zoom; drag: pan; 0: fit."));
    placeholder_ = tr("No snapshot yet: press Request (F5)");
}

void SarView::setLayer(const cv::Mat& image8, bool applyGain)
{
    layer_ = image8;
    gainApplies_ = applyGain;
    refresh();
}

void SarView::setGeometry(std::shared_ptr<const core::PatchGeometry> geometry)
{
    geometry_ = std::move(geometry);
    update();
}

void SarView::clear()
{
    layer_ = cv::Mat();
    geometry_.reset();
    stale_ = false;
    refresh();
}

void SarView::setGain(double slope, double intercept)
{
    if (slope == slope_ && intercept == intercept_) return;
    slope_ = slope;
    intercept_ = intercept;
    refresh();
    emit gainChanged(slope, intercept);
}

void SarView::setStale(bool stale)
{
    if (stale == stale_) return;
    stale_ = stale;
    update();
}

void SarView::setShowTrueBearing(bool show)
{
    if (show == showTrueBearing_) return;
    showTrueBearing_ = show;
    update();
}

QString SarView::lookLabel() const
{
    if (!geometry_ || !showTrueBearing_) return tr("radar look");
    return tr("radar look %1° true").arg(QLocale().toString(std::fmod(geometry_->losAzimuthDeg() + 360.0, 360.0), 'f', 0));
}

void SarView::setPlaceholder(const QString& text)
{
    placeholder_ = text;
    update();
}

void SarView::refresh()
{
    if (layer_.empty()) {
        shown_ = QImage();
        update();
        return;
    }
    const cv::Mat shown = gainApplies_ ? core::applyGain(layer_, slope_, intercept_) : layer_;
    // A deep copy: the QImage must not alias the cv::Mat it came from.
    shown_ = QImage(shown.data, shown.cols, shown.rows, static_cast<int>(shown.step), QImage::Format_Grayscale8).copy();
    update();
}

void SarView::resetView()
{
    zoom_ = 1.0;
    pan_ = {};
    update();
}

QRectF SarView::frameRect() const
{
    const QRectF inner = QRectF(rect()).adjusted(kLeft, kTop, -kRight, -kBottom);
    const double side = std::max(10.0, std::min(inner.width(), inner.height()));
    return QRectF(inner.left() + (inner.width() - side) / 2, inner.top() + (inner.height() - side) / 2, side, side);
}

QRectF SarView::imageRect() const
{
    if (shown_.isNull()) return {};
    const QRectF f = frameRect();
    const double fit = std::min(f.width() / shown_.width(), f.height() / shown_.height());
    const double s = fit * zoom_;
    const QSizeF size(shown_.width() * s, shown_.height() * s);
    return QRectF(f.center() - QPointF(size.width() / 2, size.height() / 2) + pan_, size);
}

namespace {

void outlinedText(QPainter& p, QPointF at, const QString& text, const QColor& c = kMarks)
{
    QPainterPath path;
    path.addText(at, p.font(), text);
    p.setPen(QPen(QColor(0, 0, 0, 150), 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawPath(path);
}

double niceStep(double span, int wanted)
{
    const double raw = span / std::max(1, wanted);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) return m * mag;
    return 10 * mag;
}

} // namespace

void SarView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), surroundColour());
    const QRectF frame = frameRect();
    if (shown_.isNull()) {
        p.fillRect(frame, surroundColour().darker(115));
        p.setPen(QColor(220, 220, 220));
        p.drawText(frame, Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
        return;
    }
    const QRectF img = imageRect();
    p.save();
    p.setClipRect(frame);
    p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 2.0);
    p.drawImage(img, shown_);
    p.restore();
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF visible = img.intersected(frame);
    p.setPen(QPen(QColor(20, 20, 20), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(visible.adjusted(-1, -1, 1, 1));
    if (stale_) {
        p.setPen(QPen(QColor(255, 150, 30), 4, Qt::DashLine));
        p.drawRect(visible.adjusted(-3, -3, 3, 3));
        QFont f = font();
        f.setBold(true);
        f.setPointSizeF(f.pointSizeF() * 1.2);
        p.setFont(f);
        const QString tag = tr("STALE: the request changed after this image");
        const QRectF box(visible.left() + 8, visible.top() + 8, QFontMetricsF(f).horizontalAdvance(tag) + 16,
                         QFontMetricsF(f).height() + 8);
        p.fillRect(box, QColor(255, 150, 30, 230));
        p.setPen(Qt::black);
        p.drawText(box, Qt::AlignCenter, tag);
        p.setFont(font());
    }
    paintMarks(p, img, frame);
}

void SarView::paintMarks(QPainter& p, const QRectF& img, const QRectF& frame) const
{
    if (!geometry_) return;
    const core::PatchGeometry& g = *geometry_;
    const int N = g.grid();
    if (N < 2 || shown_.height() != N) return;
    const QLocale loc;
    // Ground range of every row (row 0 far): sampled, monotonic, interpolated for the ticks.
    std::vector<double> rowRangeNmi;
    std::vector<int> rows;
    for (int r = 0; r < N; r += std::max(1, N / 128)) rows.push_back(r);
    if (rows.back() != N - 1) rows.push_back(N - 1);
    for (int r : rows) rowRangeNmi.push_back(core::mToNmi(std::abs(g.groundRangeOfRowM(r))));
    const double farNmi = rowRangeNmi.front(), nearNmi = rowRangeNmi.back();
    auto yOfRange = [&](double nmi) -> double {
        for (std::size_t i = 1; i < rows.size(); ++i) {
            const double a = rowRangeNmi[i - 1], b = rowRangeNmi[i];
            if ((nmi <= a && nmi >= b) || (nmi >= a && nmi <= b)) {
                const double t = a == b ? 0 : (nmi - a) / (b - a);
                const double row = rows[i - 1] + t * (rows[i] - rows[i - 1]) + 0.5;
                return img.top() + row / N * img.height();
            }
        }
        return -1;
    };
    // Range ticks along the left edge of the frame.
    const double step = niceStep(std::abs(farNmi - nearNmi), 6);
    const int decimals = step >= 1 ? 0 : (step >= 0.1 ? 1 : 2);
    p.setPen(QPen(kMarks, 1.5));
    for (double t = std::ceil(std::min(nearNmi, farNmi) / step) * step; t <= std::max(nearNmi, farNmi) + 1e-9; t += step) {
        const double y = yOfRange(t);
        if (y < frame.top() || y > frame.bottom()) continue;
        p.setPen(QPen(kMarks, 1.5));
        p.drawLine(QPointF(frame.left() - 8, y), QPointF(frame.left() - 1, y));
        outlinedText(p, QPointF(frame.left() - 58, y + 4), loc.toString(t, 'f', decimals));
    }
    outlinedText(p, QPointF(frame.left() - 58, frame.top() - 8), tr("range nmi"));
    // Near and far ground ranges, at the image's edges.
    const QString farText = tr("far %1 nmi").arg(loc.toString(farNmi, 'f', 2));
    const QString nearText = tr("near %1 nmi").arg(loc.toString(nearNmi, 'f', 2));
    const QFontMetricsF fm(p.font());
    outlinedText(p, QPointF(frame.right() - fm.horizontalAdvance(farText), frame.top() - 8), farText);
    outlinedText(p, QPointF(frame.right() - fm.horizontalAdvance(nearText), frame.bottom() + 16), nearText);
    // The radar's look direction: from below the image (the radar is at near range) upwards.
    const QPointF a0(frame.left() + 14, frame.bottom() + 44), a1(frame.left() + 14, frame.bottom() + 12);
    p.setPen(QPen(QColor(255, 210, 60), 3, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(a0, a1);
    const QPointF head[] = {a1, a1 + QPointF(-6, 9), a1 + QPointF(6, 9)};
    p.setBrush(QColor(255, 210, 60));
    p.drawPolygon(head, 3);
    outlinedText(p, a0 + QPointF(12, -4), lookLabel(), QColor(255, 220, 100));
    // Scale bar (ground distance across the image at its current zoom), bottom right.
    const double mPerPx = g.pixelSizeM() * N / img.width();
    const double barM = niceStep(mPerPx * frame.width() / 4, 1);
    const double px = barM / mPerPx;
    const QPointF s1(frame.right(), frame.bottom() + 40), s0 = s1 - QPointF(px, 0);
    p.setPen(QPen(kMarks, 2));
    p.drawLine(s0, s1);
    p.drawLine(s0, s0 - QPointF(0, 6));
    p.drawLine(s1, s1 - QPointF(0, 6));
    const QString label =
        barM >= 1000 ? tr("%1 km").arg(loc.toString(barM / 1000, 'f', barM >= 10000 ? 0 : 1)) : tr("%1 m").arg(loc.toString(barM, 'f', 0));
    outlinedText(p, s0 - QPointF(fm.horizontalAdvance(label) + 8, -4), label);
}

void SarView::wheelEvent(QWheelEvent* e)
{
    if (shown_.isNull()) return;
    const QRectF before = imageRect();
    const QPointF rel = (e->position() - before.topLeft());
    const double f = std::pow(1.0015, e->angleDelta().y());
    zoom_ = std::clamp(zoom_ * f, 0.25, 64.0);
    const QRectF after = imageRect();
    // Keep the point under the cursor fixed.
    pan_ += e->position() - (after.topLeft() + rel * (after.width() / before.width()));
    update();
}

void SarView::mousePressEvent(QMouseEvent* e) { last_ = e->position(); }

void SarView::mouseMoveEvent(QMouseEvent* e)
{
    if (e->buttons() & (Qt::LeftButton | Qt::RightButton)) {
        pan_ += e->position() - last_;
        last_ = e->position();
        update();
    }
    const QRectF r = imageRect();
    if (r.contains(e->position()) && frameRect().contains(e->position())) {
        const int col = std::min(shown_.width() - 1, static_cast<int>((e->position().x() - r.left()) / r.width() * shown_.width()));
        const int row = std::min(shown_.height() - 1, static_cast<int>((e->position().y() - r.top()) / r.height() * shown_.height()));
        emit cursorOverPixel(row, col);
    } else {
        emit cursorOverPixel(-1, -1);
    }
}

void SarView::leaveEvent(QEvent*) { emit cursorOverPixel(-1, -1); }

void SarView::keyPressEvent(QKeyEvent* e)
{
    switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoom_ = std::min(64.0, zoom_ * 1.25);
        update();
        break;
    case Qt::Key_Minus:
        zoom_ = std::max(0.25, zoom_ / 1.25);
        update();
        break;
    case Qt::Key_0: resetView(); break;
    default: QWidget::keyPressEvent(e);
    }
}

} // namespace sarsnap::ui
