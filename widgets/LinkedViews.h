#pragma once
// Several images of one ground patch on the same grid (SAR, visual, IR), shown side by side, one
// at a time (flip), or two overlaid (swipe or blend), with one zoom and pan for all and a linked
// cursor: a crosshair at the same image point, hence the same ground point, in every view.
// Image points are (column, row) in pixels with pixel centres at +0.5, the patch geometry's
// convention, so PatchGeometry::pixelToLatLon(row, col) names the ground point.
#include <QImage>
#include <QPointF>
#include <QStringList>
#include <QWidget>

#include <vector>

namespace sarsnap::ui {

class LinkedViews : public QWidget {
    Q_OBJECT
public:
    enum class Mode { SideBySide, Single, Swipe, Blend };
    explicit LinkedViews(QWidget* parent = nullptr);

    /// The images (all the same size; a null image shows as "not computed") and their titles.
    void setImages(const std::vector<QImage>& images, const QStringList& titles);
    void setImage(int index, const QImage& image);
    int count() const { return static_cast<int>(images_.size()); }
    /// Which views may show (indices into the images, in display order); empty = all. The
    /// trainee view shows only the sensors the instructor allows.
    void setShown(const std::vector<int>& indices);
    std::vector<int> shown() const;
    void setMode(Mode m);
    Mode mode() const { return mode_; }
    /// The view shown in Single mode; the two overlaid in Swipe and Blend (a over b).
    void setSingle(int index);
    int single() const { return single_; }
    void setPair(int a, int b);
    /// Swipe position (0..1 of the width showing a) or blend weight of a (0..1).
    void setMix(double f);
    double mix() const { return mix_; }
    /// Zoom (1 = the image fits its view) about the image point at the views' centres.
    void setZoom(double zoom, QPointF centreImagePoint);
    double zoom() const { return zoom_; }
    QPointF centre() const { return centre_; }
    void resetView();

    /// The linked cursor, an image point (or none).
    void setCursorPoint(QPointF imagePoint);
    void clearCursor();
    bool hasCursor() const { return hasCursor_; }
    QPointF cursorPoint() const { return cursor_; }

    /// Rectangles of the views in widget coordinates (one per view shown).
    std::vector<QRectF> viewRects() const;
    /// Which view (index into the images) shows in rect i of viewRects().
    int viewIndexOfRect(int rect) const;
    /// Widget position of an image point in view `index`, when that view is shown.
    bool imageToWidget(int index, QPointF imagePoint, QPointF& widgetPoint) const;
    /// The image point under a widget position, and the view it is in.
    bool widgetToImage(QPointF widgetPoint, int& index, QPointF& imagePoint) const;

signals:
    void cursorMoved(QPointF imagePoint);
    void viewChanged();

protected:
    void paintEvent(QPaintEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void leaveEvent(QEvent*) override;
    QSize sizeHint() const override { return {900, 340}; }

private:
    QSizeF imageSize() const;
    double scaleFor(const QRectF& r) const;
    QRectF imageRectIn(const QRectF& r) const;
    std::vector<QImage> images_;
    std::vector<int> shown_; ///< empty = all
    QStringList titles_;
    Mode mode_ = Mode::SideBySide;
    int single_ = 0, pairA_ = 0, pairB_ = 1;
    double mix_ = 0.5, zoom_ = 1.0;
    QPointF centre_;
    bool hasCursor_ = false;
    QPointF cursor_;
    bool dragging_ = false;
    QPointF dragFrom_, dragCentre_;
    int dragRect_ = 0;
};

} // namespace sarsnap::ui
