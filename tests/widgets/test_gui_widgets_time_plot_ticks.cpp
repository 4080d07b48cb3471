// SPDX-License-Identifier: GPL-3.0-or-later
// Tick labels of the time plots never run into each other (issue 27 item 7): a 0.01 s run
// ("0 0.00250.0050.0075…" before) in a narrow and short torque plot and error plot, a heat
// map of 1000 joints in a short plot. Neighbouring labels of every horizontal axis are at
// least their half widths apart, those of every vertical axis at least a line height; a time
// axis keeps at least two labels.
#include <QTest>
#include <qcustomplot.h>

#include <cmath>

#include "posturelab/sim/simulation.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/torque_figure.hpp"
#include "widgets/torque_plot.hpp"

using namespace posturelab;
using posturelab::widgets::ErrorPlot;
using posturelab::widgets::ErrorSeries;
using posturelab::widgets::JointSeries;
using posturelab::widgets::TorquePlot;

namespace {

/// A 0.01 s run sampled every 0.25 ms.
constexpr int kSamples = 41;
constexpr double kDt = 0.00025;

QVector<double> times() {
  QVector<double> t(kSamples);
  for (int k = 0; k < kSamples; ++k) t[k] = k * kDt;
  return t;
}

JointSeries torques(int joints) {
  JointSeries s;
  s.t = times();
  for (int i = 0; i < joints; ++i) {
    QVector<double> v(kSamples);
    for (int k = 0; k < kSamples; ++k) v[k] = 0.0123 * std::sin(300.0 * s.t[k] + i);
    s.perJoint.push_back(v);
  }
  return s;
}

/// Fails the test when two neighbouring tick labels of `axis` overlap.
void checkTicks(QCPAxis* axis, const QString& where) {
  if (!axis->tickLabels()) return;  // an axis without labels (shared with the panel below)
  const QVector<double> ticks = axis->tickVector();
  const QVector<QString> labels = axis->tickVectorLabels();
  QCOMPARE(labels.size(), ticks.size());
  const bool horizontal = axis->orientation() == Qt::Horizontal;
  // a time axis always says where it is; a short vertical one may have room for one label only
  QVERIFY2(ticks.size() >= (horizontal ? 2 : 1), qPrintable(QString("%1: %2 ticks").arg(where).arg(ticks.size())));
  const QFontMetricsF metrics(axis->tickLabelFont());
  for (int k = 0; k + 1 < ticks.size(); ++k) {
    const double distance = std::abs(axis->coordToPixel(ticks[k + 1]) - axis->coordToPixel(ticks[k]));
    const double needed = horizontal
                              ? 0.5 * (metrics.horizontalAdvance(labels[k]) + metrics.horizontalAdvance(labels[k + 1]))
                              : metrics.height();
    QVERIFY2(distance >= needed + 2.0, qPrintable(QString("%1: '%2' and '%3' are %4 px apart, need %5")
                                                      .arg(where, labels[k], labels[k + 1])
                                                      .arg(distance)
                                                      .arg(needed + 2.0)));
  }
}

}  // namespace

class TestGuiWidgetsTimePlotTicks : public QObject {
  Q_OBJECT

 private slots:
  void torquePlotOfAShortRun() {
    for (const QSize size : {QSize(300, 160), QSize(420, 110), QSize(900, 90)}) {
      TorquePlot plot;
      plot.resize(size);
      plot.show();
      QVERIFY(QTest::qWaitForWindowExposed(&plot));
      plot.setTorques(torques(3), torques(3));
      plot.plot()->replot();  // the tickers measure the rect the first replot laid out
      plot.plot()->replot();
      const QString where = QString("torque %1×%2").arg(size.width()).arg(size.height());
      checkTicks(plot.plot()->xAxis, where + " t");
      checkTicks(plot.plot()->yAxis, where + " τ");
    }
  }

  void errorPlotOfAShortRun() {
    ErrorSeries run;
    run.controller = ControllerType::Feedforward;
    run.t = times();
    for (double t : run.t) {
      run.postureError << 1e-3 * t;
      run.tipError << 2e-4 * t;
    }
    for (const QSize size : {QSize(300, 220), QSize(900, 160)}) {
      ErrorPlot plot;
      plot.resize(size);
      plot.show();
      QVERIFY(QTest::qWaitForWindowExposed(&plot));
      plot.setRuns({run});
      plot.plot()->replot();
      plot.plot()->replot();
      for (QCPAxisRect* rect : plot.plot()->axisRects()) {
        const QString where = QString("error %1×%2").arg(size.width()).arg(size.height());
        checkTicks(rect->axis(QCPAxis::atBottom), where + " t");
        checkTicks(rect->axis(QCPAxis::atLeft), where + " error");
      }
    }
  }

  void heatMapJointAxisOfAShortPlot() {
    auto run = std::make_shared<SimulationRun>();
    run->controller = ControllerType::ComputedTorque;
    run->trace = Trace(1000, kSamples);
    for (int k = 0; k < kSamples; ++k) run->trace.appendRow()[kColT] = k * kDt;
    TorquePlot plot;
    plot.resize(600, 120);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.setFigure(widgets::buildTorqueFigure(run));
    QVERIFY(plot.showsHeatMap());
    plot.plot()->replot();
    plot.plot()->replot();
    checkTicks(plot.plot()->xAxis, "heat map t");
    checkTicks(plot.plot()->yAxis, "heat map joint");
  }
};

QTEST_MAIN(TestGuiWidgetsTimePlotTicks)
#include "test_gui_widgets_time_plot_ticks.moc"
