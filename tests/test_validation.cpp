// Independent referees: our unsmoothed shadow mask against gdal_viewshed and GRASS
// r.viewshed on the real DEMs (the reference and the shipped default preset at >= 99.5 %), and the
// pipeline's I.N (incidenceDot, collimated, on the DEM's own grid) against gdaldem hillshade -alg Horn.
#include "TestSupport.h"
#include "referees/Referees.h"
#include "base/Error.h"

#include <QFileInfo>
#include <QTest>

using namespace sarsnap::core;
using namespace sarsnap::test;

class TestValidation : public QObject {
    Q_OBJECT
private slots:
    void viewshedAgreement_data();
    void viewshedAgreement();
    void grassAgreement();
    void hillshadeAgreement();
};

void TestValidation::viewshedAgreement_data()
{
    QTest::addColumn<int>("index");
    for (std::size_t i = 0; i < standardViewshedCases().size(); ++i)
        QTest::newRow(standardViewshedCases()[i].name.c_str()) << static_cast<int>(i);
}

void TestValidation::viewshedAgreement()
{
    QFETCH(int, index);
    const ViewshedCase& c = standardViewshedCases()[index];
    const QString data = sharedDataDir();
    const QString local = QString::fromStdString(c.demPath(data.toStdString())).remove("/vsizip/");
    const QString file = local.contains(".zip") ? local.left(local.indexOf(".zip") + 4) : local;
    if (data.isEmpty() || !QFileInfo::exists(file)) SARSNAP_SKIP_NO_DATA(file);
    const std::string dem = c.demPath(data.toStdString());
    // The reference path: at least 99.5 % of patch pixels (boundary bands of one DEM post
    // excluded) agree with gdal_viewshed.
    const ViewshedComparison ref = compareWithViewshed(dem, c.request(Fidelity::Reference));
    qInfo("%s: reference %.3f %% (%ld px counted, all pixels %.2f %%)", c.name.c_str(), 100 * ref.agreement, ref.counted,
          100 * ref.rawAgreement);
    QVERIFY2(ref.agreement >= 0.995, qPrintable(QString("reference agreement %1 %").arg(100 * ref.agreement)));
    QVERIFY(ref.counted > 0.25 * 256 * 256);
    // The shipped default preset is held to the same 99.5 %; fast and report1989 are reported
    // (report1989 is expected lower: that is the point) and must at least have been compared.
    for (Fidelity f : {Fidelity::Default, Fidelity::Fast, Fidelity::Report1989}) {
        const ViewshedComparison v = compareWithViewshed(dem, c.request(f));
        qInfo("%s: %s %.3f %% (all pixels %.2f %%)", c.name.c_str(), fidelityName(f).c_str(), 100 * v.agreement, 100 * v.rawAgreement);
        QVERIFY(v.counted > 0.25 * 256 * 256);
        if (f == Fidelity::Default) QVERIFY2(v.agreement >= 0.995, qPrintable(QString("default agreement %1 %").arg(100 * v.agreement)));
    }
}

void TestValidation::grassAgreement()
{
    if (!grassAvailable()) QSKIP("GRASS GIS not installed (packaging/install-deps.sh installs grass-core)");
    const ViewshedCase& c = standardViewshedCases().front();
    const QString data = sharedDataDir();
    if (data.isEmpty() || !QFileInfo::exists(data + "/" + QString::fromStdString(c.dem)))
        SARSNAP_SKIP_NO_DATA(QString::fromStdString(c.dem));
    const ViewshedComparison g = compareWithViewshed(c.demPath(data.toStdString()), c.request(Fidelity::Reference), Referee::GrassViewshed);
    qInfo("%s vs GRASS r.viewshed: %.3f %%", c.name.c_str(), 100 * g.agreement);
    QVERIFY2(g.agreement >= 0.995, qPrintable(QString::number(100 * g.agreement)));
}

void TestValidation::hillshadeAgreement()
{
    SARSNAP_REQUIRE_DATA("mt_hood/lf_elev_220_mt_hood_utm.tif");
    const std::string dem = (dataDir_ + "/mt_hood/lf_elev_220_mt_hood_utm.tif").toStdString();
    // Every quarter turn of the grid (the light from each edge), low to high sun.
    for (auto [az, alt] : {std::pair{270.0, 10.0}, {0.0, 30.0}, {180.0, 3.0}, {90.0, 45.0}}) {
        const HillshadeComparison h = compareWithHillshade(dem, az, alt, 40.0);
        qInfo("az %.0f alt %.0f: max %.3f grey, RMS %.3f; per-pixel radar at 40 nmi vs collimated over a 2.6 nmi patch: max %.2f, RMS %.2f "
              "grey",
              az, alt, h.maxDiffGrey, h.rmsGrey, h.perPixelVsCollimatedMaxGrey, h.perPixelVsCollimatedRmsGrey);
        // gdaldem rounds to whole grey levels and we compare unrounded values: half a level, and
        // a little for float I.N against gdaldem's double.
        QVERIFY2(h.maxDiffGrey <= 0.51, qPrintable(QString::number(h.maxDiffGrey)));
        QVERIFY2(h.rmsGrey <= 0.35, qPrintable(QString::number(h.rmsGrey)));
        QVERIFY(h.pixels > 700000);
        QVERIFY(h.perPixelVsCollimatedMaxGrey > 0); // the pipeline's per-pixel direction was compared
    }
    QVERIFY_THROWS_EXCEPTION(InputError, compareWithHillshade(dem, 45.0, 30.0, 40.0)); // not on the grid
}

SARSNAP_TEST_MAIN(TestValidation, QCoreApplication)
#include "test_validation.moc"
