#pragma once
// Something drawn on the instructor's map between the basemap and the symbols (the radar
// coverage, exercise targets): paints into any QPainter for a viewport, like MapPainter.
#include "MapPainter.h"

class QPainter;

namespace sarsnap::ui {

class MapLayer {
public:
    virtual ~MapLayer() = default;
    virtual void paint(QPainter& p, const MapViewport& v) const = 0;
};

} // namespace sarsnap::ui
