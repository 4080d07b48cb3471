// SPDX-License-Identifier: GPL-3.0-or-later
// TorquePlot and ErrorPlot: live fill up to the playback time, joint selector, compare, log scale.
#include <QCheckBox>
#include <QComboBox>
#include <QSignalSpy>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>

#include "widgets/error_plot.hpp"
#include "widgets/torque_plot.hpp"

using posturelab::widgets::ErrorPlot;
using posturelab::widgets::ErrorSeries;
using posturelab::widgets::JointSeries;
using posturelab::widgets::TorquePlot;

namespace {

/// The paper's run: 1601 samples 5 ms apart.
constexpr int kSamples = 1601;
constexpr double kDt = 0.005;

QVector<double> times() {
  QVector<double> t(kSamples);
  for (int k = 0; k < kSamples; ++k) t[k] = k * kDt;
  return t;
}

/// Samples with t_k ≤ t, counted directly.
int countUpTo(const QVector<double>& t, double limit) {
  int n = 0;
  for (double v : t) n += v <= limit ? 1 : 0;
  return n;
}

JointSeries series(int joints, double scale) {
  JointSeries s;
  s.t = times();
  for (int i = 0; i < joints; ++i) {
    QVector<double> v(kSamples);
    for (int k = 0; k < kSamples; ++k) v[k] = scale * std::sin(0.5 * s.t[k] + i);
    s.perJoint.push_back(v);
  }
  return s;
}

int visibleGraphs(QCustomPlot* plot) {
  int n = 0;
  for (int i = 0; i < plot->graphCount(); ++i) n += plot->graph(i)->visible() ? 1 : 0;
  return n;
}

ErrorSeries errors(posturelab::ControllerType controller, double scale) {
  ErrorSeries e;
  e.controller = controller;
  e.t = times();
  for (double t : e.t) {
    e.postureError << scale * t * t;  // 0 at t = 0: a gap on a log axis
    e.tipError << 0.1 * scale * t;
  }
  return e;
}

}  // namespace

class TestGuiWidgetsPlots : public QObject {
  Q_OBJECT

 private slots:
  void torqueLiveFillFollowsPlayback() {
    TorquePlot plot;
    plot.setFixedSize(640, 360);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    const JointSeries ff = series(3, 0.1), tau = series(3, 0.12);
    plot.setTorques(ff, tau);
    QCOMPARE(plot.jointCount(), 3);
    QCOMPARE(plot.shownSampleCount(), kSamples);  // no playback time yet: everything
    for (double t : {2.0, 0.7, 5.123, 0.0, -1.0, 8.0, 3.3}) {
      plot.setPlaybackTime(t);
      const int expected = countUpTo(ff.t, t);
      QCOMPARE(plot.shownSampleCount(), expected);
      for (int i = 0; i < plot.plot()->graphCount(); ++i) {
        QCPGraph* g = plot.plot()->graph(i);
        QCOMPARE(g->dataCount(), expected);
        if (expected > 0) QCOMPARE(g->data()->at(expected - 1)->key, ff.t[expected - 1]);
      }
    }
    // the shown samples are the series' own values: τ of joint 2 at the last shown sample
    plot.setPlaybackTime(1.0);
    const int n = countUpTo(tau.t, 1.0);
    QCPGraph* tau2 = plot.plot()->graph(3);  // graphs: ff1, τ1, ff2, τ2, …
    QCOMPARE(tau2->data()->at(n - 1)->value, tau.perJoint[1][n - 1]);
  }

  void torqueJointSelector() {
    TorquePlot plot;
    plot.setFixedSize(640, 360);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.setTorques(series(4, 0.1), series(4, 0.1));
    QCOMPARE(plot.jointSelector()->count(), 5);  // all + 4 joints
    QCOMPARE(visibleGraphs(plot.plot()), 8);
    QSignalSpy selected(&plot, &TorquePlot::jointSelected);
    plot.jointSelector()->setFocus();
    QTest::keyClick(plot.jointSelector(), Qt::Key_Down);  // "joint 1"
    QTest::keyClick(plot.jointSelector(), Qt::Key_Down);  // "joint 2"
    QCOMPARE(selected.count(), 2);
    QCOMPARE(selected.last().at(0).toInt(), 1);
    QCOMPARE(plot.selectedJoint(), 1);
    QCOMPARE(visibleGraphs(plot.plot()), 2);  // τ_ff and τ of joint 2
    QVERIFY(plot.plot()->graph(2)->visible() && plot.plot()->graph(3)->visible());
    QCOMPARE(plot.plot()->graph(2)->pen().style(), Qt::DashLine);  // τ_ff dashed
    QCOMPARE(plot.plot()->graph(3)->pen().style(), Qt::SolidLine);
    // new data with fewer joints keeps a valid selection
    plot.setTorques(series(1, 0.1), series(1, 0.1));
    QCOMPARE(plot.selectedJoint(), -1);
    QCOMPARE(visibleGraphs(plot.plot()), 2);
  }

  void errorCompareAndLogScale() {
    ErrorPlot plot;
    plot.setFixedSize(640, 480);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    using posturelab::ControllerType;
    plot.setRuns({errors(ControllerType::Feedforward, 1e-4), errors(ControllerType::Pd, 1e-2),
                  errors(ControllerType::OpenLoop, 1.0), errors(ControllerType::ComputedTorque, 1e-5)});
    QCOMPARE(plot.runCount(), 4);
    QCOMPARE(plot.visibleCurveCount(), 1);  // compare off: the scene's controller only
    QSignalSpy compare(&plot, &ErrorPlot::compareToggled);
    QTest::mouseClick(plot.compareBox(), Qt::LeftButton);
    QCOMPARE(compare.count(), 1);
    QCOMPARE(compare.at(0).at(0).toBool(), true);
    QCOMPARE(plot.visibleCurveCount(), 4);

    plot.setPlaybackTime(4.0);
    QCOMPARE(plot.shownSampleCount(), countUpTo(times(), 4.0));

    QSignalSpy log(&plot, &ErrorPlot::logScaleToggled);
    QCPAxis* y = plot.plot()->axisRect(0)->axis(QCPAxis::atLeft);
    QCOMPARE(y->scaleType(), QCPAxis::stLinear);
    QCPGraph* first = plot.plot()->graph(0);
    QCOMPARE_EQ(first->data()->at(0)->value, 0.0);
    QTest::mouseClick(plot.logScaleBox(), Qt::LeftButton);
    QCOMPARE(log.count(), 1);
    QVERIFY(plot.logScale());
    QCOMPARE(y->scaleType(), QCPAxis::stLogarithmic);
    QVERIFY(!y->ticker().dynamicCast<QCPAxisTickerLog>().isNull());
    QVERIFY(std::isnan(first->data()->at(0)->value));  // error 0 is a gap on a log axis
    QCOMPARE(plot.shownSampleCount(), countUpTo(times(), 4.0));  // the playback time is kept
    QVERIFY(y->range().lower > 0.0);
    QTest::mouseClick(plot.logScaleBox(), Qt::LeftButton);
    QCOMPARE(y->scaleType(), QCPAxis::stLinear);
    QCOMPARE_EQ(first->data()->at(0)->value, 0.0);
  }
};

QTEST_MAIN(TestGuiWidgetsPlots)
#include "test_gui_widgets_plots.moc"
