#pragma once
// The radar coverage (sim_core patch/Coverage.h) as a map layer: hidden ground shaded dark
// violet, seen ground left as the basemap shows it, nothing beyond the radius. The coverage
// grid is north-up in an azimuthal-equidistant frame on the ownship while the map is
// equirectangular, so the image is drawn in tiles of 32 x 32 cells, each mapped by the
// projective transform of its own four corners (a few metres off at 40 nmi, not a few hundred),
// once per viewport into a cached screen-sized image.
#include "MapLayer.h"
#include "patch/Coverage.h"

#include <QImage>

#include <memory>

namespace sarsnap::ui {

class CoverageOverlay : public MapLayer {
public:
    explicit CoverageOverlay(std::shared_ptr<const core::Coverage> coverage, int opacity = 150);
    void paint(QPainter& p, const MapViewport& v) const override;
    const core::Coverage& coverage() const { return *coverage_; }
    /// The colour image painted (ARGB32, one pixel per cell).
    const QImage& image() const { return image_; }

private:
    void render(const MapViewport& v) const;
    std::shared_ptr<const core::Coverage> coverage_;
    QImage image_;
    // The overlay as last drawn for a viewport: repaints of an unchanged view (progress, cursor)
    // are one blit; only a pan, a zoom or a resize re-renders the tiles.
    mutable QImage cache_;
    mutable MapViewport cachedFor_;
};

} // namespace sarsnap::ui
