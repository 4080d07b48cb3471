// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/trace.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace posturelab {

Trace::Trace(int links, int capacity)
    : links_(links),
      columns_(kTraceFixedColumns + kJointGroups * links + kTraceContactColumns),
      capacity_(capacity),
      data_(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(columns_), 0.0) {}

std::vector<std::string> Trace::header() const {
  std::vector<std::string> names = {"t",          "z",        "zdot",   "zddot",
                                    "a1_des",     "a2_des",   "alpha0_des", "a1",
                                    "a2",         "alpha0",   "posture_error", "tip_x_des",
                                    "tip_y_des",  "tip_x",    "tip_y",  "tip_error"};
  const char* groups[kJointGroups] = {"q_des_", "qdot_des_", "qddot_des_", "q_",
                                      "qdot_",  "tau_ff_",   "tau_"};
  for (const char* group : groups)
    for (int i = 1; i <= links_; ++i) names.push_back(group + std::to_string(i));
  names.emplace_back("collision");
  names.emplace_back("contact_force");
  names.emplace_back("contact_links");
  return names;
}

std::vector<double> Trace::columnValues(int column) const {
  std::vector<double> values(static_cast<std::size_t>(rows_));
  for (int k = 0; k < rows_; ++k) values[static_cast<std::size_t>(k)] = value(k, column);
  return values;
}

double* Trace::appendRow() {
  assert(rows_ < capacity_);
  double* row = data_.data() + index(rows_, 0);
  std::fill(row, row + columns_, 0.0);
  ++rows_;
  return row;
}

double* Trace::appendRowUnset() {
  assert(rows_ < capacity_);
  double* row = data_.data() + index(rows_, 0);
  ++rows_;
  return row;
}

std::string_view toString(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::Collision: return "collision";
    case RunStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

TraceSummary summarize(const Trace& trace) {
  TraceSummary summary;
  if (trace.rows() == 0) return summary;
  double postureSquares = 0.0;
  double tipSquares = 0.0;
  const int firstTau = trace.column(JointGroup::Tau, 0);
  int contactRows = 0;
  for (int k = 0; k < trace.rows(); ++k) {
    const double* row = trace.row(k);
    const double posture = row[kColPostureError];
    const double tip = row[kColTipError];
    summary.maxPostureError = std::max(summary.maxPostureError, posture);
    summary.maxTipError = std::max(summary.maxTipError, tip);
    postureSquares += posture * posture;
    tipSquares += tip * tip;
    for (int i = 0; i < trace.links(); ++i)
      summary.maxAbsTorque = std::max(summary.maxAbsTorque, std::abs(row[firstTau + i]));
    summary.maxContactForce = std::max(summary.maxContactForce, row[trace.contactForceColumn()]);
    contactRows += row[trace.collisionColumn()] > 0.5;
  }
  const double dt = trace.rows() > 1 ? trace.value(1, kColT) - trace.value(0, kColT) : 0.0;
  summary.contactTime = dt * contactRows;
  summary.rmsPostureError = std::sqrt(postureSquares / trace.rows());
  summary.rmsTipError = std::sqrt(tipSquares / trace.rows());
  return summary;
}

}  // namespace posturelab
