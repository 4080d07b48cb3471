// SPDX-License-Identifier: GPL-3.0-or-later
// The torque plot of a many-link arm (issue 27 item 1): what one delivery hands to QCustomPlot
// on the GUI thread — graphs, legend entries, data points and heat-map cells — is the same for
// 300 and for 3000 links, and picking a joint with the keyboard adds two curves of one joint,
// not 2n. The GUI-thread work of a delivery is linear in these counts (and in those of the
// delivery it replaces), so counts that do not grow with n bound the work whatever the machine;
// no clock is read. The heat map keeps every peak: a cell holds its bin's largest |τ|.
#include <QComboBox>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>
#include <memory>

#include "posturelab/sim/simulation.hpp"
#include "widgets/torque_figure.hpp"
#include "widgets/torque_plot.hpp"

using namespace posturelab;
using posturelab::widgets::TorquePlot;

namespace {

constexpr int kRows = 1601;  ///< trace rows (the paper's 8 s at 5 ms)
constexpr double kDt = 0.005;

/// τ_i(t_k) of the synthetic run: distinct for every joint and row, sign changing.
double tau(int joint, int row) { return std::sin(0.01 * row + 0.37 * joint) * (1.0 + joint % 7); }

/// A computed-torque run of `links` joints whose τ columns hold tau(i, k) (τ_ff: −τ).
std::shared_ptr<const SimulationRun> syntheticRun(int links, ControllerType controller = ControllerType::ComputedTorque) {
  auto run = std::make_shared<SimulationRun>();
  run->controller = controller;
  run->dt = kDt;
  run->trace = Trace(links, kRows);
  for (int k = 0; k < kRows; ++k) {
    double* row = run->trace.appendRow();
    row[kColT] = k * kDt;
    for (int i = 0; i < links; ++i) {
      row[run->trace.column(JointGroup::Tau, i)] = tau(i, k);
      row[run->trace.column(JointGroup::TauFf, i)] = -tau(i, k);
    }
  }
  return run;
}

QCPColorMap* heatMapOf(TorquePlot& plot) {
  for (int i = 0; i < plot.plot()->plottableCount(); ++i)
    if (auto* map = qobject_cast<QCPColorMap*>(plot.plot()->plottable(i))) return map;
  return nullptr;
}

}  // namespace

class TestGuiWidgetsTorqueHeatMap : public QObject {
  Q_OBJECT

 private slots:
  void deliveryCostDoesNotGrowWithTheLinks() {
    TorquePlot::DeliveryCost costs[2];
    TorquePlot::DeliveryCost jointCosts[2];
    const int links[2] = {300, 3000};
    for (int which = 0; which < 2; ++which) {
      TorquePlot plot;
      plot.resize(700, 300);
      plot.show();
      QVERIFY(QTest::qWaitForWindowExposed(&plot));
      plot.setFigure(widgets::buildTorqueFigure(syntheticRun(links[which])));
      QVERIFY(plot.showsHeatMap());
      QCOMPARE(plot.jointCount(), links[which]);
      QCOMPARE(plot.jointSelector()->count(), links[which] + 1);
      costs[which] = plot.deliveryCost();
      // "all joints": the heat map alone, no graph and no legend entry
      QCOMPARE(costs[which].graphs, 0);
      QCOMPARE(costs[which].legendItems, 0);
      QCOMPARE(costs[which].points, qsizetype{widgets::kHeatRows} * widgets::kHeatColumns);

      // joint 2 picked with the keyboard: its τ alone (computed torque applies no τ_ff)
      plot.jointSelector()->setFocus();
      QTest::keyClick(plot.jointSelector(), Qt::Key_Down);
      QTest::keyClick(plot.jointSelector(), Qt::Key_Down);
      QCOMPARE(plot.selectedJoint(), 1);
      QVERIFY(!plot.showsHeatMap());
      jointCosts[which] = plot.deliveryCost();
      QCOMPARE(jointCosts[which].graphs, 1);
      QCOMPARE(jointCosts[which].legendItems, 1);
      QCOMPARE(jointCosts[which].points, qsizetype{kRows});
      QCOMPARE(plot.plot()->graph(0)->data()->at(100)->value, tau(1, 100));

      // the next run keeps the joint: still one joint's curve, not the heat map
      plot.setFigure(widgets::buildTorqueFigure(syntheticRun(links[which])));
      QCOMPARE(plot.selectedJoint(), 1);
      QCOMPARE(plot.deliveryCost().graphs, 1);
    }
    QCOMPARE(costs[1].points, costs[0].points);
    QCOMPARE(jointCosts[1].points, jointCosts[0].points);
  }

  void aThousandLinksCostNoMoreGraphsThanTen() {
    // The same delivery (setFigure of a run built off the GUI thread) for 10 and 1000 links:
    // the 1000-link one hands QCustomPlot no more graphs and legend entries than the 10-link
    // one, and no more cells than the heat map's fixed kHeatRows × kHeatColumns.
    TorquePlot::DeliveryCost cost[2];
    const int links[2] = {10, 1000};
    for (int which = 0; which < 2; ++which) {
      TorquePlot plot;
      plot.resize(700, 300);
      plot.show();
      QVERIFY(QTest::qWaitForWindowExposed(&plot));
      plot.setFigure(widgets::buildTorqueFigure(syntheticRun(links[which], ControllerType::Feedforward)));
      QCOMPARE(plot.jointCount(), links[which]);
      cost[which] = plot.deliveryCost();
    }
    QCOMPARE(cost[0].graphs, 2 * links[0]);  // τ_ff and τ of each of the 10 joints
    QVERIFY(cost[0].legendItems > 0);
    QVERIFY(cost[1].graphs <= cost[0].graphs);
    QVERIFY(cost[1].legendItems <= cost[0].legendItems);
    QVERIFY(cost[1].points <= qsizetype{widgets::kHeatRows} * widgets::kHeatColumns);
  }

  void heatMapKeepsEachBinsPeak() {
    // 40 joints (one row each) over 1601 rows (1024 columns): cell (r, c) is the sample of
    // joint r in time bin c of largest |τ|, exactly.
    constexpr int kLinks = 40;
    const auto figure = widgets::buildTorqueFigure(syntheticRun(kLinks));
    const widgets::TorqueHeatMap& heat = figure->heat;
    QCOMPARE(heat.rows, kLinks);
    QCOMPARE(heat.columns, widgets::kHeatColumns);
    double peak = 0.0;
    for (int r : {0, 17, kLinks - 1})
      for (int c : {0, 511, widgets::kHeatColumns - 1}) {
        double expected = 0.0;
        for (int k = 0; k < kRows; ++k)
          if (static_cast<long long>(k) * heat.columns / kRows == c && std::abs(tau(r, k)) > std::abs(expected))
            expected = tau(r, k);
        QCOMPARE(heat.cells[static_cast<std::size_t>(r) * heat.columns + c], expected);
      }
    for (int i = 0; i < kLinks; ++i)
      for (int k = 0; k < kRows; ++k) peak = std::max(peak, std::abs(tau(i, k)));
    QCOMPARE(heat.peak, peak);

    TorquePlot plot;
    plot.resize(700, 300);
    plot.setFigure(figure);
    QCPColorMap* map = heatMapOf(plot);
    QVERIFY(map != nullptr && map->visible());
    QCOMPARE(map->data()->cell(511, 17), heat.cells[17 * static_cast<std::size_t>(heat.columns) + 511]);
    QCOMPARE(map->dataRange().upper, peak);
  }

  void fewJointsStayCurves() {
    TorquePlot plot;
    plot.resize(700, 300);
    plot.setFigure(widgets::buildTorqueFigure(syntheticRun(widgets::kMaxCurveJoints, ControllerType::Feedforward)));
    QVERIFY(!plot.showsHeatMap());
    QCOMPARE(plot.deliveryCost().graphs, 2 * widgets::kMaxCurveJoints);  // τ_ff and τ of each
    QCOMPARE(plot.plot()->graph(1)->data()->at(7)->value, tau(0, 7));
    QCOMPARE(plot.plot()->graph(0)->data()->at(7)->value, -tau(0, 7));
  }
};

QTEST_MAIN(TestGuiWidgetsTorqueHeatMap)
#include "test_gui_widgets_torque_heat_map.moc"
