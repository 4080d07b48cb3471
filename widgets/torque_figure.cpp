// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/torque_figure.hpp"

#include <algorithm>
#include <cmath>

#include "widgets/trace_series.hpp"

namespace posturelab::widgets {

namespace {

/// Joint `joint` of `group` over time as a one-joint series.
JointSeries oneJoint(const Trace& trace, JointGroup group, int joint) {
  JointSeries series;
  const int rows = trace.rows();
  series.t.resize(rows);
  series.perJoint = QVector<QVector<double>>(1, QVector<double>(rows));
  const int column = trace.column(group, joint);
  for (int k = 0; k < rows; ++k) {
    const double* row = trace.row(k);
    series.t[k] = row[kColT];
    series.perJoint[0][k] = row[column];
  }
  return series;
}

/// Bins of `count` items in `bins` equal groups: item i is in bin ⌊i·bins/count⌋.
int binOf(long long item, long long count, int bins) {
  return static_cast<int>(item * bins / count);
}

/// Centre of time bin c: the mean of the first and last sample times it holds [s].
double binCentre(const Trace& trace, int c, int columns) {
  const long long rows = trace.rows();
  const long long first = (static_cast<long long>(c) * rows + columns - 1) / columns;
  const long long last = (static_cast<long long>(c + 1) * rows + columns - 1) / columns - 1;
  return 0.5 * (trace.value(static_cast<int>(first), kColT) + trace.value(static_cast<int>(last), kColT));
}

TorqueHeatMap heatMap(const Trace& trace) {
  TorqueHeatMap map;
  const int n = trace.links();
  const int k = trace.rows();
  if (n == 0 || k == 0) return map;
  map.rows = std::min(n, kHeatRows);
  map.columns = std::min(k, kHeatColumns);
  map.cells.assign(static_cast<std::size_t>(map.rows) * static_cast<std::size_t>(map.columns), 0.0);
  std::vector<double> magnitude(map.cells.size(), -1.0);
  for (int row = 0; row < k; ++row) {
    const double* values = trace.row(row);
    const std::size_t c = static_cast<std::size_t>(binOf(row, k, map.columns));
    for (int i = 0; i < n; ++i) {
      const double tau = values[trace.column(JointGroup::Tau, i)];
      if (!std::isfinite(tau)) continue;
      const std::size_t cell = static_cast<std::size_t>(binOf(i, n, map.rows)) * static_cast<std::size_t>(map.columns) + c;
      if (std::abs(tau) > magnitude[cell]) {
        magnitude[cell] = std::abs(tau);
        map.cells[cell] = tau;
      }
    }
  }
  for (double m : magnitude) map.peak = std::max(map.peak, m);
  map.t0 = binCentre(trace, 0, map.columns);
  map.t1 = binCentre(trace, map.columns - 1, map.columns);
  return map;
}

}  // namespace

bool appliesFeedforward(const SimulationRun& run) {
  // PD and computed torque do not apply τ_ff; drawing it would suggest they do.
  return run.controller == ControllerType::Feedforward || run.controller == ControllerType::OpenLoop;
}

std::shared_ptr<const TorqueFigure> buildTorqueFigure(std::shared_ptr<const SimulationRun> run) {
  auto figure = std::make_shared<TorqueFigure>();
  figure->joints = run->trace.links();
  if (figure->joints <= kMaxCurveJoints) {
    if (appliesFeedforward(*run)) figure->all.feedforward = jointSeries(run->trace, JointGroup::TauFf);
    figure->all.applied = jointSeries(run->trace, JointGroup::Tau);
  } else {
    figure->heat = heatMap(run->trace);
  }
  figure->run = std::move(run);
  return figure;
}

JointTorques jointTorques(const TorqueFigure& figure, int joint) {
  JointTorques torques;
  if (!figure.run || joint < 0 || joint >= figure.joints) return torques;
  const Trace& trace = figure.run->trace;
  if (appliesFeedforward(*figure.run)) torques.feedforward = oneJoint(trace, JointGroup::TauFf, joint);
  torques.applied = oneJoint(trace, JointGroup::Tau, joint);
  return torques;
}

}  // namespace posturelab::widgets
