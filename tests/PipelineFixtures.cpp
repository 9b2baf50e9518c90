#include "PipelineFixtures.h"

#include "base/Units.h"
#include "TestSupport.h"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace sarsnap::test {

std::string writeDemFunction(const std::string& path, double lat, double lon, double halfDeg, double stepDeg,
                             const std::function<double(double, double)>& f)
{
    const int n = static_cast<int>(std::lround(2 * halfDeg / stepDeg)) + 1;
    std::vector<float> v(static_cast<std::size_t>(n) * n);
    const double north = lat + halfDeg, west = lon - halfDeg;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) v[static_cast<std::size_t>(r) * n + c] = static_cast<float>(f(north - r * stepDeg, west + c * stepDeg));
    const double gt[6] = {west - stepDeg / 2, stepDeg, 0, north + stepDeg / 2, 0, -stepDeg};
    writeRaster(path, n, n, gt, 4326, v);
    return path;
}

std::string writeGeoJson(const std::string& path, const std::vector<std::string>& features)
{
    std::ofstream out(path);
    out << R"({"type":"FeatureCollection","features":[)";
    for (std::size_t i = 0; i < features.size(); ++i) out << (i ? "," : "") << features[i];
    out << "]}";
    return path;
}

std::string boxFeature(double s, double w, double n, double e, const std::string& properties)
{
    std::ostringstream o;
    o << std::setprecision(12) << R"({"type":"Feature","properties":)" << properties << R"(,"geometry":{"type":"Polygon","coordinates":[[[)"
      << w << "," << s << "],[" << e << "," << s << "],[" << e << "," << n << "],[" << w << "," << n << "],[" << w << "," << s << "]]]}}";
    return o.str();
}

core::SnapshotRequest analyticRequest(core::LatLon centre, double rangeNmi, double bearingDeg, double altFt, double scaleNmi, int grid)
{
    core::SnapshotRequest r;
    r.patch = core::patchAtRangeBearing(centre, scaleNmi, grid, rangeNmi, bearingDeg, altFt, bearingDeg - 90); // broadside: no blur
    r.mode = "noiseless";
    r.params.planView.texture = false;
    return r;
}

} // namespace sarsnap::test
