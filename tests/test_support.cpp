// The test support itself: GDAL failures become test failures unless declared. The failing
// paths run in a child process (this executable, one *_child function, with
// SARSNAP_TEST_SUPPORT_CHILD=1), which must fail for the parent to pass. Also the start-up
// setting of OpenCV's thread count (base/OpenCvThreads.h, tests/OpenCvThreadsAtStart.cpp).
#include "TestSupport.h"

#include "base/Error.h"
#include "base/OpenCvThreads.h"

#include <opencv2/core/utility.hpp>

#include <cpl_error.h>

#include <QCoreApplication>
#include <QProcess>
#include <QTest>

#include <chrono>
#include <mutex>
#include <set>
#include <thread>

using namespace sarsnap::test;

namespace {

bool inChild() { return qEnvironmentVariableIntValue("SARSNAP_TEST_SUPPORT_CHILD") == 1; }

void raiseFailure(const char* what) { CPLError(CE_Failure, CPLE_AppDefined, "%s", what); }

struct ChildRun {
    int exitCode = -1;
    QString output;
};

ChildRun runChild(const char* function, const QString& openCvThreads = {})
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SARSNAP_TEST_SUPPORT_CHILD", "1");
    if (!openCvThreads.isNull()) env.insert("OPENCV_FOR_THREADS_NUM", openCvThreads);
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QCoreApplication::applicationFilePath(), {QString::fromLatin1(function)});
    if (!p.waitForFinished(60000)) p.kill();
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromLocal8Bit(p.readAll())};
}

} // namespace

class TestSupport : public QObject {
    Q_OBJECT
private slots:
    void declaredFailuresAreCounted();
    void warningsAreNotFailures();
    void undeclaredFailureFailsTheTest();
    void undeclaredFailureOnAWorkerThreadFailsTheTest();
    void undeclaredFailureOnAWorkerThreadFailsTheExecutable();
    void declaredFailureThatDoesNotOccurFailsTheTest();
    void openCvThreadsVariableKeepsLoopsOnTheCallingThread();
    void openCvThreadsVariableRefusesBadValues();

    // Run only as children (skipped otherwise): each must fail.
    void undeclaredOnTestThread_child();
    void undeclaredOnWorkerThenChecked_child();
    void undeclaredOnWorkerNeverChecked_child();
    void declaredButAbsent_child();
    void openCvLoopsOnOneThread_child();
};

void TestSupport::declaredFailuresAreCounted()
{
    ExpectGdalFailure outer("^corrupt block");
    {
        ExpectGdalFailure inner("^corrupt block 7$");
        raiseFailure("corrupt block 7"); // the innermost matching scope counts it
        std::thread worker([] { raiseFailure("corrupt block 7"); });
        worker.join();
        QCOMPARE(inner.seen(), 2);
        raiseFailure("corrupt block 8"); // not the inner pattern: the outer one
    }
    QCOMPARE(outer.seen(), 1);
    ExpectGdalFailure maybe("never raised", ExpectGdalFailure::Occurs::MayOccur);
    QCOMPARE(maybe.seen(), 0);
}

void TestSupport::warningsAreNotFailures()
{
    CPLError(CE_Warning, CPLE_AppDefined, "a warning is printed, not a failure");
    CPLError(CE_Debug, CPLE_AppDefined, "debug output is not a failure");
}

void TestSupport::undeclaredFailureFailsTheTest()
{
    const ChildRun r = runChild("undeclaredOnTestThread_child");
    QVERIFY2(r.exitCode != 0, qPrintable(r.output));
    QVERIFY2(r.output.contains("FAIL!") && r.output.contains("unexpected GDAL CE_Failure") && r.output.contains("no one declared this"),
             qPrintable(r.output));
}

void TestSupport::undeclaredFailureOnAWorkerThreadFailsTheTest()
{
    const ChildRun r = runChild("undeclaredOnWorkerThenChecked_child");
    QVERIFY2(r.exitCode != 0, qPrintable(r.output));
    QVERIFY2(r.output.contains("FAIL!") && r.output.contains("from a worker thread"), qPrintable(r.output));
}

void TestSupport::undeclaredFailureOnAWorkerThreadFailsTheExecutable()
{
    const ChildRun r = runChild("undeclaredOnWorkerNeverChecked_child");
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.output.contains("not reported inside a test") && r.output.contains("unchecked worker failure"), qPrintable(r.output));
}

void TestSupport::declaredFailureThatDoesNotOccurFailsTheTest()
{
    const ChildRun r = runChild("declaredButAbsent_child");
    QVERIFY2(r.exitCode != 0, qPrintable(r.output));
    QVERIFY2(r.output.contains("FAIL!") && r.output.contains("did not occur"), qPrintable(r.output));
}

void TestSupport::undeclaredOnTestThread_child()
{
    if (!inChild()) QSKIP("runs as a child of undeclaredFailureFailsTheTest");
    raiseFailure("no one declared this");
}

void TestSupport::undeclaredOnWorkerThenChecked_child()
{
    if (!inChild()) QSKIP("runs as a child of undeclaredFailureOnAWorkerThreadFailsTheTest");
    std::thread worker([] { raiseFailure("from a worker thread"); });
    worker.join();
    checkGdalErrors();
}

void TestSupport::undeclaredOnWorkerNeverChecked_child()
{
    if (!inChild()) QSKIP("runs as a child of undeclaredFailureOnAWorkerThreadFailsTheExecutable");
    // Nothing on the test thread looks before the executable ends: the exit status says so.
    std::thread worker([] {
        // Outside any test function as far as the handler can tell is fine too: recorded either way.
        raiseFailure("unchecked worker failure");
    });
    worker.join();
}

void TestSupport::declaredButAbsent_child()
{
    if (!inChild()) QSKIP("runs as a child of declaredFailureThatDoesNotOccurFailsTheTest");
    ExpectGdalFailure e("a failure that never comes");
}

// The ThreadSanitizer run relies on this (packaging/sanitize.sh): with OPENCV_FOR_THREADS_NUM=1
// every parallel_for_ body must run on the thread that called it, never on a TBB worker. Debian's
// OpenCV (TBB backend) ignores the variable by itself; the executable's start-up applies it.
void TestSupport::openCvThreadsVariableKeepsLoopsOnTheCallingThread()
{
    if (cv::getNumberOfCPUs() < 2) QSKIP("one processor: OpenCV would run the loop on one thread anyway");
    const ChildRun r = runChild("openCvLoopsOnOneThread_child", "1");
    QVERIFY2(r.exitCode == 0 && r.output.contains("PASS   : TestSupport::openCvLoopsOnOneThread_child()"), qPrintable(r.output));
}

void TestSupport::openCvLoopsOnOneThread_child()
{
    if (!inChild()) QSKIP("runs as a child of openCvThreadsVariableKeepsLoopsOnTheCallingThread");
    QCOMPARE(cv::getNumThreads(), 1);
    std::mutex m;
    std::set<std::thread::id> ran;
    // 64 stripes of 2 ms each: with two threads allowed TBB spreads them over both.
    cv::parallel_for_(
        cv::Range(0, 64),
        [&](const cv::Range&) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            const std::lock_guard lock(m);
            ran.insert(std::this_thread::get_id());
        },
        64);
    QCOMPARE(ran.size(), size_t(1));
    QVERIFY(*ran.begin() == std::this_thread::get_id());
}

void TestSupport::openCvThreadsVariableRefusesBadValues()
{
    const QByteArray before = qgetenv("OPENCV_FOR_THREADS_NUM");
    const bool wasSet = qEnvironmentVariableIsSet("OPENCV_FOR_THREADS_NUM");
    for (const char* bad : {"two", "-1", "1025", "3x"}) {
        qputenv("OPENCV_FOR_THREADS_NUM", bad);
        QString message;
        try {
            sarsnap::core::applyOpenCvThreadsVariable();
        } catch (const sarsnap::core::InputError& e) {
            message = QString::fromStdString(e.what());
        }
        QVERIFY2(message.contains("OPENCV_FOR_THREADS_NUM") && message.contains(QString("'%1'").arg(bad)) && message.contains("0 to 1024"),
                 qPrintable(QString("%1: '%2'").arg(bad, message)));
    }
    qputenv("OPENCV_FOR_THREADS_NUM", "0");
    QCOMPARE(sarsnap::core::applyOpenCvThreadsVariable(), 0); // OpenCV's default, nothing applied
    if (wasSet) qputenv("OPENCV_FOR_THREADS_NUM", before);
    else qunsetenv("OPENCV_FOR_THREADS_NUM");
}

QTEST_GUILESS_MAIN(TestSupport)
#include "test_support.moc"
