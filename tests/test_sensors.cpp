// The visual and IR sensors: the sun against published NOAA / NREL SPA / Meeus values,
// the thermal model against analytic cases (steady state, energy residual, thermal inertia,
// lag of the daily maximum, clear and cloudy nights), band radiance against numerical Planck
// integration, sun shadows by the radar's engine against the wall's analytic shadow, a building
// corner on the same pixel in the SAR, visual and IR files, and the stage caching.
#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/Units.h"
#include "output/SensorWriter.h"
#include "output/SnapshotWriter.h"
#include "PipelineFixtures.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "sensors/Atmosphere.h"
#include "sensors/BandRadiance.h"
#include "sensors/MaterialColours.h"
#include "sensors/SensorPipeline.h"
#include "sensors/SensorSurface.h"
#include "sensors/SolarPosition.h"
#include "sensors/ThermalModel.h"
#include "TestSupport.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

const LatLon kCentre{35.0, 20.0};
constexpr double kGround = 100.0;
constexpr double kMPerDegLat = 110950.0; // at 35 N, to place features

std::shared_ptr<Scene> flatScene(const std::string& dir, const std::vector<std::string>& features)
{
    const std::string dem =
        writeDemFunction(dir + "/flat.tif", kCentre.latDeg, kCentre.lonDeg, 0.3, 0.001, [](double, double) { return kGround; });
    if (features.empty()) return Scene::fromFiles(dem, {});
    return Scene::fromFiles(dem, {writeGeoJson(dir + "/features.geojson", features)});
}

ThermalMaterial material(const std::string& name) { return ThermalTable::loadDefault().forMaterial(name); }

/// A clear summer day at 35 N (the local solar day holding 2026-06-21 12:00 local).
DayForcing summerDay(double cloud = 0)
{
    Environment env;
    env.airTempC = 25;
    env.airSwingK = 10;
    env.humidityPct = 40;
    env.windMs = 2;
    env.cloud = cloud;
    return buildDayForcing(env, parseIsoTime("2026-06-21T12:00", kCentre.lonDeg, "t"), kCentre.latDeg, kCentre.lonDeg);
}

double amplitude(const ColumnRun& r)
{
    const auto [lo, hi] = std::minmax_element(r.surfaceK.begin(), r.surfaceK.end());
    return *hi - *lo;
}

/// Simpson's rule with n (even) intervals.
template <class F> double simpson(F f, double a, double b, int n)
{
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(a + i * h);
    return s * h / 3;
}

} // namespace

class TestSensors : public QObject {
    Q_OBJECT
private slots:
    void solarPositionAgainstPublishedValues();
    void isoTimes();
    void steadyStateEqualsClosedForm();
    void energyResidualEveryStep();
    void amplitudeFallsWithThermalInertia();
    void dailyMaximumLagsSolarNoon();
    void clearNightsCoolBelowAirCloudLess();
    void bandRadianceAgainstNumericalPlanck();
    void sunShadowOfAWall();
    void buildingCornerOnTheSamePixelInAllThree();
    void timeOfDayRerunsOnlyTheViews();
    void visualLambertOnATiltedPlane();
    void environmentValidated();
    void thermalOverridesActOnTheirMaterialOnly();
};

void TestSensors::solarPositionAgainstPublishedValues()
{
    // NOAA's solar calculator (as quoted in an Elm port's test, discourse.elm-lang.org 2022):
    // Helsinki 60.17 N 24.94 E, 2022-09-04 10:19:29 UTC: elevation 36.96 (refracted), azimuth
    // 180.05, declination 7.11 degrees.
    SolarPosition p = solarPosition(parseIsoTime("2022-09-04T10:19:29Z", 0, "t"), 60.17, 24.94);
    qInfo("Helsinki: elevation %.4f azimuth %.4f declination %.4f", p.elevationDeg, p.azimuthDeg, p.declinationDeg);
    QVERIFY(std::abs(p.elevationDeg - 36.96) < 0.1);
    QVERIFY(std::abs(p.azimuthDeg - 180.05) < 0.1);
    QVERIFY(std::abs(p.declinationDeg - 7.11) < 0.1);
    // NREL SPA (Reda & Andreas 2004, the paper's example): 2003-10-17 12:30:30 at UTC-7, 39.742476 N
    // 105.1786 W: topocentric zenith 50.11162, azimuth 194.34024 degrees (its refraction at 820 mbar).
    p = solarPosition(parseIsoTime("2003-10-17T12:30:30-07:00", 0, "t"), 39.742476, -105.1786);
    qInfo("SPA example: zenith %.5f azimuth %.5f", 90 - p.elevationDeg, p.azimuthDeg);
    QVERIFY(std::abs((90 - p.elevationDeg) - 50.11162) < 0.1);
    QVERIFY(std::abs(p.azimuthDeg - 194.34024) < 0.1);
    // Meeus (Astronomical Algorithms, examples 25.a and 28.a), 1992-10-13 0h TD: apparent
    // declination -7 47' 06" and equation of time 13 min 42.6 s.
    p = solarPosition(parseIsoTime("1992-10-13T00:00:00Z", 0, "t"), 0, 0);
    QVERIFY(std::abs(p.declinationDeg - (-(7 + 47 / 60.0 + 6 / 3600.0))) < 0.01);
    QVERIFY(std::abs(p.equationOfTimeMin - (13 + 42.6 / 60)) < 0.1);
    // Solar noon: the sun due south at 35 N, highest there.
    const double noonUtc = solarPosition(parseIsoTime("2026-06-21T12:00Z", 0, "t"), 35, 20).solarNoonUtcHours;
    const double t0 = parseIsoTime("2026-06-21T00:00Z", 0, "t").unixSeconds + noonUtc * 3600;
    QVERIFY(std::abs(solarPosition({t0}, 35, 20).azimuthDeg - 180) < 0.2);
    QVERIFY(solarPosition({t0}, 35, 20).elevationDeg > solarPosition({t0 + 600}, 35, 20).elevationDeg);
}

void TestSensors::isoTimes()
{
    QCOMPARE(formatIsoUtc(parseIsoTime("2026-06-21T14:00Z", 0, "t")), std::string("2026-06-21T14:00:00Z"));
    QCOMPARE(formatIsoUtc(parseIsoTime("2026-06-21T14:00+02:00", 0, "t")), std::string("2026-06-21T12:00:00Z"));
    // No zone: local mean solar time of the longitude (30 E: UTC+2).
    QCOMPARE(formatIsoUtc(parseIsoTime("2026-06-21T14:00", 30, "t")), std::string("2026-06-21T12:00:00Z"));
    for (const char* bad : {"2026-02-30T10:00Z", "2026-06-21", "noon", "2026-06-21T25:00Z", "1700-01-01T00:00Z"}) {
        try {
            parseIsoTime(bad, 0, "environment.time");
            QFAIL(bad);
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("environment.time") != std::string::npos, e.what());
            QVERIFY2(std::string(e.what()).find(bad) != std::string::npos, e.what());
        }
    }
}

void TestSensors::steadyStateEqualsClosedForm()
{
    // Constant forcing, no sun: the column settles where the surface's net flux equals the
    // conduction through the column to the held deep temperature, k (T - Td) / L, L the depth
    // below the top layer's centre. The closed form is that scalar equation, solved by bisection.
    DayForcing f;
    f.stepS = 300;
    f.steps.resize(288);
    for (auto& s : f.steps) {
        s.sunU = -1;
        s.airK = 290;
        s.skyLongwaveWm2 = 0.8 * kStefanBoltzmann * std::pow(290.0, 4);
    }
    f.deepK = 280;
    f.meanAirK = 290;
    f.windMs = 2;
    const ThermalMaterial m = material("concrete");
    ColumnParams p;
    p.spinUpDays = 40;
    const ColumnRun run = runColumn(m, {}, f, p);
    const double h = 5.7 + 3.8 * f.windMs;
    const double dz0 = p.depthM * (p.stretch - 1) / (std::pow(p.stretch, p.layers) - 1);
    const double L = p.depthM - dz0 / 2;
    auto balance = [&](double T) {
        return m.emissivity * f.steps[0].skyLongwaveWm2 + h * (290 - T) - m.emissivity * kStefanBoltzmann * std::pow(T, 4) -
               m.conductivityWmK * (T - f.deepK) / L;
    };
    double lo = 200, hi = 320;
    for (int i = 0; i < 200; ++i) ((balance(0.5 * (lo + hi)) > 0) ? lo : hi) = 0.5 * (lo + hi);
    const double closed = 0.5 * (lo + hi);
    qInfo("steady state: model %.5f K, closed form %.5f K", run.surfaceK.back(), closed);
    QVERIFY(std::abs(run.surfaceK.back() - closed) < 0.01);
    // The profile is then linear in depth between the top layer's centre and the deep boundary.
    double top = 0;
    for (int i = 0; i < p.layers; ++i) {
        const double dz = dz0 * std::pow(p.stretch, i);
        const double zc = top + dz / 2;
        const double expect = closed + (f.deepK - closed) * (zc - dz0 / 2) / L;
        QVERIFY2(std::abs(run.finalProfileK[i] - expect) < 0.01,
                 qPrintable(QString("layer %1: %2 vs %3").arg(i).arg(run.finalProfileK[i]).arg(expect)));
        top += dz;
    }
}

void TestSensors::energyResidualEveryStep()
{
    // Energy gained by the column per second against the net flux through its top (radiation,
    // convection, evaporation, melt) and bottom, at every step of spin-up and recorded day.
    const DayForcing f = summerDay();
    for (const char* name : {"asphalt", "concrete", "sand", "grass", "forest", "building_metal", "snow_ice"}) {
        for (bool lit : {true, false}) {
            const ColumnRun r = runColumn(material(name), {30, 180, lit}, f);
            qInfo("%-15s %s: largest residual %.2e W/m^2, Newton iterations at most %d", name, lit ? "sunlit  " : "shadowed",
                  r.maxResidualWm2, r.newtonIterationsMax);
            QVERIFY2(r.maxResidualWm2 < 1e-3, name);
        }
    }
    // Snow stays at or below melting.
    const ColumnRun snow = runColumn(material("snow_ice"), {}, f);
    QVERIFY(*std::max_element(snow.surfaceK.begin(), snow.surfaceK.end()) <= 273.15 + 1e-9);
}

void TestSensors::amplitudeFallsWithThermalInertia()
{
    const DayForcing f = summerDay();
    const double sand = amplitude(runColumn(material("sand"), {}, f)), asphalt = amplitude(runColumn(material("asphalt"), {}, f)),
                 concrete = amplitude(runColumn(material("concrete"), {}, f)), water = amplitude(runColumn(material("water"), {}, f));
    qInfo("diurnal range: sand %.1f K (P %.0f), asphalt %.1f K (P %.0f), concrete %.1f K (P %.0f), water %.1f K", sand,
          thermalInertia(material("sand")), asphalt, thermalInertia(material("asphalt")), concrete, thermalInertia(material("concrete")),
          water);
    QVERIFY(sand > concrete);
    QVERIFY(asphalt > concrete);
    QVERIFY(concrete > water);
    QVERIFY(water < 3);
    // The same material with a larger inertia (rho c doubled) swings less.
    ThermalMaterial heavy = material("asphalt");
    heavy.heatCapacityJm3K *= 2;
    QVERIFY(amplitude(runColumn(heavy, {}, f)) < asphalt);
}

void TestSensors::dailyMaximumLagsSolarNoon()
{
    const DayForcing f = summerDay();
    for (const char* name : {"asphalt", "concrete", "bare_soil"}) {
        const ColumnRun r = runColumn(material(name), {}, f);
        const auto i = std::max_element(r.surfaceK.begin(), r.surfaceK.end()) - r.surfaceK.begin();
        const double hour = f.steps[i].solarHour;
        qInfo("%s: daily maximum at %.2f h local solar time", name, hour);
        QVERIFY(hour > 12.0);
        QVERIFY(hour < 16.0);
    }
}

void TestSensors::clearNightsCoolBelowAirCloudLess()
{
    const DayForcing clear = summerDay(0), cloudy = summerDay(1);
    std::size_t k = 0; // the step nearest 04:00 local solar time
    for (std::size_t i = 0; i < clear.steps.size(); ++i)
        if (std::abs(clear.steps[i].solarHour - 4) < std::abs(clear.steps[k].solarHour - 4)) k = i;
    for (const char* name : {"grass", "asphalt", "bare_soil"}) {
        const double tClear = runColumn(material(name), {}, clear).surfaceK[k], tCloudy = runColumn(material(name), {}, cloudy).surfaceK[k];
        const double air = clear.steps[k].airK;
        qInfo("%s at 04:00: air %.2f K, clear %.2f K, overcast %.2f K", name, air, tClear, tCloudy);
        QVERIFY(tClear < air);
        QVERIFY(tCloudy > tClear);
        QVERIFY(air - tCloudy < air - tClear);
    }
    QVERIFY(skyEmissivity(290, 50, 1) > skyEmissivity(290, 50, 0));
}

void TestSensors::bandRadianceAgainstNumericalPlanck()
{
    for (IrBand b : {IrBand::Lwir, IrBand::Mwir}) {
        double a = 0, z = 0;
        bandLimitsUm(b, a, z);
        const BandRadianceTable table(b);
        for (double T : {200.0, 250.0, 273.15, 300.0, 350.0, 420.0}) {
            const double numeric = simpson([&](double l) { return planckSpectralRadiance(l, T); }, a, z, 20000);
            const double series = planckBandRadiance(T, a, z);
            QVERIFY2(std::abs(series - numeric) < 1e-7 * numeric, qPrintable(QString("%1 K: %2 vs %3").arg(T).arg(series).arg(numeric)));
            QVERIFY(std::abs(table(T) - numeric) < 1e-5 * numeric);
        }
    }
    // All wavelengths: sigma T^4 / pi.
    QVERIFY(std::abs(planckBandRadiance(300, 0.1, 1e5) - kStefanBoltzmann * std::pow(300.0, 4) / kPi) < 1e-4 * 150);
    qInfo("LWIR at 300 K: %.3f W/(m^2 sr), MWIR %.4f", planckBandRadiance(300, 8, 12), planckBandRadiance(300, 3, 5));
}

void TestSensors::sunShadowOfAWall()
{
    // A 20 m wall running east-west; the sun due south at 30 degrees: its shadow reaches
    // 20 / tan 30 = 34.64 m north of the wall, on flat ground (no curvature).
    const std::string dir = tempDir("sensors_wall");
    const double wallS = kCentre.latDeg - 150.0 / kMPerDegLat, wallN = wallS + 6.0 / kMPerDegLat;
    const auto scene =
        flatScene(dir, {boxFeature(wallS, kCentre.lonDeg - 0.004, wallN, kCentre.lonDeg + 0.004, R"({"building":"yes","height":"20"})")});
    for (double bearing : {0.0, 37.0}) { // patch north-up, and turned
        const SnapshotRequest req = analyticRequest(kCentre, 15, bearing, 20000, 1.3, 512);
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(req);
        const PatchGeometry& g = *s.geometry;
        ShadowParams p = req.params.shadow;
        p.curvature = false;
        SolarPosition sun;
        sun.azimuthDeg = 180;
        sun.elevationDeg = 30;
        const cv::Mat lit = sunShadowMask(*scene, g, *s.planView, sun, p);
        // Walk north from the wall's north face along the meridian through the centre.
        const double expectM = 20 / std::tan(30 * kDegToRad);
        double lastShadowM = -1;
        for (double d = 0.5; d < 80; d += 0.25) {
            double row = 0, col = 0;
            g.latLonToPixel({wallN + d / kMPerDegLat, kCentre.lonDeg}, row, col);
            const int r = static_cast<int>(row), c = static_cast<int>(col);
            if (s.planView->height.at<float>(r, c) > 0) continue;
            if (lit.at<std::uint8_t>(r, c) == 0) lastShadowM = d;
        }
        qInfo("bearing %.0f: sun shadow to %.2f m north of the wall (analytic %.2f m, pixel %.2f m)", bearing, lastShadowM, expectM,
              g.pixelSizeM());
        QVERIFY(std::abs(lastShadowM - expectM) < 1.5 * g.pixelSizeM());
        // Ground south of the wall is lit.
        double row = 0, col = 0;
        g.latLonToPixel({wallS - 20 / kMPerDegLat, kCentre.lonDeg}, row, col);
        QCOMPARE(static_cast<int>(lit.at<std::uint8_t>(static_cast<int>(row), static_cast<int>(col))), 1);
    }
}

void TestSensors::buildingCornerOnTheSamePixelInAllThree()
{
    const std::string dir = tempDir("sensors_corner");
    const double s0 = kCentre.latDeg + 0.001, w0 = kCentre.lonDeg - 0.002;
    const auto scene = flatScene(dir, {boxFeature(s0, w0, s0 + 0.002, w0 + 0.002, R"({"building":"yes","height":"30"})")});
    SnapshotRequest req = analyticRequest(kCentre, 15, 33.0, 20000, 1.3, 512);
    req.sensors = {true, true, true};
    req.environment.time = "2026-06-21T10:00";
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(req);
    SensorPipeline sp(scene);
    const SensorViews v = sp.run(s.geometry, s.planView, req.environment, req.sensors, req.params.shadow);
    AtomicFiles files;
    addSnapshotFiles(s, dir + "/snap", true, files);
    addSensorFiles(v, dir + "/snap", files);
    files.commit();
    GDALAllRegister();
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const LatLon corners[4] = {{s0, w0}, {s0, w0 + 0.002}, {s0 + 0.002, w0 + 0.002}, {s0 + 0.002, w0}};
    double centreCol = 0, centreRow = 0;
    s.geometry->latLonToPixel({s0 + 0.001, w0 + 0.001}, centreRow, centreCol);
    struct File {
        const char* name;
        int band;
    };
    for (const File& f : {File{"snap_height.tif", 1}, File{"snap_visual.tif", 1}, File{"snap_ir.tif", 1}}) {
        GDALDatasetUniquePtr ds(GDALDataset::Open((dir + "/" + f.name).c_str(), GDAL_OF_RASTER));
        QVERIFY2(ds, f.name);
        QCOMPARE(ds->GetRasterXSize(), 512);
        double gt[6], inv[6];
        ds->GetGeoTransform(gt);
        QVERIFY(GDALInvGeoTransform(gt, inv));
        OGRSpatialReference tif(*ds->GetSpatialRef());
        tif.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&wgs84, &tif));
        std::vector<float> px(512 * 512);
        QCOMPARE(ds->GetRasterBand(f.band)->RasterIO(GF_Read, 0, 0, 512, 512, px.data(), 512, 512, GDT_Float32, 0, 0), CE_None);
        auto at = [&](double x, double y) { return px[static_cast<int>(y) * 512 + static_cast<int>(x)]; };
        for (const LatLon& p : corners) {
            double x = p.lonDeg, y = p.latDeg;
            QVERIFY(ct->Transform(1, &x, &y));
            const double fc = inv[0] + inv[1] * x + inv[2] * y, fr = inv[3] + inv[4] * x + inv[5] * y;
            double row = 0, col = 0;
            s.geometry->latLonToPixel(p, row, col);
            QVERIFY2(std::abs(fc - col) < 0.5 && std::abs(fr - row) < 0.5,
                     qPrintable(QString("%1: (%2, %3) vs geometry (%4, %5)").arg(f.name).arg(fc).arg(fr).arg(col).arg(row)));
            // The building is there in this sensor's own values: inside the corner differs from
            // outside (height, roof colour, roof temperature), on the roof side alike with the centre.
            const double ux = (centreCol - fc) / std::hypot(centreCol - fc, centreRow - fr),
                         uy = (centreRow - fr) / std::hypot(centreCol - fc, centreRow - fr);
            const float inside = at(fc + 3 * ux, fr + 3 * uy), outside = at(fc - 4 * ux, fr - 4 * uy), roof = at(centreCol, centreRow);
            QVERIFY2(std::abs(inside - roof) < std::abs(outside - roof) * 0.5 + 1e-3,
                     qPrintable(QString("%1: inside %2 outside %3 roof %4").arg(f.name).arg(inside).arg(outside).arg(roof)));
        }
        if (std::string(f.name) == "snap_ir.tif") {
            QCOMPARE(ds->GetRasterCount(), 2);
            QCOMPARE(ds->GetRasterBand(1)->GetRasterDataType(), GDT_Float32);
            double lo = 0, hi = 0;
            cv::minMaxLoc(v.surfaceK, &lo, &hi);
            QVERIFY(lo > 250 && hi < 360);
        }
        if (std::string(f.name) == "snap_visual.tif") QCOMPARE(ds->GetRasterCount(), 3);
    }
}

void TestSensors::timeOfDayRerunsOnlyTheViews()
{
    const std::string dir = tempDir("sensors_cache");
    const auto scene = flatScene(dir, {boxFeature(kCentre.latDeg, kCentre.lonDeg, kCentre.latDeg + 0.001, kCentre.lonDeg + 0.001,
                                                  R"({"building":"yes","height":"12"})")});
    SnapshotRequest req = analyticRequest(kCentre, 15, 0, 20000, 1.3, 256);
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(req);
    SensorPipeline sp(scene);
    Environment env;
    env.time = "2026-06-21T09:00";
    const SensorSet all{true, true, true};
    const SensorViews a = sp.run(s.geometry, s.planView, env, all, req.params.shadow);
    env.time = "2026-06-21T15:00";
    const SensorViews b = sp.run(s.geometry, s.planView, env, all, req.params.shadow);
    auto cached = [](const SensorViews& v, const char* stage) {
        for (const auto& t : v.timings)
            if (t.stage == stage) return t.cached;
        return false;
    };
    QVERIFY(!cached(a, "thermalTables"));
    QVERIFY(cached(b, "sensorSurface"));
    QVERIFY(cached(b, "thermalTables"));
    QVERIFY(!cached(b, "sunShadows"));
    // The afternoon is warmer and the views changed.
    QVERIFY(cv::mean(b.surfaceK)[0] > cv::mean(a.surfaceK)[0]);
    QVERIFY(cv::norm(a.visual, b.visual, cv::NORM_L1) > 0);
    // A change of weather rebuilds the tables.
    env.windMs = 8;
    QVERIFY(!cached(sp.run(s.geometry, s.planView, env, all, req.params.shadow), "thermalTables"));
}

void TestSensors::thermalOverridesActOnTheirMaterialOnly()
{
    // environment.thermal replaces one material's entry: the IR surface temperature changes on
    // that material's pixels and nowhere else, the tables are rebuilt, and the override survives
    // the request JSON; bad entries are refused naming the field.
    const std::string dir = tempDir("sensors_thermal");
    const auto scene = flatScene(dir, {boxFeature(kCentre.latDeg, kCentre.lonDeg, kCentre.latDeg + 0.002, kCentre.lonDeg + 0.002,
                                                  R"({"building":"yes","height":"12"})")});
    SnapshotRequest req = analyticRequest(kCentre, 15, 0, 20000, 1.3, 256);
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(req);
    const SensorSurface surface = buildSensorSurface(*scene, *s.geometry, *s.planView);
    QVERIFY(surface.slotMaterials.size() >= 2);
    // North-east of the centre (the box's south-west corner), line of sight north: inside the roof.
    const int n = surface.slot.rows;
    const std::string roof = surface.slotMaterials.at(surface.slot.at<std::uint16_t>(n / 2 - 10, n / 2 + 10));
    QVERIFY(roof != surface.slotMaterials.at(surface.slot.at<std::uint16_t>(5, 5)));
    SensorPipeline sp(scene);
    Environment env;
    env.time = "2026-06-21T13:00";
    const SensorSet ir{false, false, true};
    const SensorViews a = sp.run(s.geometry, s.planView, env, ir, req.params.shadow);
    ThermalMaterial m = ThermalTable::loadDefault().forMaterial(roof);
    m.albedo = std::min(0.95, m.albedo + 0.5); // much brighter: cooler at midday
    env.thermal[roof] = m;
    const SensorViews b = sp.run(s.geometry, s.planView, env, ir, req.params.shadow);
    for (const auto& t : b.timings)
        if (t.stage == "thermalTables") QVERIFY(!t.cached);
    int inside = 0, outsideChanged = 0, cooler = 0;
    for (int r = 0; r < a.surfaceK.rows; ++r)
        for (int c = 0; c < a.surfaceK.cols; ++c) {
            const bool isRoof = surface.slotMaterials[surface.slot.at<std::uint16_t>(r, c)] == roof;
            const float d = b.surfaceK.at<float>(r, c) - a.surfaceK.at<float>(r, c);
            if (isRoof) {
                ++inside;
                cooler += d < -0.5f;
            } else {
                outsideChanged += std::abs(d) > 1e-4f;
            }
        }
    qInfo("%s albedo +0.5: %d pixels, %d cooler by more than 0.5 K, %d others changed", roof.c_str(), inside, cooler, outsideChanged);
    QVERIFY(inside > 100);
    QCOMPARE(cooler, inside);
    QCOMPARE(outsideChanged, 0);

    // The request JSON round trip, in the thermal file's format.
    SnapshotRequest q;
    q.environment.thermal[roof] = m;
    const Json j = requestToJson(q);
    QCOMPARE(j["environment"]["thermal"][roof]["albedo"].get<double>(), m.albedo);
    const SnapshotRequest back = requestFromJson(j, "q.json");
    QVERIFY(thermalMaterialJson(back.environment.thermal.at(roof)) == thermalMaterialJson(m));
    QVERIFY(!requestToJson(SnapshotRequest{})["environment"].contains("thermal")); // absent unless set
    // Refusals: out of range (naming the file and field), an unknown key, NaN made in memory.
    const std::vector<std::pair<const char*, const char*>> bad = {
        {R"({"environment": {"thermal": {"asphalt": {"albedo": 1.5, "emissivity": 0.9, "conductivityWmK": 1, "heatCapacityMJm3K": 2}}}})",
         "q.json: environment.thermal.asphalt.albedo: 1.5 is not allowed: must be 0..1"},
        {R"({"environment": {"thermal": {"asphalt": {"albedo": 0.1, "emissivity": 0.9, "conductivityWmK": 1, "heatCapacityMJm3K": 2, "colour": 3}}}})",
         "environment.thermal.asphalt.colour: unknown field"},
        {R"({"environment": {"thermal": {"asphalt": {"albedo": 0.1}}}})", "environment.thermal.asphalt.emissivity"},
    };
    for (const auto& [text, want] : bad) {
        try {
            requestFromJson(nlohmann::json::parse(text), "q.json");
            QFAIL(text);
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find(want) != std::string::npos, e.what());
        }
    }
    q.environment.thermal[roof].emissivity = std::numeric_limits<double>::quiet_NaN();
    const auto problems = requestProblems(q);
    QVERIFY(std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
        return p.find("environment.thermal." + roof + ".emissivity: nan is not allowed: must be 0.01..1") != std::string::npos;
    }));
}

void TestSensors::visualLambertOnATiltedPlane()
{
    // A plane rising southwards at 30 % (facing north, away from the noon sun at 35 N): a pixel's
    // grey is the table colour times E / 1000 W/m^2 + the night floor, E = Ib N.S + Id Vs +
    // 0.2 G (1 - Vs), with N, S and Vs computed here from the plane itself.
    const std::string dir = tempDir("sensors_lambert");
    const double slope = -0.3; // rise per metre northwards
    const std::string dem = writeDemFunction(dir + "/plane.tif", kCentre.latDeg, kCentre.lonDeg, 0.3, 0.001,
                                             [&](double lat, double) { return 500 + slope * (lat - kCentre.latDeg) * kMPerDegLat; });
    const auto scene = Scene::fromFiles(dem, {});
    SnapshotRequest req = analyticRequest(kCentre, 15, 0, 30000, 1.3, 256);
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(req);
    SensorPipeline sp(scene);
    Environment env;
    env.time = "2026-06-21T12:00";
    const SensorViews v = sp.run(s.geometry, s.planView, env, {false, true, false}, req.params.shadow);
    const SunState& sun = v.sun;
    const double el = sun.position.elevationDeg * kDegToRad, az = sun.position.azimuthDeg * kDegToRad;
    const double sE = std::cos(el) * std::sin(az), sN = std::cos(el) * std::cos(az), sU = std::sin(el);
    const double len = std::sqrt(1 + slope * slope);
    const double cosI = (-slope * sN + sU) / len, sky = 0.5 * (1 + 1 / len);
    (void)sE;
    const double e = (sun.irradiance.directNormalWm2 * cosI + sun.irradiance.diffuseHorizontalWm2 * sky +
                      0.2 * sun.irradiance.globalHorizontalWm2 * (1 - sky)) /
                         1000.0 +
                     0.01;
    const auto colour =
        ColourTable::loadDefault().forMaterial(scene->materials().material(s.planView->material.at<std::uint16_t>(128, 128)).name);
    auto lin = [](double c) {
        c /= 255;
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    auto enc = [](double l) {
        l = std::min(1.0, l);
        return 255 * (l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055);
    };
    const cv::Vec3b px = v.visual.at<cv::Vec3b>(128, 128);
    for (int k = 0; k < 3; ++k) {
        const double expect = enc(lin(colour[k]) * e);
        qInfo("channel %d: %d, expected %.2f (cos i %.4f, sun elevation %.2f)", k, px[2 - k], expect, cosI, sun.position.elevationDeg);
        QVERIFY(std::abs(px[2 - k] - expect) <= 1.0);
    }
    QCOMPARE(static_cast<int>(v.sunLit.at<std::uint8_t>(128, 128)), 1);
}

void TestSensors::environmentValidated()
{
    SnapshotRequest r;
    r.environment.cloud = 1.5;
    r.environment.humidityPct = -3;
    r.environment.time = "yesterday";
    const auto problems = requestProblems(r);
    auto has = [&](const char* what) {
        for (const auto& p : problems)
            if (p.find(what) != std::string::npos) return true;
        return false;
    };
    QVERIFY(has("environment.cloud: 1.5 is not allowed: must be 0..1"));
    QVERIFY(has("environment.humidityPct: -3 is not allowed: must be 0..100 %"));
    QVERIFY(has("environment.time: 'yesterday'"));
    // The request JSON round trip, and its refusals naming the field.
    SnapshotRequest q;
    q.sensors = {true, false, true};
    q.environment.band = IrBand::Mwir;
    q.environment.windMs = 7.5;
    const SnapshotRequest back = requestFromJson(requestToJson(q), "q.json");
    QCOMPARE(sensorsText(back.sensors), std::string("sar,ir"));
    QVERIFY(back.environment.band == IrBand::Mwir);
    QCOMPARE(back.environment.windMs, 7.5);
    for (const char* text : {R"({"sensors": "sar,thermal"})", R"({"environment": {"band": "uv"}})", R"({"environment": {"wnd": 3}})"}) {
        try {
            requestFromJson(nlohmann::json::parse(text), "q.json");
            QFAIL(text);
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("q.json") != std::string::npos, e.what());
        }
    }
}

QTEST_GUILESS_MAIN(TestSensors)
#include "test_sensors.moc"
