#pragma once
// The workstation window as the GUI tests start it: shown, active (shortcuts such as F5 and F11
// need it) and with the embedded default scene loaded.
#include "MainWindow.h"

#include <QSignalSpy>
#include <QTest>

#include <memory>

namespace sarsnap::test {

/// Long enough for the first default-scene build on a loaded machine.
constexpr int kLoadMs = 120000;

/// A 1600 x 1000 window with the default scene loaded; nullptr when it never got active or
/// the scene never loaded.
inline std::unique_ptr<app::MainWindow> windowWithDefaultScene()
{
    auto w = std::make_unique<app::MainWindow>();
    w->resize(1600, 1000);
    w->show();
    w->activateWindow();
    if (!QTest::qWaitForWindowActive(w.get())) return nullptr;
    QSignalSpy loaded(w.get(), &app::MainWindow::sceneLoaded);
    w->openScene("default");
    if (!loaded.wait(kLoadMs)) return nullptr;
    return w;
}

} // namespace sarsnap::test
