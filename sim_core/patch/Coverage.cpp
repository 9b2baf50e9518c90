#include "patch/Coverage.h"

#include "base/Error.h"
#include "base/Units.h"
#include "patch/PatchParams.h"
#include "patch/PlanView.h"
#include "patch/RadialShadows.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <sstream>

namespace sarsnap::core {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

PatchRequest framePatch(const CoverageRequest& r)
{
    PatchRequest p;
    p.center = r.ownship;
    p.scaleNmi = 2 * r.radiusNmi;
    p.grid = r.cells;
    p.ownship.position = r.ownship;
    p.ownship.altFt = r.altFt;
    p.ownship.headingDeg = 0; // the radar over the centre: the frame follows the heading, so north up
    return p;
}

GeometryLimits frameLimits()
{
    GeometryLimits l;
    l.maxScaleNmi = 2 * 40.0 + 1e-9;
    l.minScaleNmi = 2.0;
    return l;
}

} // namespace

void validateCoverageRequest(const CoverageRequest& r)
{
    auto refuse = [](const std::string& field, double v, const std::string& range) {
        throw InputError(describe("coverage", field, num(v) + " is not allowed: must be " + range));
    };
    if (!std::isfinite(r.ownship.latDeg) || std::abs(r.ownship.latDeg) > 89) refuse("ownship.lat", r.ownship.latDeg, "-89..89 degrees");
    if (!std::isfinite(r.ownship.lonDeg) || std::abs(r.ownship.lonDeg) > 360) refuse("ownship.lon", r.ownship.lonDeg, "-360..360 degrees");
    if (!std::isfinite(r.altFt) || r.altFt <= 0 || r.altFt > 100000) refuse("ownship.altFt", r.altFt, "above 0 and at most 100000 ft MSL");
    if (!std::isfinite(r.radiusNmi) || r.radiusNmi < 1 || r.radiusNmi > 40) refuse("radiusNmi", r.radiusNmi, "1..40 nmi");
    if (r.cells < 64 || r.cells > 4096) refuse("cells", r.cells, "64..4096 cells a side");
    if (!std::isfinite(r.kFactor) || r.kFactor < 0.5 || r.kFactor > 10) refuse("kFactor", r.kFactor, "0.5..10");
}

Coverage computeCoverage(const Scene& scene, const CoverageRequest& request, const Progress* progress)
{
    validateCoverageRequest(request);
    const auto t0 = Clock::now();
    const std::clock_t cpu0 = std::clock();
    Coverage out;
    out.request = request;
    auto g = std::make_shared<const PatchGeometry>(framePatch(request), frameLimits());
    out.geometry = g;
    const int N = request.cells;

    // Terrain at the cell centres: DEM post coordinates exact on a lattice every kStep cells,
    // bilinear in between (the frame -> DEM map is smooth over a few kilometres: the plan view's
    // lattice checks an ECEF tolerance of 1 cm, which the earth's own curvature exceeds over
    // cells of 100 m and more, and coverage needs no ECEF), then bilinear on one window of posts.
    const Dem& dem = demForPatch(scene, *g);
    constexpr int kStep = 8;
    const int nodes = N / kStep + 2;
    std::vector<double> nodePos(nodes);
    for (int k = 0; k < nodes; ++k) nodePos[k] = std::min(k * kStep + 0.5, N - 0.5);
    std::vector<LatLon> pts(static_cast<std::size_t>(nodes) * nodes);
    for (int a = 0; a < nodes; ++a)
        for (int b = 0; b < nodes; ++b) pts[static_cast<std::size_t>(a) * nodes + b] = g->pixelToLatLon(nodePos[a], nodePos[b]);
    std::vector<double> nodeCol(pts.size()), nodeRow(pts.size());
    dem.toPostMany(pts.data(), pts.size(), nodeCol.data(), nodeRow.data());
    checkCancel(progress);
    std::vector<double> pcCol(static_cast<std::size_t>(N) * N), pcRow(pcCol.size());
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            const int a = std::min(r / kStep, nodes - 2);
            const double fy = (r + 0.5 - nodePos[a]) / (nodePos[a + 1] - nodePos[a]);
            for (int c = 0; c < N; ++c) {
                const int b = std::min(c / kStep, nodes - 2);
                const double fx = (c + 0.5 - nodePos[b]) / (nodePos[b + 1] - nodePos[b]);
                const std::size_t i00 = static_cast<std::size_t>(a) * nodes + b, i10 = i00 + nodes;
                const std::size_t i = static_cast<std::size_t>(r) * N + c;
                pcCol[i] =
                    (1 - fy) * ((1 - fx) * nodeCol[i00] + fx * nodeCol[i00 + 1]) + fy * ((1 - fx) * nodeCol[i10] + fx * nodeCol[i10 + 1]);
                pcRow[i] =
                    (1 - fy) * ((1 - fx) * nodeRow[i00] + fx * nodeRow[i00 + 1]) + fy * ((1 - fx) * nodeRow[i10] + fx * nodeRow[i10 + 1]);
            }
        }
    });
    // Bilinear through a DemSampler per band of rows: it reads only the blocks it touches and
    // takes the DEM's lock per block, not for one window of the whole disc (which would hold
    // the lock for as long as the DEM takes to decode, stalling the GUI's own DEM queries).
    out.elevation.create(N, N, CV_32F);
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        DemSampler sampler(dem);
        for (int r = rows.start; r < rows.end; ++r) {
            float* e = out.elevation.ptr<float>(r);
            for (int c = 0; c < N; ++c) {
                const std::size_t i = static_cast<std::size_t>(r) * N + c;
                e[c] = static_cast<float>(sampler.at(pcCol[i], pcRow[i]).elevationM);
            }
        }
    });
    checkCancel(progress);
    out.groundUnderOwnshipM = scene.elevation(request.ownship).elevationM;
    const double altM = ftToM(request.altFt);
    if (altM <= out.groundUnderOwnshipM)
        throw InputError(
            describe("coverage", "ownship.altFt",
                     num(request.altFt) + " ft is at or below the terrain under the ownship (" + num(out.groundUnderOwnshipM) + " m)"));
    out.terrainMs = msSince(t0);

    // The visibility engine, radial from the radar at the centre, stopping at the radius.
    const auto t1 = Clock::now();
    ShadowParams sp;
    sp.sweep = SweepKind::Radial;
    sp.curvature = request.curvature;
    sp.kFactor = request.kFactor;
    sp.intrapatchGrid = 0;
    sp.reportDistance = false;
    const double radiusM = nmiToM(request.radiusNmi);
    const RadialShadowResult rad =
        radialShadows(scene, *g, out.elevation, sp, progress, 30, 100, RadialOptions{radiusM, 0.5 * g->pixelSizeM()});
    out.rays = rad.rays;
    out.seen = rad.mask;
    long inside = 0, seen = 0;
    const double half = N / 2.0, p = g->pixelSizeM();
    for (int r = 0; r < N; ++r) {
        std::uint8_t* s = out.seen.ptr<std::uint8_t>(r);
        const double y = (half - r - 0.5) * p;
        for (int c = 0; c < N; ++c) {
            const double x = (c + 0.5 - half) * p;
            if (x * x + y * y > radiusM * radiusM) {
                s[c] = kCoverageOutside;
                continue;
            }
            ++inside;
            seen += s[c];
        }
    }
    out.seenFraction = inside > 0 ? static_cast<double>(seen) / inside : 0;
    const EarthModel earth{request.curvature, request.kFactor};
    out.horizonM = request.curvature ? std::sqrt(g->twoEffectiveRadiusM(earth) * altM) : 0;
    out.sweepMs = msSince(t1);
    out.totalMs = msSince(t0);
    out.cpuMs = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    return out;
}

std::uint8_t coverageAt(const Coverage& c, LatLon p)
{
    if (!c.geometry || c.seen.empty()) return kCoverageOutside;
    double row = 0, col = 0;
    c.geometry->latLonToPixel(p, row, col);
    const int r = static_cast<int>(std::floor(row)), k = static_cast<int>(std::floor(col));
    if (r < 0 || k < 0 || r >= c.seen.rows || k >= c.seen.cols) return kCoverageOutside;
    return c.seen.at<std::uint8_t>(r, k);
}

} // namespace sarsnap::core
