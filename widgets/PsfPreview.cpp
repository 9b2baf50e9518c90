#include "PsfPreview.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sarsnap::ui {

PsfPreview::PsfPreview(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(220, 110);
    setToolTip(tr("Point-spread function: what one bright pixel becomes under each kernel (weights normalised to sum 1); "
                  "rows along range, columns along azimuth. The kernel in use at the current squint is framed."));
}

void PsfPreview::setKernel(int which, int rows, int cols, const std::vector<double>& weights, const QString& title)
{
    if (which < 0 || which > 1) return;
    k_[which] = {rows, cols, weights, title};
    update();
}

void PsfPreview::setActive(int which)
{
    active_ = which;
    update();
}

std::vector<double> PsfPreview::normalised(int which) const
{
    const K& k = k_[which];
    double sum = 0;
    for (double x : k.w) sum += std::isfinite(x) ? x : 0.0;
    if (!(sum > 0)) return {};
    std::vector<double> n = k.w;
    for (double& x : n) x = std::isfinite(x) ? x / sum : 0.0;
    return n;
}

void PsfPreview::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 42, 46));
    const double w = width() / 2.0;
    for (int i = 0; i < 2; ++i) {
        const K& k = k_[i];
        const QRectF box(i * w + 6, 4, w - 12, height() - 8);
        p.setPen(QColor(200, 200, 200));
        p.drawText(box.adjusted(0, 0, 0, -(box.height() - 16)), Qt::AlignCenter, k.title);
        const QRectF area = box.adjusted(4, 22, -4, -18);
        const std::vector<double> n = normalised(i);
        if (k.rows > 0 && k.cols > 0 && !n.empty()) {
            // Cells square, the whole kernel centred in its half.
            const double cell = std::min(area.width() / k.cols, area.height() / k.rows);
            const QRectF grid(area.center().x() - cell * k.cols / 2, area.center().y() - cell * k.rows / 2, cell * k.cols, cell * k.rows);
            double peak = 0;
            for (double x : n) peak = std::max(peak, std::abs(x));
            for (int r = 0; r < k.rows; ++r)
                for (int c = 0; c < k.cols; ++c) {
                    const double x = n[static_cast<std::size_t>(r) * k.cols + c] / std::max(peak, 1e-12);
                    // Positive weights in warm grey to white, negative ones in blue.
                    const QColor col = x >= 0 ? QColor::fromRgbF(0.15 + 0.85 * x, 0.15 + 0.8 * x, 0.15 + 0.6 * x)
                                              : QColor::fromRgbF(0.15, 0.2, 0.15 + 0.8 * -x);
                    p.fillRect(QRectF(grid.left() + c * cell, grid.top() + r * cell, cell - 1, cell - 1), col);
                }
            if (active_ == i) {
                p.setPen(QPen(QColor(250, 200, 70), 2));
                p.drawRect(grid.adjusted(-3, -3, 3, 3));
            }
            p.setPen(QColor(160, 160, 160));
            p.drawText(QRectF(box.left(), box.bottom() - 16, box.width(), 16), Qt::AlignCenter,
                       tr("%1 × %2, peak %3").arg(k.rows).arg(k.cols).arg(QString::number(peak, 'g', 3)));
        } else {
            p.setPen(QColor(220, 120, 100));
            p.drawText(area, Qt::AlignCenter, tr("no valid kernel"));
        }
    }
}

} // namespace sarsnap::ui
