#pragma once
// A plan view of a scene's terrain: hillshade (Horn gradient, light from the north-west) with
// the sea tinted blue. The rendering is a plain function so it can be tested without a window;
// the widget only paints the image it is given. Issue 6's map view grows from here.
#include <QImage>
#include <QWidget>

#include <memory>

namespace sarsnap::core { class Scene; }

namespace sarsnap::ui {

/// Renders the scene's first DEM extent at `size` pixels wide (height by aspect).
QImage renderTerrainOverview(const core::Scene& scene, int width);

class TerrainOverview : public QWidget {
    Q_OBJECT
public:
    explicit TerrainOverview(QWidget* parent = nullptr);
    void setImage(const QImage& image);
    const QImage& image() const { return image_; }
    QSize sizeHint() const override { return {640, 480}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    QImage image_;
};

} // namespace sarsnap::ui
