#include "SquintDial.h"

#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace sarsnap::ui {

SquintDial::SquintDial(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(160, 120);
    setToolTip(
        tr("Squint (angle between the look direction and the heading, folded into 0..90°; 90° is broadside): below the first threshold "
           "the large kernel blurs, up to the second the small one, above it none. The needle is the current squint."));
}

void SquintDial::setThresholds(double narrowBelowDeg, double noneAboveDeg)
{
    narrow_ = narrowBelowDeg;
    none_ = noneAboveDeg;
    update();
}

void SquintDial::setSquint(double squintDeg)
{
    hasSquint_ = std::isfinite(squintDeg);
    if (hasSquint_) folded_ = squintDeg; // PatchGeometry::squintDeg(): already folded into 0..90
    update();
}

int SquintDial::regime() const
{
    if (!hasSquint_) return -2;
    // As sim_core's chooseBlur.
    if (folded_ < narrow_) return 0;
    return folded_ <= none_ ? 1 : -1;
}

void SquintDial::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 42, 46));
    p.setRenderHint(QPainter::Antialiasing);
    const double r = std::min(width() - 50.0, height() - 42.0); // room for the 0° label above
    const QPointF o(24, height() - 22);
    const QRectF circle(o.x() - r, o.y() - r, 2 * r, 2 * r);
    // Squint 0 (looking along the heading) points up, 90 (broadside) to the right.
    auto toQt = [](double squintDeg) { return 90.0 - squintDeg; }; // Qt angles: counter-clockwise from 3 o'clock
    struct Sector {
        double a, b;
        QColor c;
        QString label;
    };
    const Sector sectors[] = {{0, narrow_, QColor(200, 120, 60), tr("large")},
                              {narrow_, none_, QColor(90, 150, 200), tr("small")},
                              {none_, 90, QColor(90, 90, 95), tr("none")}};
    for (const Sector& s : sectors) {
        if (s.b <= s.a) continue;
        QPainterPath path(o);
        path.arcTo(circle, toQt(s.a), -(s.b - s.a));
        path.closeSubpath();
        p.fillPath(path, s.c);
        const double mid = (s.a + s.b) / 2 * std::numbers::pi / 180;
        const QPointF t(o.x() + 0.62 * r * std::sin(mid), o.y() - 0.62 * r * std::cos(mid));
        p.setPen(Qt::white);
        p.drawText(QRectF(t.x() - 30, t.y() - 9, 60, 18), Qt::AlignCenter, s.label);
    }
    p.setPen(QColor(200, 200, 200));
    for (double d : {0.0, narrow_, none_, 90.0}) {
        const double a = d * std::numbers::pi / 180;
        p.drawText(QRectF(o.x() + (r + 14) * std::sin(a) - 18, o.y() - (r + 10) * std::cos(a) - 8, 36, 16), Qt::AlignCenter,
                   QString::fromUtf8("%1°").arg(d, 0, 'g', 3));
    }
    if (hasSquint_) {
        const double a = folded_ * std::numbers::pi / 180;
        p.setPen(QPen(QColor(250, 230, 90), 3));
        p.drawLine(o, QPointF(o.x() + r * std::sin(a), o.y() - r * std::cos(a)));
        p.setPen(QColor(250, 230, 90));
        p.drawText(QRectF(o.x() + 4, o.y() + 2, width() - o.x() - 8, 18), Qt::AlignLeft, tr("squint %1°").arg(folded_, 0, 'f', 1));
    }
}

} // namespace sarsnap::ui
