// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/trace_series.hpp"

#include <algorithm>
#include <cmath>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"

namespace posturelab::widgets {

JointSeries jointSeries(const Trace& trace, JointGroup group) {
  JointSeries series;
  const int rows = trace.rows();
  const int n = trace.links();
  series.t.resize(rows);
  series.perJoint = QVector<QVector<double>>(n, QVector<double>(rows));
  for (int k = 0; k < rows; ++k) {
    const double* row = trace.row(k);
    series.t[k] = row[kColT];
    for (int i = 0; i < n; ++i) series.perJoint[i][k] = row[trace.column(group, i)];
  }
  return series;
}

ErrorSeries errorSeries(const SimulationRun& run) {
  ErrorSeries series;
  series.controller = run.controller;
  const Trace& trace = run.trace;
  const int rows = trace.rows();
  series.t.resize(rows);
  series.postureError.resize(rows);
  series.tipError.resize(rows);
  for (int k = 0; k < rows; ++k) {
    const double* row = trace.row(k);
    series.t[k] = row[kColT];
    series.postureError[k] = row[kColPostureError];
    series.tipError[k] = row[kColTipError];
  }
  return series;
}

QVector<QPointF> tipTrail(const Trace& trace, bool desired) {
  const int xColumn = desired ? kColTipXDes : kColTipX;
  const int yColumn = desired ? kColTipYDes : kColTipY;
  QVector<QPointF> trail(trace.rows());
  for (int k = 0; k < trace.rows(); ++k) {
    const double* row = trace.row(k);
    trail[k] = QPointF(row[xColumn], row[yColumn]);
  }
  return trail;
}

int rowAt(const Trace& trace, double t, double dt) {
  if (trace.rows() == 0 || !(dt > 0.0) || !std::isfinite(t)) return 0;
  const double k = std::round(t / dt);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(trace.rows() - 1)));
}

QVector<QPointF> toPoints(const Eigen::Matrix2Xd& joints) {
  QVector<QPointF> points(static_cast<qsizetype>(joints.cols()));
  for (Eigen::Index j = 0; j < joints.cols(); ++j) points[j] = QPointF(joints(0, j), joints(1, j));
  return points;
}

QVector<QPointF> armJoints(const Trace& trace, int row, JointGroup group,
                           const Eigen::VectorXd& linkLengths, const Eigen::Vector2d& base) {
  const int n = trace.links();
  if (row < 0 || row >= trace.rows() || n != linkLengths.size()) return {};
  Eigen::VectorXd q(n);
  const double* values = trace.row(row);
  for (int i = 0; i < n; ++i) q[i] = values[trace.column(group, i)];
  Eigen::Matrix2Xd joints;
  jointPositions(linkLengths, q, base, joints);
  return toPoints(joints);
}

QVector<QPointF> postureJoints(const Posture& lambda, const Eigen::VectorXd& linkLengths,
                               const Eigen::Vector2d& base) {
  const PostureJacobian map(linkLengths);
  Eigen::Matrix2Xd joints;
  jointPositions(linkLengths, map.jointAngles(lambda), base, joints);
  return toPoints(joints);
}

}  // namespace posturelab::widgets
