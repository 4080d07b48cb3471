// SPDX-License-Identifier: GPL-3.0-or-later
// The Phase plane dock as a user meets it: a time-optimal scene (paper-motors) shows the
// profile ż(z) under the maximum-velocity curve, as the retimer computed them; a scene with
// another timing shows the one-line explanation; Simulation ▸ Fastest timing brings the curves
// and Ctrl+Z takes them away again; the View menu lists the dock.

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLocale>
#include <QMenuBar>
#include <QTest>

#include <cmath>
#include <memory>

#include <qcustomplot.h>

#include "app/gui/main_window.hpp"
#include "app/gui/phase_plane_dock.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "widgets/phase_plane_plot.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/properties_fields.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Hang guard for a run [ms]; not a timing limit.
constexpr int kIdleWait = 60000;

QAction* actionNamed(MainWindow& window, const QString& text) {
  for (QAction* action : window.findChildren<QAction*>())
    if (action->text() == text) return action;
  return nullptr;
}

QCPGraph* graphNamed(QCustomPlot* plot, const QString& name) {
  for (int k = 0; k < plot->graphCount(); ++k)
    if (plot->graph(k)->name() == name) return plot->graph(k);
  return nullptr;
}

}  // namespace

class TestGuiPhasePlane : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_phase_plane"));
    QLocale::setDefault(QLocale::c());
  }
  void cleanup() { window_.reset(); }

  void timeOptimalSceneShowsTheCurves() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), QSize(1400, 900),
                                    kIdleWait);
    QVERIFY(window_ != nullptr);
    auto* dock = window_->findChild<PhasePlaneDock*>(QStringLiteral("phasePlaneView"));
    QVERIFY(dock != nullptr);
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    widgets::PhasePlanePlot* plot = dock->plot();
    QVERIFY2(plot->hasCurves(), qPrintable(plot->note()));
    const auto retimed = retimeScene(window_->document()->scene(), kDefaultRetimeGrid, std::nullopt,
                                     RetimeDetail::WithPhasePlane);
    QVERIFY2(retimed, retimed.error().c_str());
    QCPGraph* profile = graphNamed(plot->plot(), widgets::PhasePlanePlot::profileName());
    QCPGraph* boundary = graphNamed(plot->plot(), widgets::PhasePlanePlot::boundaryName());
    QVERIFY(profile != nullptr && boundary != nullptr);
    QCOMPARE(profile->dataCount(), static_cast<int>(retimed->phasePlane.z.size()));
    QCOMPARE(boundary->dataCount(), profile->dataCount());
    // The drawn profile is the retimer's, and stays under the drawn boundary.
    const int middle = profile->dataCount() / 2;
    QCOMPARE(profile->data()->at(middle)->value, retimed->phasePlane.profile[static_cast<std::size_t>(middle)]);
    for (int k = 0; k < profile->dataCount(); ++k)
      QVERIFY(profile->data()->at(k)->value <= boundary->data()->at(k)->value * (1 + 1e-9) + 1e-12);
    QVERIFY2(plot->note().contains(QStringLiteral("T = ")), qPrintable(plot->note()));
    // The View menu shows and hides the dock.
    auto* frame = window_->findChild<QDockWidget*>(QStringLiteral("phasePlaneDock"));
    QVERIFY(frame != nullptr);
    bool listed = false;
    for (QAction* menu : window_->menuBar()->actions())
      if (menu->menu() != nullptr && menu->text() == QStringLiteral("&View"))
        listed = menu->menu()->actions().contains(frame->toggleViewAction());
    QVERIFY(listed);
  }

  void otherTimingShowsTheExplanationUntilFastestTiming() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), QSize(1400, 900), kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    auto* dock = window_->findChild<PhasePlaneDock*>(QStringLiteral("phasePlaneView"));
    QVERIFY(dock != nullptr);
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(!dock->plot()->hasCurves());
    QCOMPARE(dock->plot()->note(), PhasePlaneDock::notTimeOptimal());
    // A torque limit typed in, then Simulation ▸ Fastest timing: the curves come.
    testing::typeInto(testing::propertiesField(*window_, "/arm/torque_limit"), QStringLiteral("0.3"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(!dock->plot()->hasCurves());
    QAction* fastest = actionNamed(*window_, QStringLiteral("&Fastest timing"));
    QVERIFY(fastest != nullptr);
    fastest->trigger();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY2(dock->plot()->hasCurves(), qPrintable(dock->plot()->note()));
    // Ctrl+Z: back to bang-bang, back to the explanation.
    QApplication::setActiveWindow(window_.get());
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(window_->document()->scene().timing.profile != TimingProfile::TimeOptimal);
    QVERIFY(!dock->plot()->hasCurves());
    QCOMPARE(dock->plot()->note(), PhasePlaneDock::notTimeOptimal());
  }

 private:
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiPhasePlane)
#include "test_gui_phase_plane.moc"
