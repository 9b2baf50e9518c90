#pragma once
// A plan view of a scene's terrain: hillshade (Horn gradient, light from the north-west) with
// the sea tinted blue; the map view's background.
#include <QImage>

#include <memory>

namespace sarsnap::core {
class Scene;
}

namespace sarsnap::ui {

/// Renders the scene's first DEM extent at `size` pixels wide (height by aspect).
QImage renderTerrainOverview(const core::Scene& scene, int width);

} // namespace sarsnap::ui
