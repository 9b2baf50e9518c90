#include "referees/Referees.h"

#include "base/Error.h"
#include "base/Units.h"
#include "patch/PlanView.h"
#include "patch/Shadows.h"
#include "sar/Incidence.h"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>
#include <opencv2/core.hpp>

#include <chrono>
#include <memory>
#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sarsnap::core {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void must(CPLErr err, const std::string& what)
{
    if (err != CE_None) throw InputError("validate: " + what + ": " + CPLGetLastErrorMsg());
}

void must(int ok, const std::string& what)
{
    if (!ok) throw InputError("validate: " + what);
}

/// Marks pixels within `radius` of a value change in a 0/1 mask.
cv::Mat nearBoundary(const cv::Mat& mask, int radius)
{
    cv::Mat near(mask.size(), CV_8U, cv::Scalar(0));
    for (int r = 0; r < mask.rows; ++r)
        for (int c = 0; c < mask.cols; ++c) {
            const std::uint8_t v = mask.at<std::uint8_t>(r, c);
            bool edge = false;
            if (c + 1 < mask.cols && mask.at<std::uint8_t>(r, c + 1) != v) edge = true;
            if (r + 1 < mask.rows && mask.at<std::uint8_t>(r + 1, c) != v) edge = true;
            if (!edge) continue;
            for (int dr = -radius; dr <= radius + 1; ++dr)
                for (int dc = -radius; dc <= radius + 1; ++dc) {
                    const int rr = r + dr, cc = c + dc;
                    if (rr >= 0 && cc >= 0 && rr < mask.rows && cc < mask.cols) near.at<std::uint8_t>(rr, cc) = 1;
                }
        }
    return near;
}

GDALDatasetUniquePtr voidFilledWindow(const Dem& dem, const std::vector<LatLon>& cover)
{
    double c0 = 1e300, c1 = -1e300, r0 = 1e300, r1 = -1e300;
    for (const LatLon& p : cover) {
        double c = 0, r = 0;
        dem.toPost(p, c, r);
        c0 = std::min(c0, c);
        c1 = std::max(c1, c);
        r0 = std::min(r0, r);
        r1 = std::max(r1, r);
    }
    const int margin = 8;
    const int x0 = std::max(0, static_cast<int>(std::floor(c0)) - margin), y0 = std::max(0, static_cast<int>(std::floor(r0)) - margin);
    const int x1 = std::min(dem.width(), static_cast<int>(std::ceil(c1)) + margin);
    const int y1 = std::min(dem.height(), static_cast<int>(std::ceil(r1)) + margin);
    if (x1 - x0 < 2 || y1 - y0 < 2) throw InputError(describe(dem.path(), "", "the comparison window lies off the DEM"));
    const DemWindow w = readDemWindow(dem, x0, y0, x1 - x0, y1 - y0);
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDatasetUniquePtr ds(mem->Create("", w.width, w.height, 1, GDT_Float32, nullptr));
    const auto& gt = dem.geoTransform();
    double g2[6] = {gt[0] + x0 * gt[1] + y0 * gt[2], gt[1], gt[2], gt[3] + x0 * gt[4] + y0 * gt[5], gt[4], gt[5]};
    ds->SetGeoTransform(g2);
    OGRSpatialReference srs;
    srs.importFromWkt(dem.crsWkt().c_str());
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER); // geotransforms are x = lon/easting first
    ds->SetSpatialRef(&srs);
    if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w.width, w.height, const_cast<float*>(w.values.data()), w.width, w.height,
                                       GDT_Float32, 0, 0) != CE_None)
        throw InputError(describe(dem.path(), "", "cannot copy the DEM window"));
    return ds;
}

/// GRASS r.viewshed on a dataset whose CRS has the observer at (0, 0), in a temporary
/// location; returns the visibility raster (1 visible, 0 not).
GDALDatasetUniquePtr grassViewshed(GDALDataset& dem, double observerHeightM, double curvatureCoeff, double maxDistM)
{
    char tmpl[] = "/tmp/sarsnap-grass-XXXXXX";
    const char* dir = mkdtemp(tmpl);
    if (!dir) throw InputError("validate: cannot create a temporary folder for GRASS");
    const std::string in = std::string(dir) + "/dem.tif", out = std::string(dir) + "/vis.tif";
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr copy(gtiff->CreateCopy(in.c_str(), &dem, FALSE, nullptr, nullptr, nullptr));
    if (!copy) throw InputError("validate: cannot write " + in);
    copy.reset();
    std::ostringstream cmd;
    cmd << std::setprecision(12) << "grass --tmp-location '" << in << "' --exec bash -c \"r.in.gdal -o input='" << in
        << "' output=dem --quiet && g.region raster=dem && r.viewshed -c -r -b input=dem output=vis coordinates=0,0"
        << " observer_elevation=" << observerHeightM << " target_elevation=0 max_distance=" << maxDistM
        << " refraction_coeff=" << 1.0 - curvatureCoeff << " --quiet && r.out.gdal input=vis output='" << out
        << "' format=GTiff --quiet\" > '" << dir << "/grass.log' 2>&1";
    if (std::system(cmd.str().c_str()) != 0) throw InputError("validate: GRASS r.viewshed failed (see " + std::string(dir) + "/grass.log)");
    GDALDatasetUniquePtr vis(GDALDataset::Open(out.c_str(), GDAL_OF_RASTER));
    if (!vis) throw InputError("validate: GRASS wrote no " + out);
    // Read into memory so the folder can go.
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDatasetUniquePtr m(mem->CreateCopy("", vis.get(), FALSE, nullptr, nullptr, nullptr));
    vis.reset();
    std::filesystem::remove_all(dir);
    return m;
}

std::string aeqdOn(LatLon p)
{
    std::ostringstream s;
    s << std::setprecision(15) << "+proj=aeqd +lat_0=" << p.latDeg << " +lon_0=" << p.lonDeg
      << " +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs";
    return s.str();
}

} // namespace

bool grassAvailable() { return std::system("command -v grass >/dev/null 2>&1") == 0; }

std::string ViewshedCase::demPath(const std::string& dataDir) const
{
    std::string d = dem;
    if (auto p = d.find("{DATA}"); p != std::string::npos) return d.replace(p, 6, dataDir);
    return dataDir + "/" + d;
}

SnapshotRequest ViewshedCase::request(Fidelity f, int grid) const
{
    SnapshotRequest r;
    r.patch = patchAtRangeBearing(centre, scaleNmi, grid, rangeNmi, bearingDeg, altFt, bearingDeg + 90);
    r.fidelity = f;
    applyFidelity(f, r.params);
    return r;
}

const std::vector<ViewshedCase>& standardViewshedCases()
{
    static const std::vector<ViewshedCase> cases = {
        {"sao_tome N 20 nmi 15000 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.20, 6.62}, 2.6, 20, 180, 15000},
        {"sao_tome N 40 nmi 30000 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.20, 6.62}, 2.6, 40, 180, 30000},
        {"sao_tome NW 5 nmi 3000 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.30, 6.60}, 2.6, 5, 135, 3000},
        {"sao_tome NW 20 nmi 500 ft", "sao_tome/n00_e006_3arc_v2.dt1", {0.30, 6.60}, 2.6, 20, 135, 500},
        {"monaco S 20 nmi 10000 ft", "/vsizip/{DATA}/monaco/N43E007.hgt.zip/N43E007.hgt", {43.80, 7.40}, 2.6, 20, 0, 10000},
        {"monaco S 40 nmi 30000 ft", "/vsizip/{DATA}/monaco/N43E007.hgt.zip/N43E007.hgt", {43.80, 7.40}, 2.6, 40, 0, 30000},
        {"mt_hood 5 nmi 12000 ft", "mt_hood/lf_elev_220_mt_hood_utm.tif", {45.37, -121.70}, 2.6, 5, 90, 12000},
    };
    return cases;
}

GDALDatasetUniquePtr warpToMemory(GDALDataset& src, std::vector<std::string> args)
{
    args.insert(args.begin(), {"-of", "MEM"});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    GDALWarpAppOptions* wo = GDALWarpAppOptionsNew(argv.data(), nullptr);
    if (!wo) return nullptr;
    GDALDatasetH srcH = GDALDataset::ToHandle(&src);
    int usage = 0;
    GDALDatasetUniquePtr warped(GDALDataset::FromHandle(GDALWarp("", nullptr, 1, &srcH, wo, &usage)));
    GDALWarpAppOptionsFree(wo);
    return warped;
}

ViewshedComparison compareWithViewshed(const std::string& demPath, const SnapshotRequest& request, Referee referee)
{
    GDALAllRegister();
    ViewshedComparison out;
    const auto scene = Scene::fromFiles(demPath, {});
    const PatchGeometry g(request.patch, request.limits);
    const PlanView pv = buildPlanView(*scene, g, PlanViewParams{1, false});
    auto t0 = Clock::now();
    const ShadowResult ours = computeShadows(*scene, g, pv, request.params.shadow);
    out.oursMs = msSince(t0);

    // The referee's DEM: our void-filled posts over the radar-to-patch window, warped to an
    // azimuthal equidistant CRS on the observer at about the DEM's post spacing.
    t0 = Clock::now();
    const Dem& dem = *scene->dems().front();
    const LatLon own = request.patch.ownship.position;
    std::vector<LatLon> cover = {own};
    for (double fr : {0.0, 0.5, 1.0})
        for (double fc : {0.0, 0.5, 1.0}) cover.push_back(g.pixelToLatLon(fr * g.grid(), fc * g.grid()));
    GDALDatasetUniquePtr src = voidFilledWindow(dem, cover);
    const double res = dem.postSpacingM();
    const std::string tsrs = aeqdOn(own), tr = std::to_string(res);
    GDALDatasetUniquePtr warped = warpToMemory(*src, {"-t_srs", tsrs, "-r", "bilinear", "-tr", tr, tr});
    if (!warped) throw InputError(describe(demPath, "", std::string("gdalwarp failed: ") + CPLGetLastErrorMsg()));
    out.warpMs = msSince(t0);
    double wgt[6];
    warped->GetGeoTransform(wgt);
    // Height of the DEM under the observer, for -oz (metres above the DEM).
    double inv[6];
    must(GDALInvGeoTransform(wgt, inv), "the warped DEM's geotransform is not invertible");
    const int ox = static_cast<int>(inv[0]), oy = static_cast<int>(inv[3]);
    if (ox < 0 || oy < 0 || ox >= warped->GetRasterXSize() || oy >= warped->GetRasterYSize())
        throw InputError(describe(demPath, "",
                                  "the observer lies outside the warped DEM (pixel " + std::to_string(ox) + ", " + std::to_string(oy) +
                                      " of " + std::to_string(warped->GetRasterXSize()) + " x " + std::to_string(warped->GetRasterYSize()) +
                                      ")"));
    float under = 0;
    must(warped->GetRasterBand(1)->RasterIO(GF_Read, ox, oy, 1, 1, &under, 1, 1, GDT_Float32, 0, 0), "reading the warped DEM");
    const double oz = g.radarAltM() - under;
    if (oz <= 0) throw InputError("validate: the observer is below the terrain");
    const double cc = request.params.shadow.curvature ? 1.0 - 1.0 / request.params.shadow.kFactor : 0.0;
    const double maxDist = g.centerRangeM() + g.sideM() * 1.5;
    t0 = Clock::now();
    GDALDatasetUniquePtr vis;
    std::uint8_t visibleValue = 255;
    if (referee == Referee::GdalViewshed) {
        vis.reset(GDALDataset::FromHandle(GDALViewshedGenerate(GDALRasterBand::ToHandle(warped->GetRasterBand(1)), "MEM", "", nullptr, 0.0,
                                                               0.0, oz, 0.0, 255, 0, 0, -1, cc, GVM_Edge, maxDist, nullptr, nullptr,
                                                               GVOT_NORMAL, nullptr)));
        if (!vis) throw InputError(describe(demPath, "", std::string("gdal viewshed failed: ") + CPLGetLastErrorMsg()));
    } else {
        vis = grassViewshed(*warped, oz, cc, maxDist);
        visibleValue = 1;
    }
    out.viewshedMs = msSince(t0);
    const int vw = vis->GetRasterXSize(), vh = vis->GetRasterYSize();
    std::vector<std::uint8_t> v(static_cast<std::size_t>(vw) * vh);
    must(vis->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, vw, vh, v.data(), vw, vh, GDT_Byte, 0, 0), "reading the viewshed");
    double vgt[6], vinv[6];
    vis->GetGeoTransform(vgt);
    must(GDALInvGeoTransform(vgt, vinv), "the viewshed's geotransform is not invertible");

    // Its visibility at our pixel centres.
    const int N = g.grid();
    cv::Mat theirs(N, N, CV_8U);
    const GeographicLib::AzimuthalEquidistant aeqd(GeographicLib::Geodesic::WGS84());
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) {
            const LatLon p = g.pixelToLatLon(r + 0.5, c + 0.5);
            double x = 0, y = 0;
            aeqd.Forward(own.latDeg, own.lonDeg, p.latDeg, p.lonDeg, x, y);
            const int px = static_cast<int>(std::floor(vinv[0] + vinv[1] * x + vinv[2] * y));
            const int py = static_cast<int>(std::floor(vinv[3] + vinv[4] * x + vinv[5] * y));
            const bool in = px >= 0 && py >= 0 && px < vw && py < vh;
            theirs.at<std::uint8_t>(r, c) = in && v[static_cast<std::size_t>(py) * vw + px] == visibleValue ? 1 : 0;
        }
    const int radius = std::max(1, static_cast<int>(std::ceil(res / g.pixelSizeM())));
    const cv::Mat near = nearBoundary(ours.mask, radius) | nearBoundary(theirs, radius);
    long agree = 0, rawAgree = 0;
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) {
            rawAgree += ours.mask.at<std::uint8_t>(r, c) == theirs.at<std::uint8_t>(r, c);
            if (near.at<std::uint8_t>(r, c)) {
                ++out.excluded;
                continue;
            }
            ++out.counted;
            agree += ours.mask.at<std::uint8_t>(r, c) == theirs.at<std::uint8_t>(r, c);
        }
    out.agreement = out.counted ? static_cast<double>(agree) / out.counted : 0;
    out.rawAgreement = static_cast<double>(rawAgree) / (N * N);
    out.litFraction = cv::countNonZero(ours.mask) / static_cast<double>(N * N);
    out.visibleFraction = cv::countNonZero(theirs) / static_cast<double>(N * N);
    return out;
}

namespace {

/// The quarter turn of a north-up grid that brings the light's azimuth (degrees true, the
/// direction the light comes from) to the bottom of the grid, where incidenceDot's collimated
/// radar is; -1: none (already there). Throws unless the azimuth is a multiple of 90 degrees.
int quarterTurnBringingToBottom(double azimuthDeg)
{
    const double a = std::fmod(std::fmod(azimuthDeg, 360.0) + 360.0, 360.0);
    const long q = std::lround(a / 90.0);
    if (std::abs(a - 90.0 * q) > 1e-9)
        throw InputError("validate hillshade: --azimuth must be 0, 90, 180 or 270 degrees (the patch grid is the DEM's own "
                         "grid turned by quarter turns), got " +
                         [&] {
                             std::ostringstream o;
                             o << azimuthDeg;
                             return o.str();
                         }());
    switch (q % 4) {
    case 0: return cv::ROTATE_180;                 // north to the bottom
    case 1: return cv::ROTATE_90_CLOCKWISE;        // east (right) to the bottom
    case 3: return cv::ROTATE_90_COUNTERCLOCKWISE; // west (left) to the bottom
    default: return -1;                            // south is the bottom already
    }
}

int inverseTurn(int turn)
{
    if (turn == cv::ROTATE_90_CLOCKWISE) return cv::ROTATE_90_COUNTERCLOCKWISE;
    if (turn == cv::ROTATE_90_COUNTERCLOCKWISE) return cv::ROTATE_90_CLOCKWISE;
    return turn;
}

cv::Mat turned(const cv::Mat& m, int turn)
{
    if (turn < 0) return m.clone();
    cv::Mat out;
    cv::rotate(m, out, turn);
    return out;
}

/// A patch whose grid is `surface` (square, `postM` metres a post) centred on `centre`, with the
/// radar `rangeNmi` away beyond the grid's bottom edge, high enough that the flat-earth
/// depression to the centre post (elevation `centreElevationM`) is `altitudeDeg`.
PatchGeometry patchOnGrid(LatLon centre, int n, double postM, double rangeNmi, double altitudeDeg, double centreElevationM)
{
    GeometryLimits limits;
    limits.maxGrid = std::max(limits.maxGrid, n);
    limits.maxScaleNmi = std::max(limits.maxScaleNmi, 2 * n * postM / kMetresPerNmi);
    limits.maxRangeNmi = std::max(limits.maxRangeNmi, rangeNmi);
    const double scaleNmi = n * postM / kMetresPerNmi;
    PatchRequest r = patchAtRangeBearing(centre, scaleNmi, n, rangeNmi, 0.0, 10000, 90.0);
    const PatchGeometry first(r, limits);
    const double cd = std::hypot(first.radarX(), first.radarY());
    r.ownship.altFt = (centreElevationM + cd * std::tan(altitudeDeg * kDegToRad)) / 0.3048;
    return PatchGeometry(r, limits);
}

double grey(double dot) { return dot <= 0 ? 1.0 : 1.0 + 254.0 * dot; }

} // namespace

HillshadeComparison compareWithHillshade(const std::string& demPath, double azimuthDeg, double altitudeDeg, double radarRangeNmi)
{
    GDALAllRegister();
    HillshadeComparison out;
    const int turn = quarterTurnBringingToBottom(azimuthDeg);
    GDALDatasetUniquePtr ds(GDALDataset::Open(demPath.c_str(), GDAL_OF_RASTER));
    if (!ds) throw InputError(describe(demPath, "", "cannot open"));
    const OGRSpatialReference* crs = ds->GetSpatialRef();
    if (!crs || crs->IsGeographic())
        throw InputError(describe(demPath, "", "the hillshade comparison needs a projected DEM (metres on its own grid)"));
    const int W = ds->GetRasterXSize(), H = ds->GetRasterYSize();
    double gt[6];
    must(ds->GetGeoTransform(gt), "reading the geotransform of " + demPath);
    const double dx = std::abs(gt[1]), dy = std::abs(gt[5]);
    if (gt[2] != 0 || gt[4] != 0 || gt[1] <= 0 || gt[5] >= 0 || std::abs(dx - dy) > 1e-9 * dx)
        throw InputError(describe(demPath, "", "the hillshade comparison needs a north-up grid of square posts"));
    cv::Mat z(H, W, CV_32F);
    must(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, W, H, z.data, W, H, GDT_Float32, 0, 0), "reading " + demPath);

    const std::string az = std::to_string(azimuthDeg), alt = std::to_string(altitudeDeg);
    std::vector<std::string> args = {"-of", "MEM", "-alg", "Horn", "-az", az, "-alt", alt};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    GDALDEMProcessingOptions* o = GDALDEMProcessingOptionsNew(argv.data(), nullptr);
    auto t0 = Clock::now();
    GDALDatasetUniquePtr hs(
        GDALDataset::FromHandle(GDALDEMProcessing("", GDALDataset::ToHandle(ds.get()), "hillshade", nullptr, o, nullptr)));
    out.gdaldemMs = msSince(t0);
    GDALDEMProcessingOptionsFree(o);
    if (!hs) throw InputError(describe(demPath, "", std::string("gdaldem hillshade failed: ") + CPLGetLastErrorMsg()));
    std::vector<std::uint8_t> ref(static_cast<std::size_t>(W) * H);
    must(hs->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, W, H, ref.data(), W, H, GDT_Byte, 0, 0), "reading the hillshade");

    // Ours is what the pipeline runs: incidenceDot on a patch whose grid is the DEM's own posts.
    // Its patches are square and lit from their near edge (the bottom row), so the DEM is padded
    // to a square (edge posts repeated; no compared pixel's 3 x 3 neighbourhood reaches the
    // padding) and turned by quarter turns until the light's azimuth is at the bottom. Collimated
    // illumination on a flat earth, the radar placed so that the direction to the centre post is
    // at the given altitude: the light gdaldem assumes.
    const int n = std::max(W, H), padTop = (n - H) / 2, padLeft = (n - W) / 2;
    cv::Mat square;
    cv::copyMakeBorder(z, square, padTop, n - H - padTop, padLeft, n - W - padLeft, cv::BORDER_REPLICATE);
    const cv::Mat grid = turned(square, turn);
    double cE = gt[0] + (W / 2.0) * gt[1], cN = gt[3] + (H / 2.0) * gt[5];
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference demCrs(*crs);
    demCrs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&demCrs, &wgs84));
    if (!ct || !ct->Transform(1, &cE, &cN)) throw InputError(describe(demPath, "", "cannot place the DEM's centre on WGS84"));
    const LatLon centre{cN, cE};
    const double rangeNmi = radarRangeNmi > 0 ? radarRangeNmi : 40.0;
    const PatchGeometry g = patchOnGrid(centre, n, dx, rangeNmi, altitudeDeg, grid.at<float>(n / 2, n / 2));
    IncidenceParams collimated;
    collimated.collimated = true;
    EarthModel flat;
    flat.curved = false;
    t0 = Clock::now();
    const cv::Mat oursTurned = incidenceDot(g, grid, collimated, flat);
    out.oursMs = msSince(t0);
    const cv::Mat ours = turned(oursTurned, inverseTurn(turn))(cv::Rect(padLeft, padTop, W, H));

    double sum2 = 0;
    for (int r = 1; r < H - 1; ++r)
        for (int c = 1; c < W - 1; ++c) {
            const std::uint8_t theirs = ref[static_cast<std::size_t>(r) * W + c];
            if (theirs == 0) continue; // nodata
            const double diff = std::abs(grey(ours.at<float>(r, c)) - theirs);
            out.maxDiffGrey = std::max(out.maxDiffGrey, diff);
            sum2 += diff * diff;
            ++out.pixels;
        }
    out.rmsGrey = out.pixels ? std::sqrt(sum2 / out.pixels) : 0;

    // The pipeline's own choice against collimated light: the per-pixel direction to a radar at
    // radarRangeNmi (4/3 earth, as snapshots use) over a 2.6 nmi patch of posts at the grid's
    // centre, both from incidenceDot on the same patch.
    if (radarRangeNmi > 0) {
        const int m = std::min(n, static_cast<int>(std::lround(2.6 * kMetresPerNmi / dx)));
        const int o0 = (n - m) / 2;
        const cv::Mat sub = grid(cv::Rect(o0, o0, m, m)).clone();
        const PatchGeometry gp = patchOnGrid(centre, m, dx, radarRangeNmi, altitudeDeg, sub.at<float>(m / 2, m / 2));
        const EarthModel earth;
        IncidenceParams perPixel;
        const cv::Mat a = incidenceDot(gp, sub, perPixel, earth), b = incidenceDot(gp, sub, collimated, earth);
        double sumPP = 0;
        long count = 0;
        for (int r = 1; r < m - 1; ++r)
            for (int c = 1; c < m - 1; ++c) {
                const double pp = std::abs(grey(a.at<float>(r, c)) - grey(b.at<float>(r, c)));
                out.perPixelVsCollimatedMaxGrey = std::max(out.perPixelVsCollimatedMaxGrey, pp);
                sumPP += pp * pp;
                ++count;
            }
        out.perPixelVsCollimatedRmsGrey = count ? std::sqrt(sumPP / count) : 0;
    }
    return out;
}

} // namespace sarsnap::core
