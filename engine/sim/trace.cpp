// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/trace.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace posturelab {

Trace::Trace(int links, int capacity, bool saturationColumn)
    : links_(links),
      columns_(kTraceFixedColumns + kJointGroups * links + kTraceContactColumns + (saturationColumn ? 1 : 0)),
      capacity_(capacity),
      saturation_(saturationColumn),
      data_(std::make_shared<Values>(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(columns_), 0.0)) {}

void Trace::unshare() {
  if (!data_)
    data_ = std::make_shared<Values>();
  else if (data_.use_count() > 1)
    data_ = std::make_shared<Values>(*data_);
}

double* Trace::mutableRow(int k) {
  assert(k >= 0 && k < rows_);
  unshare();
  return data_->data() + index(k, 0);
}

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
  if (saturation_) names.emplace_back("saturated");
  return names;
}

std::vector<double> Trace::columnValues(int column) const {
  std::vector<double> values(static_cast<std::size_t>(rows_));
  for (int k = 0; k < rows_; ++k) values[static_cast<std::size_t>(k)] = value(k, column);
  return values;
}

double* Trace::appendRow() {
  assert(rows_ < capacity_);
  unshare();
  double* row = data_->data() + index(rows_, 0);
  std::fill(row, row + columns_, 0.0);
  ++rows_;
  return row;
}

double* Trace::appendRowUnset() {
  assert(rows_ < capacity_);
  unshare();
  double* row = data_->data() + index(rows_, 0);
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
  TraceSummaryAccumulator accumulator;
  for (int k = 0; k < trace.rows(); ++k) accumulator.add(trace, k);
  return accumulator.summary();
}

void TraceSummaryAccumulator::add(const Trace& trace, int k) {
  const double* row = trace.row(k);
  const double posture = row[kColPostureError];
  const double tip = row[kColTipError];
  summary_.maxPostureError = std::max(summary_.maxPostureError, posture);
  summary_.maxTipError = std::max(summary_.maxTipError, tip);
  postureSquares_ += posture * posture;
  tipSquares_ += tip * tip;
  const int firstTau = trace.column(JointGroup::Tau, 0);
  for (int i = 0; i < trace.links(); ++i)
    summary_.maxAbsTorque = std::max(summary_.maxAbsTorque, std::abs(row[firstTau + i]));
  summary_.maxContactForce = std::max(summary_.maxContactForce, row[trace.contactForceColumn()]);
  contactRows_ += row[trace.collisionColumn()] > 0.5;
  if (rows_ == 0) firstTime_ = row[kColT];
  if (rows_ == 1) secondTime_ = row[kColT];
  ++rows_;
}

TraceSummary TraceSummaryAccumulator::summary() const {
  if (rows_ == 0) return TraceSummary{};
  TraceSummary summary = summary_;
  const double dt = rows_ > 1 ? secondTime_ - firstTime_ : 0.0;
  summary.contactTime = dt * contactRows_;
  summary.rmsPostureError = std::sqrt(postureSquares_ / rows_);
  summary.rmsTipError = std::sqrt(tipSquares_ / rows_);
  return summary;
}

}  // namespace posturelab
