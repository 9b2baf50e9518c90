#pragma once
// Writes a snapshot as files: PREFIX.png (8-bit, gain applied), PREFIX.tif (8-bit GeoTIFF in a
// local azimuthal equidistant CRS centred on the patch with a rotated geotransform, so every
// pixel lands where it is on the ground), PREFIX.json (request, geometry, timings) and, with
// layers, float32 GeoTIFFs of every intermediate layer on the same grid.
#include "base/AtomicFiles.h"
#include "sar/Snapshot.h"

#include <array>
#include <string>
#include <vector>

namespace sarsnap::core {

/// PROJ string of the patch's local CRS: azimuthal equidistant centred on the patch, WGS84.
std::string patchCrsProj4(const PatchGeometry& g);
/// GDAL geotransform of the line-of-sight-up grid in that CRS.
std::array<double, 6> patchGeoTransform(const PatchGeometry& g);

/// The layers written with `layers`, as PREFIX_<name>.tif.
inline constexpr const char* kLayerNames[] = {"elevation", "height", "reflectivity", "shadow", "incidence", "prenoise"};

/// The paths writeSnapshot(prefix, layers) writes (to check them against the run's inputs first).
std::vector<std::string> snapshotOutputPaths(const std::string& prefix, bool layers);

/// Writes the files all or nothing and returns their paths. Throws InputError naming a file it
/// cannot write; then no file of the set is left, and files of an earlier export stay as they were.
std::vector<std::string> writeSnapshot(const Snapshot& s, const std::string& prefix, bool layers);
/// The same files added to a set the caller commits (so other sensors' files join the same
/// all-or-nothing set).
void addSnapshotFiles(const Snapshot& s, const std::string& prefix, bool layers, AtomicFiles& files);

/// The JSON summary written to PREFIX.json.
nlohmann::json snapshotSummary(const Snapshot& s);

/// Writes one layer (any single-channel cv::Mat) as a GeoTIFF on the patch grid: CV_8U as Byte,
/// everything else as Float32.
/// `shownPath`, when given, is the name errors use (the final name of a temporary `path`).
void writeLayerTiff(const PatchGeometry& g, const cv::Mat& layer, const std::string& path, const std::string& shownPath = {});

} // namespace sarsnap::core
