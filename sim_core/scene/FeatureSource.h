#pragma once
// Reads features from any OGR vector source (GeoPackage, Shapefile, GeoJSON, OSM .osm/.pbf,
// SQLite; .gz is opened through /vsigzip/), reprojects them to WGS84 and maps their attributes to
// SAR features with a FeatureMapping. Multi-geometries are split into parts.
#include "scene/Feature.h"
#include "scene/FeatureMapping.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sarsnap::core {

struct FeatureLoadReport {
    std::string path;
    std::int64_t read = 0;              ///< source features read
    std::int64_t mapped = 0;            ///< SAR features produced (after splitting multi-geometries)
    std::int64_t unmapped = 0;          ///< source features no rule matched (ignored)
    std::int64_t heightFromDefault = 0; ///< buildings etc. whose height came from a default rule
};

/// Loads every layer (or just `layers` when non-empty). `sarOnly` forces the SAR-only flag on
/// all features of the source. Throws InputError naming the file when OGR cannot open it.
std::vector<Feature> loadFeatures(const std::string& path, const FeatureMapping& mapping, const std::vector<std::string>& layers,
                                  bool sarOnly, FeatureLoadReport* report = nullptr);

/// The mapping a bare feature file most likely needs: "osm" for OSM files and for sources with
/// OSM-style tag columns, "bgt" for Dutch BGT layers, "dfad" where FID/SMC fields exist.
std::string guessMappingName(const std::string& path);

/// GDAL path for a user path: /vsigzip/ for .gz files; /vsizip/ for .zip files, with the member
/// named when the archive holds one file.
std::string gdalPathFor(const std::string& path);

} // namespace sarsnap::core
