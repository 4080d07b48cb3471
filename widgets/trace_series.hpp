// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Turns a simulation trace (engine/sim/trace.hpp) into what the views and plots take: per-joint
/// series, error series, tip trails, and the arm's joint positions at one playback time.

#include <QPointF>
#include <QVector>

#include <Eigen/Core>

#include "posturelab/sim/simulation.hpp"
#include "posturelab/sim/trace.hpp"
#include "widgets/plot_series.hpp"

namespace posturelab::widgets {

/// One per-joint column group over time (e.g. JointGroup::Tau: the applied torques [N·m]).
JointSeries jointSeries(const Trace& trace, JointGroup group);
/// Posture and tip errors of one run, labelled with its controller.
ErrorSeries errorSeries(const SimulationRun& run);
/// The desired (tip_x_des, tip_y_des) or actual (tip_x, tip_y) tip over time, world frame [m].
QVector<QPointF> tipTrail(const Trace& trace, bool desired);
/// The row shown at playback time t [s] for control step dt [s]: round(t/dt), clamped to the rows.
int rowAt(const Trace& trace, double t, double dt);
/// Joint positions (n+1 points, base first) of row `row` from the actual (JointGroup::Q) or the
/// desired (JointGroup::QDes) joint angles; link lengths [m], base [m] in the world.
QVector<QPointF> armJoints(const Trace& trace, int row, JointGroup group,
                           const Eigen::VectorXd& linkLengths, const Eigen::Vector2d& base);
/// Joint positions of a posture λ (q = Jλ·λ) for an arm of `linkLengths` at `base` [m].
QVector<QPointF> postureJoints(const Posture& lambda, const Eigen::VectorXd& linkLengths,
                               const Eigen::Vector2d& base);
/// The points of an Eigen 2×(n+1) joint matrix as a QVector.
QVector<QPointF> toPoints(const Eigen::Matrix2Xd& joints);

}  // namespace posturelab::widgets
