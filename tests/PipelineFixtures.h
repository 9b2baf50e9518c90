#pragma once
// Synthetic scenes for analytic pipeline tests: DEMs and feature files written by the tests.
#include "sar/SnapshotRequest.h"
#include "scene/Scene.h"

#include <functional>
#include <memory>
#include <string>

namespace sarsnap::test {

/// A geographic DEM of (2 * halfDeg / stepDeg + 1)^2 posts centred on (lat, lon), elevation
/// from f(latDeg, lonDeg).
std::string writeDemFunction(const std::string& path, double lat, double lon, double halfDeg, double stepDeg,
                             const std::function<double(double, double)>& f);

/// Writes a GeoJSON FeatureCollection from raw feature strings.
std::string writeGeoJson(const std::string& path, const std::vector<std::string>& features);

/// GeoJSON polygon feature of a lat/lon box with properties (JSON object text).
std::string boxFeature(double south, double west, double north, double east, const std::string& properties);

/// A request on the scene: patch centre, ownship placed by range (nmi) and bearing (ownship to
/// centre), altitude ft; noise off unless asked; texture off (analytic tests want flat tones).
core::SnapshotRequest analyticRequest(core::LatLon centre, double rangeNmi, double bearingDeg, double altFt, double scaleNmi, int grid);

} // namespace sarsnap::test
