#pragma once
// Helpers shared by the Qt Test executables: where the real data lives, skipping when it is
// absent, small GDAL rasters made by the tests themselves, and GDAL errors as test failures.
#include <QRegularExpression>
#include <QString>
#include <QTest>

#include <functional>
#include <string>
#include <vector>

namespace sarsnap::test {

/// ../shared/data (or $SARSNAP_DATA: an empty folder there hides the data, to see the skips);
/// empty when absent.
QString sharedDataDir();

/// The message of a skip for absent real data: "real data absent: <what> (...)". runTests()
/// tells these skips from others by its start.
QString noDataMessage(const QString& what);

/// Skips the current test function (or data row) because the real data `what` is absent.
#define SARSNAP_SKIP_NO_DATA(what) QSKIP(qPrintable(sarsnap::test::noDataMessage(what)))

/// Skips the current test with a clear message when ../shared/data/<sub> is absent.
#define SARSNAP_REQUIRE_DATA(sub)                                                                                                          \
    const QString dataDir_ = sarsnap::test::sharedDataDir();                                                                               \
    if (dataDir_.isEmpty() || !QFileInfo::exists(dataDir_ + "/" sub))                                                                      \
        SARSNAP_SKIP_NO_DATA(QString("%1/%2").arg(dataDir_.isEmpty() ? QString("../shared/data") : dataDir_, sub));

/// CTest's code for a skipped test (SKIP_RETURN_CODE, set by sarsnap_add_test).
constexpr int kSkipExitCode = 77;

/// QTest::qExec, then kSkipExitCode when nothing failed, no test function or data row passed
/// and at least one skipped for absent real data (SARSNAP_SKIP_NO_DATA): Qt Test itself exits 0
/// then, and CTest would print "Passed" for a test that tested nothing. The count comes from a
/// TAP log Qt Test writes beside the usual text on stdout (only when the command line names no
/// logger of its own). A real failure count of 77 is returned as 1, not as a skip.
int runTests(QObject* test, int argc, char** argv);

/// main() for a test with functions that need ../shared/data: as QTEST_MAIN (App QApplication)
/// or QTEST_GUILESS_MAIN (App QCoreApplication), with runTests()'s exit code.
#define SARSNAP_TEST_MAIN(TestObject, App)                                                                                                 \
    int main(int argc, char* argv[])                                                                                                       \
    {                                                                                                                                      \
        App app(argc, argv);                                                                                                               \
        app.setAttribute(Qt::AA_Use96Dpi, true);                                                                                           \
        TestObject tc;                                                                                                                     \
        QTEST_SET_MAIN_SOURCE_PATH                                                                                                         \
        return sarsnap::test::runTests(&tc, argc, argv);                                                                                   \
    }

/// Writes a single-band Float32 GeoTIFF. `epsg` 4326 for lat/lon; gt is GDAL's geotransform.
void writeRaster(const std::string& path, int width, int height, const double gt[6], int epsg, const std::vector<float>& values,
                 const double* noData = nullptr);

/// A VRT mosaic of 4 x 4 geographic tiles of 600 x 600 posts at 3" (2400 x 2400 posts, 10 x 10
/// DEM blocks) over 0..2 degrees; value(tileRow, tileCol, postRow, postCol) in metres.
std::string writeTileMosaic(const std::string& dir, const std::function<float(int, int, int, int)>& value);

/// Runs `program` with `args` to its end (at most ten minutes), its output and errors merged
/// into `log`; returns its exit code, -1 when it does not start, -2 when it crashes.
int runProcess(const QString& program, const QStringList& args, QString* log = nullptr);

/// The thread count for the multi-threaded leg of a test that compares OpenCV loops on several
/// threads with one: `wanted`, or the count OPENCV_FOR_THREADS_NUM asks for when it is set to
/// 1 or more (base/OpenCvThreads.h). The ThreadSanitizer run sets 1: OpenCV's loops run on TBB,
/// which is not instrumented, so TSan cannot see its hand-offs and would report every loop body
/// as a race; a test that raised the count itself would bring them back.
int openCvLoopThreads(int wanted);

/// A fresh temporary folder under the build tree for one test.
std::string tempDir(const std::string& name);

/// GDAL errors as test failures (as Subsurface's test base does for its own errors). Installed
/// before main() in every executable that uses anything of this file (a static initializer);
/// a test that uses nothing else calls it from initTestCase (installing twice is harmless).
/// Any CE_Failure or CE_Fatal that no ExpectGdalFailure in scope declares fails the running test:
/// at once when raised on the test thread (the test's log shows GDAL's message), or, raised on
/// a worker thread, at the next check on the test thread (checkGdalErrors(), the next GDAL
/// error, the next ExpectGdalFailure opened or closed) and at the latest when the executable
/// exits (status 1, the messages printed). Warnings and debug output go to GDAL's default handler.
void installGdalErrorHandler();

/// Fails the running test for every unexpected GDAL failure recorded on other threads since
/// the last check.
void checkGdalErrors();

/// Declares, for its scope, GDAL failures the test provokes on purpose (corrupt or truncated
/// files): CE_Failure messages matching `pattern` are printed as expected and counted, not
/// failures. With AtLeastOne (the default) the scope must see one, or the test fails when it
/// closes (open it after any QSKIP). Scopes nest; the innermost matching one counts the message.
class ExpectGdalFailure {
public:
    enum class Occurs { AtLeastOne, MayOccur };
    explicit ExpectGdalFailure(const QString& pattern, Occurs occurs = Occurs::AtLeastOne);
    ~ExpectGdalFailure();
    ExpectGdalFailure(const ExpectGdalFailure&) = delete;
    ExpectGdalFailure& operator=(const ExpectGdalFailure&) = delete;
    /// Matching failures seen so far.
    int seen() const;
    const QRegularExpression& pattern() const { return pattern_; }

private:
    friend struct GdalErrorState;
    QRegularExpression pattern_;
    Occurs occurs_;
    int seen_ = 0; // guarded by the handler's mutex
};

} // namespace sarsnap::test
