#pragma once
// Writes the visual and IR plan views on the SAR's georeference (output/SnapshotWriter.h's local
// azimuthal equidistant CRS and rotated geotransform): PREFIX_visual.png and PREFIX_visual.tif
// (RGB), PREFIX_ir.tif (band 1 float32 surface temperature in kelvin, band 2 float32 band
// radiance in W/(m^2 sr)), PREFIX_ir.png (white-hot, automatic gain) and PREFIX_sensors.json
// (sun, environment, timings, the thermal tables' figures).
#include "base/AtomicFiles.h"
#include "sensors/SensorViews.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sarsnap::core {

std::vector<std::string> sensorOutputPaths(const std::string& prefix, const SensorSet& sensors);
/// Adds the files to `files` (the caller commits them with the SAR's); InputError naming a file
/// that cannot be written.
void addSensorFiles(const SensorViews& v, const std::string& prefix, AtomicFiles& files);
nlohmann::json sensorSummary(const SensorViews& v);

} // namespace sarsnap::core
