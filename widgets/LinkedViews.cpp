#include "LinkedViews.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace sarsnap::ui {

LinkedViews::LinkedViews(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setMinimumSize(300, 150);
    setFocusPolicy(Qt::StrongFocus);
}

void LinkedViews::setImages(const std::vector<QImage>& images, const QStringList& titles)
{
    const QSizeF before = imageSize();
    images_ = images;
    titles_ = titles;
    if (imageSize() != before) resetView();
    update();
}

void LinkedViews::setImage(int index, const QImage& image)
{
    if (index < 0 || index >= count()) return;
    images_[index] = image;
    update();
}

void LinkedViews::setShown(const std::vector<int>& indices)
{
    shown_.clear();
    for (int i : indices)
        if (i >= 0 && i < count()) shown_.push_back(i);
    if (!shown_.empty() && std::find(shown_.begin(), shown_.end(), single_) == shown_.end()) single_ = shown_.front();
    update();
    emit viewChanged();
}

std::vector<int> LinkedViews::shown() const
{
    if (!shown_.empty()) return shown_;
    std::vector<int> all(static_cast<std::size_t>(count()));
    for (int i = 0; i < count(); ++i) all[static_cast<std::size_t>(i)] = i;
    return all;
}

void LinkedViews::setMode(Mode m)
{
    mode_ = m;
    update();
    emit viewChanged();
}

void LinkedViews::setSingle(int index)
{
    single_ = std::clamp(index, 0, std::max(0, count() - 1));
    update();
    emit viewChanged();
}

void LinkedViews::setPair(int a, int b)
{
    pairA_ = a;
    pairB_ = b;
    update();
}

void LinkedViews::setMix(double f)
{
    mix_ = std::clamp(f, 0.0, 1.0);
    update();
}

void LinkedViews::setZoom(double zoom, QPointF centre)
{
    zoom_ = std::clamp(zoom, 1.0, 64.0);
    centre_ = centre;
    update();
    emit viewChanged();
}

void LinkedViews::resetView()
{
    const QSizeF s = imageSize();
    zoom_ = 1.0;
    centre_ = QPointF(s.width() / 2, s.height() / 2);
    update();
}

void LinkedViews::setCursorPoint(QPointF p)
{
    hasCursor_ = true;
    cursor_ = p;
    update();
    emit cursorMoved(p);
}

void LinkedViews::clearCursor()
{
    hasCursor_ = false;
    update();
}

QSizeF LinkedViews::imageSize() const
{
    for (const QImage& im : images_)
        if (!im.isNull()) return im.size();
    return {1, 1};
}

std::vector<QRectF> LinkedViews::viewRects() const
{
    const QRectF all = QRectF(rect()).adjusted(2, 2, -2, -2);
    if (mode_ != Mode::SideBySide) return {all};
    std::vector<QRectF> r;
    const int n = std::max(1, static_cast<int>(shown().size()));
    const double gap = 6, w = (all.width() - gap * (n - 1)) / n;
    for (int i = 0; i < n; ++i) r.emplace_back(all.left() + i * (w + gap), all.top(), w, all.height());
    return r;
}

int LinkedViews::viewIndexOfRect(int rect) const
{
    switch (mode_) {
    case Mode::SideBySide: {
        const auto s = shown();
        return rect >= 0 && rect < static_cast<int>(s.size()) ? s[static_cast<std::size_t>(rect)] : rect;
    }
    case Mode::Single: return single_;
    default: return pairA_;
    }
}

double LinkedViews::scaleFor(const QRectF& r) const
{
    const QSizeF s = imageSize();
    return std::min(r.width() / s.width(), r.height() / s.height()) * zoom_;
}

QRectF LinkedViews::imageRectIn(const QRectF& r) const
{
    const double k = scaleFor(r);
    const QSizeF s = imageSize();
    const QPointF topLeft = r.center() - centre_ * k;
    return QRectF(topLeft, s * k);
}

bool LinkedViews::imageToWidget(int index, QPointF p, QPointF& w) const
{
    const auto rects = viewRects();
    for (int i = 0; i < static_cast<int>(rects.size()); ++i) {
        const bool shows = viewIndexOfRect(i) == index || (mode_ == Mode::Swipe || mode_ == Mode::Blend ? index == pairB_ : false);
        if (!shows) continue;
        const QRectF ir = imageRectIn(rects[i]);
        w = ir.topLeft() + p * scaleFor(rects[i]);
        return true;
    }
    return false;
}

bool LinkedViews::widgetToImage(QPointF w, int& index, QPointF& p) const
{
    const auto rects = viewRects();
    for (int i = 0; i < static_cast<int>(rects.size()); ++i) {
        if (!rects[i].contains(w)) continue;
        const QRectF ir = imageRectIn(rects[i]);
        p = (w - ir.topLeft()) / scaleFor(rects[i]);
        index = viewIndexOfRect(i);
        if (mode_ == Mode::Swipe && (w.x() - rects[i].left()) > mix_ * rects[i].width()) index = pairB_;
        const QSizeF s = imageSize();
        return p.x() >= 0 && p.y() >= 0 && p.x() < s.width() && p.y() < s.height();
    }
    return false;
}

void LinkedViews::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 40, 44));
    const auto rects = viewRects();
    auto title = [&](const QRectF& r, const QString& t) {
        const QRectF box(r.left() + 4, r.top() + 4, p.fontMetrics().horizontalAdvance(t) + 10, p.fontMetrics().height() + 4);
        p.fillRect(box, QColor(0, 0, 0, 170));
        p.setPen(Qt::white);
        p.drawText(box, Qt::AlignCenter, t);
    };
    auto draw = [&](const QRectF& r, int index, double opacity = 1.0) {
        if (index < 0 || index >= count()) return;
        if (images_[index].isNull()) {
            p.setPen(QColor(200, 200, 200));
            p.drawText(r, Qt::AlignCenter, tr("%1: not computed yet").arg(titles_.value(index)));
            return;
        }
        p.setOpacity(opacity);
        p.drawImage(imageRectIn(r), images_[index]);
        p.setOpacity(1.0);
    };
    for (int i = 0; i < static_cast<int>(rects.size()); ++i) {
        const QRectF& r = rects[i];
        p.save();
        p.setClipRect(r);
        p.fillRect(r, QColor(20, 20, 22));
        p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 2);
        if (mode_ == Mode::SideBySide || mode_ == Mode::Single) {
            const int index = viewIndexOfRect(i);
            draw(r, index);
            title(r, titles_.value(index));
        } else if (mode_ == Mode::Blend) {
            draw(r, pairB_);
            draw(r, pairA_, mix_);
            title(r, tr("%1 over %2 (%3 %)").arg(titles_.value(pairA_), titles_.value(pairB_)).arg(std::lround(100 * mix_)));
        } else {
            const double xs = r.left() + mix_ * r.width();
            p.save();
            p.setClipRect(QRectF(r.topLeft(), QPointF(xs, r.bottom())));
            draw(r, pairA_);
            p.restore();
            p.save();
            p.setClipRect(QRectF(QPointF(xs, r.top()), r.bottomRight()));
            draw(r, pairB_);
            p.restore();
            p.setPen(QPen(QColor(255, 220, 0), 2));
            p.drawLine(QPointF(xs, r.top()), QPointF(xs, r.bottom()));
            title(r, tr("%1 | %2").arg(titles_.value(pairA_), titles_.value(pairB_)));
        }
        if (hasCursor_) {
            const QRectF ir = imageRectIn(r);
            const QPointF c = ir.topLeft() + cursor_ * scaleFor(r);
            p.setPen(QPen(QColor(0, 0, 0, 200), 3));
            p.drawLine(QPointF(c.x() - 12, c.y()), QPointF(c.x() + 12, c.y()));
            p.drawLine(QPointF(c.x(), c.y() - 12), QPointF(c.x(), c.y() + 12));
            p.setPen(QPen(QColor(255, 60, 60), 1.5));
            p.drawLine(QPointF(c.x() - 12, c.y()), QPointF(c.x() - 3, c.y()));
            p.drawLine(QPointF(c.x() + 3, c.y()), QPointF(c.x() + 12, c.y()));
            p.drawLine(QPointF(c.x(), c.y() - 12), QPointF(c.x(), c.y() - 3));
            p.drawLine(QPointF(c.x(), c.y() + 3), QPointF(c.x(), c.y() + 12));
        }
        p.restore();
        p.setPen(QColor(90, 90, 96));
        p.drawRect(r);
    }
}

void LinkedViews::mouseMoveEvent(QMouseEvent* e)
{
    if (dragging_) {
        const auto rects = viewRects();
        const double k = scaleFor(rects[std::clamp(dragRect_, 0, static_cast<int>(rects.size()) - 1)]);
        centre_ = dragCentre_ - (e->position() - dragFrom_) / k;
        update();
        emit viewChanged();
        return;
    }
    int index = 0;
    QPointF pt;
    if (widgetToImage(e->position(), index, pt)) setCursorPoint(pt);
}

void LinkedViews::mousePressEvent(QMouseEvent* e)
{
    if (mode_ == Mode::Swipe && e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier)) {
        const QRectF r = viewRects().front();
        setMix((e->position().x() - r.left()) / r.width());
        return;
    }
    if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
        dragging_ = true;
        dragFrom_ = e->position();
        dragCentre_ = centre_;
        const auto rects = viewRects();
        dragRect_ = 0;
        for (int i = 0; i < static_cast<int>(rects.size()); ++i)
            if (rects[i].contains(e->position())) dragRect_ = i;
        setCursor(Qt::ClosedHandCursor);
    }
}

void LinkedViews::mouseReleaseEvent(QMouseEvent*)
{
    dragging_ = false;
    unsetCursor();
}

void LinkedViews::wheelEvent(QWheelEvent* e)
{
    int index = 0;
    QPointF before;
    if (!widgetToImage(e->position(), index, before)) return;
    const double f = e->angleDelta().y() > 0 ? 1.25 : 0.8;
    const double z = std::clamp(zoom_ * f, 1.0, 64.0);
    // Keep the image point under the mouse where it is.
    const auto rects = viewRects();
    QRectF r = rects.front();
    for (const QRectF& q : rects)
        if (q.contains(e->position())) r = q;
    const double kNew = std::min(r.width() / imageSize().width(), r.height() / imageSize().height()) * z;
    zoom_ = z;
    centre_ = before - (e->position() - r.center()) / kNew;
    if (zoom_ == 1.0) centre_ = QPointF(imageSize().width() / 2, imageSize().height() / 2);
    update();
    emit viewChanged();
}

void LinkedViews::leaveEvent(QEvent*) {}

} // namespace sarsnap::ui
