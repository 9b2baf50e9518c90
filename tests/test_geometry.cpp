// Patch geometry: pixel <-> lat/lon round trips anywhere on Earth; geodesics and ground ranges
// against published geodesic lines (typed in below, with their sources); the Gaussian radius
// against the closed form from WGS84's a and f; squint folding, the range limit, depression on
// flat and 4/3 earth against the circle geometry with a typed radius.
#include "base/Error.h"
#include "base/Units.h"
#include "patch/PatchGeometry.h"
#include "patch/Shadows.h"
#include "TestSupport.h"

#include <QTest>

#include <cmath>

using namespace sarsnap::core;

namespace {
PatchRequest requestAt(LatLon centre, double rangeNmi, double bearingDeg, double scaleNmi = 2.6, int grid = 1024)
{
    return patchAtRangeBearing(centre, scaleNmi, grid, rangeNmi, bearingDeg, 20000, bearingDeg - 90);
}

double dms(double d, double m, double s) { return d < 0 ? d - m / 60 - s / 3600 : d + m / 60 + s / 3600; }

// Geoscience Australia, GDA Technical Manual (Vincenty's inverse and direct formulae, GRS80):
// Flinders Peak to Buninyong. GRS80 and WGS84 differ in f by 1.6e-11, under a micrometre here.
const LatLon kFlinders{dms(-37, 57, 3.72030), dms(144, 25, 29.52440)};
const LatLon kBuninyong{dms(-37, 39, 10.15610), dms(143, 55, 35.38390)};
constexpr double kFlindersBuninyongM = 54972.271;          // published to the millimetre
const double kFlindersAzDeg = dms(306, 52, 5.37);          // at Flinders Peak, to Buninyong
const double kBuninyongReverseAzDeg = dms(127, 10, 25.07); // at Buninyong, back to Flinders Peak
constexpr double kHalfCentisecondDeg = 0.005 / 3600;       // half the published last digit

// GeographicLib's tests/geodtest.cpp: lines in the GeodTest.dat format, WGS84 (lat1 lon1 azi1
// lat2 lon2 azi2 s12; lon2 unrolled, azimuths in degrees, s12 in metres).
struct GeodLine {
    double lat1, lon1, azi1, lat2, lon2, azi2, s12;
};
constexpr GeodLine kGeodTest[] = {
    {35.60777, -139.44815, 111.098748429560326, -11.17491, -69.95921, 129.289270889708762, 8935244.5604818305},
    {-19.79938, -174.47484, 71.167275780171533, -11.99349, -154.35109, 65.589099775199228, 2319004.8601169389},
    {-87.85331, 85.66836, -65.120313040242748, 66.48646, 16.09921, -4.888658719272296, 17286615.3147144645},
    {-41.22777, 122.32875, 14.285113402275739, -7.57291, 130.37946, 10.805303085187369, 3812686.035106021},
};

// WGS84 (NIMA TR8350.2): semi-major axis and flattening, typed here, not taken from the code.
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84F = 1 / 298.257223563;
} // namespace

class TestGeometry : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { sarsnap::test::installGdalErrorHandler(); }
    void roundTrip_data();
    void roundTrip();
    void geodesicsMatchPublishedLines();
    void patchRangesMatchPublishedGeodesic();
    void groundRangePathsAgree_data() { roundTrip_data(); }
    void groundRangePathsAgree();
    void gaussianRadiusClosedForm();
    void orientationLineOfSightUp();
    void rangeLimit();
    void squintFolding();
    void rangeBearingPlacement();
    void radarAboveCentre();
    void depressionAngles();
    void badValuesNamed();
};

void TestGeometry::roundTrip_data()
{
    QTest::addColumn<double>("lat");
    QTest::addColumn<double>("lon");
    QTest::addColumn<double>("bearing");
    QTest::newRow("equator") << 0.0 << 10.0 << 45.0;
    QTest::newRow("80N") << 80.0 << -30.0 << 300.0;
    QTest::newRow("antimeridian") << -17.0 << 179.995 << 90.0; // patch straddles 180
    QTest::newRow("near pole") << 89.99 << 0.0 << 10.0;
}

void TestGeometry::roundTrip()
{
    QFETCH(double, lat);
    QFETCH(double, lon);
    QFETCH(double, bearing);
    const PatchGeometry g(requestAt({lat, lon}, 20, bearing));
    double worst = 0;
    for (double row : {0.0, 0.5, 100.25, 511.5, 1023.9, 1024.0})
        for (double col : {0.0, 3.75, 512.0, 1000.5, 1024.0}) {
            const LatLon p = g.pixelToLatLon(row, col);
            double r2 = 0, c2 = 0;
            g.latLonToPixel(p, r2, c2);
            worst = std::max({worst, std::abs(r2 - row), std::abs(c2 - col)});
        }
    QVERIFY2(worst < 1e-6, qPrintable(QString("worst round trip error %1 px").arg(worst)));
    if (lon > 179) {
        // The patch really straddles the antimeridian: its corners lie on both sides.
        // Looking east, the far edge (row 0) is east of the near edge.
        const double w = g.pixelToLatLon(1024, 512).lonDeg, e = g.pixelToLatLon(0, 512).lonDeg;
        QVERIFY((w > 179 && e < -179) || (w < -179 && e > 179));
    }
}

void TestGeometry::geodesicsMatchPublishedLines()
{
    for (const GeodLine& l : kGeodTest) {
        const GeodesicInverse inv = geodesicInverse({l.lat1, l.lon1}, {l.lat2, l.lon2});
        QVERIFY2(std::abs(inv.distanceM - l.s12) < 1e-6,
                 qPrintable(QString("s12 %1 vs %2").arg(inv.distanceM, 0, 'f', 7).arg(l.s12, 0, 'f', 7)));
        QVERIFY(std::abs(wrap180(inv.azimuth1Deg - l.azi1)) < 1e-9);
        QVERIFY(std::abs(wrap180(inv.azimuth2Deg - l.azi2)) < 1e-9);
        const LatLon p2 = geodesicDirect({l.lat1, l.lon1}, l.azi1, l.s12);
        QVERIFY2(
            std::abs(p2.latDeg - l.lat2) < 1e-9 && std::abs(wrap180(p2.lonDeg - l.lon2)) < 1e-9,
            qPrintable(QString("direct: %1, %2 vs %3, %4").arg(p2.latDeg, 0, 'f', 10).arg(p2.lonDeg, 0, 'f', 10).arg(l.lat2).arg(l.lon2)));
    }
    // The short published line, in both directions, and the placement the requests use.
    const GeodesicInverse fb = geodesicInverse(kFlinders, kBuninyong);
    QVERIFY2(std::abs(fb.distanceM - kFlindersBuninyongM) < 1e-3, qPrintable(QString::number(fb.distanceM, 'f', 5)));
    QVERIFY(std::abs(wrap180(fb.azimuth1Deg - kFlindersAzDeg)) < kHalfCentisecondDeg);
    QVERIFY(std::abs(wrap180(fb.azimuth2Deg - (kBuninyongReverseAzDeg + 180))) < kHalfCentisecondDeg);
    const GeodesicInverse bf = geodesicInverse(kBuninyong, kFlinders);
    QVERIFY(std::abs(bf.distanceM - kFlindersBuninyongM) < 1e-3);
    QVERIFY(std::abs(wrap180(bf.azimuth1Deg - kBuninyongReverseAzDeg)) < kHalfCentisecondDeg);
    // Direct: 1 mm along and 0.005" across (1.3 mm at 55 km) is 3e-8 degrees at most.
    const LatLon b = geodesicDirect(kFlinders, kFlindersAzDeg, kFlindersBuninyongM);
    QVERIFY2(std::abs(b.latDeg - kBuninyong.latDeg) < 3e-8 && std::abs(b.lonDeg - kBuninyong.lonDeg) < 3e-8,
             qPrintable(QString("%1, %2").arg(b.latDeg, 0, 'f', 10).arg(b.lonDeg, 0, 'f', 10)));
    const LatLon f = pointAtRangeBearingTo(kBuninyong, kFlindersBuninyongM, kFlindersAzDeg);
    QVERIFY2(std::abs(f.latDeg - kFlinders.latDeg) < 3e-8 && std::abs(f.lonDeg - kFlinders.lonDeg) < 3e-8,
             qPrintable(QString("%1, %2").arg(f.latDeg, 0, 'f', 10).arg(f.lonDeg, 0, 'f', 10)));
}

void TestGeometry::patchRangesMatchPublishedGeodesic()
{
    // Ownship on Flinders Peak, patch centred on Buninyong (29.7 nmi), and the reverse. An odd
    // grid puts the centre pixel's centre on the patch centre; the centre column lies on the
    // line of sight, a geodesic through the ownship, so ranges along it add: R + (N/2 - row - 1/2) p.
    for (bool reverse : {false, true}) {
        PatchRequest r;
        r.center = reverse ? kFlinders : kBuninyong;
        r.ownship.position = reverse ? kBuninyong : kFlinders;
        r.ownship.altFt = 20000;
        r.ownship.headingDeg = 0;
        r.scaleNmi = 2.6;
        r.grid = 257;
        const PatchGeometry g(r);
        const double p = 2.6 * 1852 / 257;
        QVERIFY2(std::abs(g.centerRangeM() - kFlindersBuninyongM) < 1e-3, qPrintable(QString::number(g.centerRangeM(), 'f', 5)));
        QVERIFY(std::abs(wrap180(g.bearingFromOwnshipDeg() - (reverse ? kBuninyongReverseAzDeg : kFlindersAzDeg))) < kHalfCentisecondDeg);
        for (int row : {0, 1, 64, 128, 200, 256}) {
            const double want = kFlindersBuninyongM + (128 - row) * p;
            QVERIFY2(std::abs(g.groundRangeOfRowM(row) - want) < 1e-3,
                     qPrintable(QString("row %1: %2 vs %3").arg(row).arg(g.groundRangeOfRowM(row), 0, 'f', 4).arg(want, 0, 'f', 4)));
            QVERIFY2(std::abs(g.groundRangeM(row, 128) - want) < 1e-3,
                     qPrintable(QString("row %1: %2 vs %3").arg(row).arg(g.groundRangeM(row, 128), 0, 'f', 4).arg(want, 0, 'f', 4)));
        }
        const LatLon c = g.pixelToLatLon(128.5, 128.5);
        QVERIFY(std::abs(c.latDeg - r.center.latDeg) < 1e-12 && std::abs(c.lonDeg - r.center.lonDeg) < 1e-12);
    }
}

void TestGeometry::groundRangePathsAgree()
{
    // Consistency, not an oracle (the absolute values are checked against the published line
    // above): the range of a row from the patch frame (centre range + y) and the geodesic from
    // the ownship to the pixel agree at the awkward places (80 N, the antimeridian, the pole).
    QFETCH(double, lat);
    QFETCH(double, lon);
    QFETCH(double, bearing);
    const PatchGeometry g(requestAt({lat, lon}, 20, bearing, 2.6, 1025));
    for (int row : {0, 1, 333, 512, 1024})
        QVERIFY2(
            std::abs(g.groundRangeOfRowM(row) - g.groundRangeM(row, 512)) < 1e-3,
            qPrintable(
                QString("row %1: %2 vs %3").arg(row).arg(g.groundRangeOfRowM(row), 0, 'f', 4).arg(g.groundRangeM(row, 512), 0, 'f', 4)));
    QVERIFY(std::abs(g.centerRangeM() - nmiToM(20)) < 1e-6);
}

void TestGeometry::gaussianRadiusClosedForm()
{
    // M = a (1 - e2) / W^3, N = a / W, W = sqrt(1 - e2 sin^2 lat), R = sqrt(M N), from the typed a, f.
    const double e2 = kWgs84F * (2 - kWgs84F);
    for (double lat : {-60.0, 0.0, 10.0, 30.0, 45.0, 60.0, 80.0, 89.9, 90.0}) {
        const double s = std::sin(lat * M_PI / 180), W = std::sqrt(1 - e2 * s * s);
        const double M = kWgs84A * (1 - e2) / (W * W * W), N = kWgs84A / W;
        QVERIFY2(std::abs(gaussianRadiusM(lat) - std::sqrt(M * N)) < 1e-6,
                 qPrintable(QString("lat %1: %2 vs %3").arg(lat).arg(gaussianRadiusM(lat), 0, 'f', 6).arg(std::sqrt(M * N), 0, 'f', 6)));
    }
    // Spot values: at the equator sqrt(M N) = a sqrt(1 - e2) = b = 6356752.3142 m, at the pole
    // M = N = a^2 / b = 6399593.6258 m (both listed in TR8350.2); between, the closed form
    // evaluated in 40-digit decimal arithmetic.
    const std::pair<double, double> spots[] = {{0, 6356752.3142},  {10, 6358035.7490}, {30, 6367408.7777}, {45, 6378101.0302},
                                               {60, 6388829.2523}, {80, 6398293.3601}, {90, 6399593.6258}, {-45, 6378101.0302}};
    for (auto [lat, R] : spots)
        QVERIFY2(std::abs(gaussianRadiusM(lat) - R) < 1e-3,
                 qPrintable(QString("lat %1: %2 vs %3").arg(lat).arg(gaussianRadiusM(lat), 0, 'f', 4).arg(R, 0, 'f', 4)));
    // The patch's effective radius is k R at its centre's latitude: 4/3 b on the equator.
    const PatchGeometry g(requestAt({0, 0}, 20, 0));
    QVERIFY2(std::abs(g.effectiveRadiusM(EarthModel{}) - 8475669.7523) < 1e-3,
             qPrintable(QString::number(g.effectiveRadiusM(EarthModel{}), 'f', 4)));
    EarthModel k1;
    k1.kFactor = 1.0;
    QVERIFY(std::abs(g.effectiveRadiusM(k1) - 6356752.3142) < 1e-3);
}

void TestGeometry::orientationLineOfSightUp()
{
    // Ownship due south of the patch: line of sight north, so row 0 (far range) is north.
    const PatchGeometry g(requestAt({45, 7}, 10, 0.0, 1.3, 256));
    QVERIFY(std::abs(g.losAzimuthDeg()) < 1e-6);
    const LatLon top = g.pixelToLatLon(0.5, 128), bottom = g.pixelToLatLon(255.5, 128);
    QVERIFY(top.latDeg > bottom.latDeg);
    QVERIFY(g.groundRangeOfRowM(0) > g.groundRangeOfRowM(255));
    const LatLon right = g.pixelToLatLon(128, 255.5), left = g.pixelToLatLon(128, 0.5);
    QVERIFY(right.lonDeg > left.lonDeg); // looking north, right is east
    QVERIFY(std::abs(g.radarX()) < 1e-6);
    QVERIFY(std::abs(g.radarY() + nmiToM(10)) < 1e-6);
    QVERIFY(std::abs(g.sideM() - 1.3 * 1852) < 1e-9);
    QVERIFY(std::abs(g.crossRangeOfColumnM(255) - (255.5 - 128) * g.pixelSizeM()) < 1e-9);
}

void TestGeometry::rangeLimit()
{
    const PatchGeometry ok(requestAt({10, 10}, 40.0 - 1e-6, 90));
    try {
        PatchGeometry g(requestAt({10, 10}, 41, 90));
        QFAIL("41 nmi must be refused");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("41") && QString(e.what()).contains("40 nmi"), e.what());
    }
    GeometryLimits wide;
    wide.maxRangeNmi = 60;
    const PatchGeometry g(requestAt({10, 10}, 41, 90), wide); // a setting, not a literal
    QVERIFY(g.centerRangeM() > nmiToM(40));
}

void TestGeometry::squintFolding()
{
    QCOMPARE(foldSquintDeg(90, 0), 90.0);
    QCOMPARE(foldSquintDeg(10, 0), 10.0);
    QCOMPARE(foldSquintDeg(170, 0), 10.0); // looking aft mirrors looking forward
    QCOMPARE(foldSquintDeg(-100, 0), 80.0);
    QCOMPARE(foldSquintDeg(5, 355), 10.0); // across north
    QCOMPARE(foldSquintDeg(180, 0), 0.0);
}

void TestGeometry::rangeBearingPlacement()
{
    const LatLon c{60, 25};
    for (double b : {0.0, 37.0, 181.0, 300.0}) {
        const LatLon o = pointAtRangeBearingTo(c, 55000, b);
        const GeodesicInverse g = geodesicInverse(o, c);
        QVERIFY(std::abs(g.distanceM - 55000) < 1e-6);
        QVERIFY(std::abs(wrap180(g.azimuth1Deg - b)) < 1e-9);
    }
}

void TestGeometry::radarAboveCentre()
{
    PatchRequest r;
    r.center = {30, 30};
    r.ownship.position = r.center;
    r.ownship.headingDeg = 45;
    r.ownship.altFt = 10000;
    const PatchGeometry g(r);
    QCOMPARE(g.losAzimuthDeg(), 45.0);
    QVERIFY(std::isfinite(g.groundRangeOfRowM(128)));
    const EarthModel earth;
    const double d = g.depressionDeg(g.groundRangeOfRowM(128), 0, earth);
    QVERIFY(std::isfinite(d) && d > 89);
}

void TestGeometry::depressionAngles()
{
    const PatchGeometry g(requestAt({0, 0}, 20, 0));
    const double s = nmiToM(20), H = ftToM(20000);
    EarthModel flat;
    flat.curved = false;
    QVERIFY(std::abs(g.depressionDeg(s, 0, flat) - std::atan2(H, s) * kRadToDeg) < 1e-12);
    // Curved: law of cosines in the effective-earth plane, independently, with the radius typed:
    // 4/3 of WGS84's b (the Gaussian radius on the equator, where the patch is centred).
    const EarthModel earth;
    const double Re = 8475669.7523;
    const double t = s / Re;
    const double a = Re + H, b = Re;
    const double chord = std::sqrt(a * a + b * b - 2 * a * b * std::cos(t));
    // Angle at the radar between the downward vertical and the target: sin rule.
    const double atRadar = std::asin(b * std::sin(t) / chord);
    const double expected = 90.0 - atRadar * kRadToDeg;
    QVERIFY2(std::abs(g.depressionDeg(s, 0, earth) - expected) < 1e-7, // asin loses digits
             qPrintable(QString("%1 vs %2").arg(g.depressionDeg(s, 0, earth)).arg(expected)));
    QVERIFY(g.depressionDeg(s, 0, earth) > g.depressionDeg(s, 0, flat)); // the earth falls away
    QVERIFY(std::abs(g.grazingDeg(s, 0, earth) - (expected - t * kRadToDeg)) < 1e-7);
    // At 40 nmi the 4/3-earth drop is 323.735 m: the exact circle, sqrt(Re^2 + d^2) - Re with
    // Re = 8475669.7523 m and d = 74080 m, evaluated in 40-digit decimal arithmetic. The shadow
    // stage's tangent uses the parabola d^2 / 2Re (6 mm more at this range), so 1 cm.
    const double s40 = 40 * 1852.0, A = 1000.0;
    const double drop = depressionTangent(A, 0, s40, g.twoEffectiveRadiusM(earth)) * s40 - A;
    QVERIFY2(std::abs(drop - 323.735) < 0.01, qPrintable(QString::number(drop, 'f', 4)));
    QCOMPARE(depressionTangent(A, 0, s40, g.twoEffectiveRadiusM(flat)), A / s40); // no drop on the flat earth
}

void TestGeometry::badValuesNamed()
{
    struct Case {
        const char* field;
        PatchRequest r;
    };
    PatchRequest base = requestAt({10, 10}, 10, 0, 1.3, 256);
    PatchRequest a = base;
    a.grid = 32;
    PatchRequest b = base;
    b.scaleNmi = -1;
    PatchRequest c = base;
    c.ownship.altFt = 0;
    PatchRequest d = base;
    d.center.latDeg = 91;
    for (const Case& k : {Case{"grid", a}, Case{"scaleNmi", b}, Case{"altFt", c}, Case{"center", d}}) {
        try {
            PatchGeometry g(k.r);
            QFAIL(k.field);
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains(k.field), e.what());
        }
    }
}

QTEST_GUILESS_MAIN(TestGeometry)
#include "test_geometry.moc"
