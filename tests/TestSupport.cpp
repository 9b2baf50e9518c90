#include "TestSupport.h"

#include <QCoreApplication>
#include <QFile>
#include <QProcess>

#include <QDir>
#include <QFileInfo>

#include <cpl_error.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace sarsnap::test {

int runProcess(const QString& program, const QStringList& args, QString* log)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForStarted(30000)) return -1;
    p.waitForFinished(600000);
    if (log) *log = QString::fromLocal8Bit(p.readAll());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
}

int openCvLoopThreads(int wanted)
{
    bool ok = false;
    const int pinned = qEnvironmentVariableIntValue("OPENCV_FOR_THREADS_NUM", &ok);
    return ok && pinned >= 1 ? pinned : wanted;
}

QString sharedDataDir()
{
    QString d = qEnvironmentVariable("SARSNAP_DATA");
    if (d.isEmpty()) d = QStringLiteral(SARSNAP_DEFAULT_DATA_DIR);
    return QFileInfo::exists(d) ? QDir(d).absolutePath() : QString();
}

namespace {
constexpr const char* kNoDataStart = "real data absent: ";
}

QString noDataMessage(const QString& what)
{
    return QString("%1%2 (../shared/data, or $SARSNAP_DATA; see ../shared/data/README.md)").arg(kNoDataStart, what);
}

int runTests(QObject* test, int argc, char** argv)
{
    std::vector<std::string> args(argv, argv + argc);
    // A logger the caller chose (-o, or a format option) is left alone: no TAP log, no skip code.
    static const std::set<std::string> loggerOptions = {"-o", "-txt", "-csv", "-xml", "-lightxml", "-junitxml", "-teamcity", "-tap"};
    const bool ownLogger = std::any_of(args.begin() + 1, args.end(), [](const std::string& a) { return loggerOptions.count(a) > 0; });
    const std::string tap =
        (std::filesystem::temp_directory_path() / ("sarsnap_test_" + std::to_string(QCoreApplication::applicationPid()) + ".tap")).string();
    if (!ownLogger) {
        for (const char* a : {"-o", "-,txt", "-o"}) args.push_back(a);
        args.push_back(tap + ",tap");
    }
    std::vector<char*> av;
    for (std::string& a : args) av.push_back(a.data());
    av.push_back(nullptr);
    const int rc = QTest::qExec(test, static_cast<int>(args.size()), av.data());
    if (ownLogger) return rc == kSkipExitCode ? 1 : rc;
    // TAP: "ok N - function(row)", "ok N - function() # SKIP reason", "not ok N - ...".
    int passed = 0, dataSkips = 0, failed = 0;
    QFile f(QString::fromStdString(tap));
    if (f.open(QIODevice::ReadOnly)) {
        for (const QByteArray& line : f.readAll().split('\n')) {
            const bool ok = line.startsWith("ok "), notOk = line.startsWith("not ok ");
            if (!ok && !notOk) continue;
            const qsizetype dash = line.indexOf(" - ");
            const QByteArray what = dash >= 0 ? line.mid(dash + 3) : line;
            if (notOk && !what.contains("# TODO")) ++failed;
            else if (what.contains("# SKIP")) dataSkips += what.contains(QByteArray("# SKIP ") + kNoDataStart) ? 1 : 0;
            else if (!what.startsWith("initTestCase()") && !what.startsWith("cleanupTestCase()")) ++passed;
        }
        f.close();
    }
    f.remove();
    if (rc != 0) return rc == kSkipExitCode ? 1 : rc;
    if (failed == 0 && passed == 0 && dataSkips > 0) {
        std::printf("%d test functions or rows skipped for absent real data and none passed: exit %d (CTest: Skipped)\n", dataSkips,
                    kSkipExitCode);
        return kSkipExitCode;
    }
    return 0;
}

void writeRaster(const std::string& path, int width, int height, const double gt[6], int epsg, const std::vector<float>& values,
                 const double* noData)
{
    GDALAllRegister();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr ds(drv->Create(path.c_str(), width, height, 1, GDT_Float32, nullptr));
    if (!ds) throw std::runtime_error("cannot create " + path);
    ds->SetGeoTransform(const_cast<double*>(gt));
    OGRSpatialReference srs;
    srs.importFromEPSG(epsg);
    ds->SetSpatialRef(&srs);
    GDALRasterBand* b = ds->GetRasterBand(1);
    if (noData) b->SetNoDataValue(*noData);
    if (b->RasterIO(GF_Write, 0, 0, width, height, const_cast<float*>(values.data()), width, height, GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("cannot write " + path);
}

std::string writeTileMosaic(const std::string& dir, const std::function<float(int, int, int, int)>& value)
{
    std::vector<std::string> tiles;
    const double step = 1.0 / 1200;
    for (int ty = 0; ty < 4; ++ty)
        for (int tx = 0; tx < 4; ++tx) {
            const double gt[6] = {tx * 0.5, step, 0, 2.0 - ty * 0.5, 0, -step};
            std::vector<float> v(600 * 600);
            for (int r = 0; r < 600; ++r)
                for (int c = 0; c < 600; ++c) v[r * 600 + c] = value(ty, tx, r, c);
            tiles.push_back(dir + "/tile_" + std::to_string(ty) + "_" + std::to_string(tx) + ".tif");
            writeRaster(tiles.back(), 600, 600, gt, 4326, v);
        }
    std::vector<const char*> names;
    for (auto& t : tiles) names.push_back(t.c_str());
    const std::string vrt = dir + "/mosaic.vrt";
    int err = 0;
    GDALDatasetH ds = GDALBuildVRT(vrt.c_str(), static_cast<int>(names.size()), nullptr, names.data(), nullptr, &err);
    if (!ds) throw std::runtime_error("cannot build " + vrt);
    GDALClose(ds);
    return vrt;
}

std::string tempDir(const std::string& name)
{
    const auto p = std::filesystem::path(SARSNAP_TEST_TMP) / name;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p.string();
}

struct GdalErrorState {
    std::mutex mutex;
    std::thread::id testThread = std::this_thread::get_id(); // static initialization runs on main's thread
    std::vector<ExpectGdalFailure*> expected;                // innermost last
    std::vector<std::string> pending;                        // unexpected, raised off the test thread
    bool installed = false;

    static GdalErrorState& get()
    {
        static GdalErrorState* s = new GdalErrorState; // never destroyed: used from atexit
        return *s;
    }

    /// Under the mutex: the innermost expectation matching msg, counted.
    bool expectedLocked(const char* msg)
    {
        const QString m = QString::fromUtf8(msg);
        for (auto it = expected.rbegin(); it != expected.rend(); ++it)
            if ((*it)->pattern_.match(m).hasMatch()) {
                ++(*it)->seen_;
                return true;
            }
        return false;
    }

    void flushPending()
    {
        std::vector<std::string> out;
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (std::this_thread::get_id() != testThread) return;
            out.swap(pending);
        }
        for (const std::string& e : out) QTest::qFail(e.c_str(), __FILE__, __LINE__);
    }
};

namespace {

void CPL_STDCALL gdalErrorHandler(CPLErr cls, CPLErrorNum num, const char* msg)
{
    if (cls != CE_Failure && cls != CE_Fatal) {
        CPLDefaultErrorHandler(cls, num, msg);
        return;
    }
    GdalErrorState& st = GdalErrorState::get();
    std::string entry;
    {
        std::lock_guard<std::mutex> lock(st.mutex);
        if (st.expectedLocked(msg)) {
            std::fprintf(stderr, "GDAL error %d (expected, declared by the test): %s\n", static_cast<int>(num), msg);
            return;
        }
        const char* fn = QTest::currentTestFunction();
        entry = "unexpected GDAL " + std::string(cls == CE_Fatal ? "CE_Fatal" : "CE_Failure") + " " + std::to_string(num) + ": " + msg +
                (fn ? std::string(" (during ") + fn + ")" : std::string(" (outside any test function)"));
        std::fprintf(stderr, "%s\n", entry.c_str());
        if (std::this_thread::get_id() != st.testThread || !fn) {
            st.pending.push_back(entry);
            return;
        }
    }
    st.flushPending();
    QTest::qFail(entry.c_str(), __FILE__, __LINE__);
}

void reportPendingAtExit()
{
    GdalErrorState& st = GdalErrorState::get();
    std::lock_guard<std::mutex> lock(st.mutex);
    if (st.pending.empty()) return;
    std::fprintf(stderr, "FAIL: %zu unexpected GDAL failure(s) not reported inside a test:\n", st.pending.size());
    for (const std::string& e : st.pending) std::fprintf(stderr, "  %s\n", e.c_str());
    std::fflush(stderr);
    std::_Exit(1);
}

[[maybe_unused]] const bool kGdalHandlerInstalled = (installGdalErrorHandler(), true);

} // namespace

void installGdalErrorHandler()
{
    GdalErrorState& st = GdalErrorState::get();
    std::lock_guard<std::mutex> lock(st.mutex);
    if (st.installed) return;
    st.installed = true;
    CPLSetErrorHandler(gdalErrorHandler);
    std::atexit(reportPendingAtExit);
}

void checkGdalErrors() { GdalErrorState::get().flushPending(); }

ExpectGdalFailure::ExpectGdalFailure(const QString& pattern, Occurs occurs) : pattern_(pattern), occurs_(occurs)
{
    GdalErrorState& st = GdalErrorState::get();
    st.flushPending();
    std::lock_guard<std::mutex> lock(st.mutex);
    st.expected.push_back(this);
}

ExpectGdalFailure::~ExpectGdalFailure()
{
    GdalErrorState& st = GdalErrorState::get();
    int seen = 0;
    {
        std::lock_guard<std::mutex> lock(st.mutex);
        st.expected.erase(std::remove(st.expected.begin(), st.expected.end(), this), st.expected.end());
        seen = seen_;
    }
    st.flushPending();
    if (occurs_ == Occurs::AtLeastOne && seen == 0 && std::uncaught_exceptions() == 0 && !QTest::currentTestFailed())
        QTest::qFail(qPrintable("an expected GDAL failure matching '" + pattern_.pattern() + "' did not occur"), __FILE__, __LINE__);
}

int ExpectGdalFailure::seen() const
{
    std::lock_guard<std::mutex> lock(GdalErrorState::get().mutex);
    return seen_;
}

} // namespace sarsnap::test
