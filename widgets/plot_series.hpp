// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Plain data the plots take: sampled series over one time axis. The app fills them from a
/// simulation trace once per run; the plots keep them and show them up to the playback time.

#include <QString>
#include <QVector>

#include <optional>

#include "posturelab/model/simulation_settings.hpp"

namespace posturelab::widgets {

/// One quantity per joint over time, e.g. the torques of every joint of one run.
struct JointSeries {
  QVector<double> t;                  ///< sample times [s], ascending, size K
  QVector<QVector<double>> perJoint;  ///< perJoint[i][k]: joint i+1 at t[k]; n vectors of size K
};

/// The tracking errors of one run (one controller) over time.
struct ErrorSeries {
  /// The controller (picks the colour); none: a neutral colour.
  std::optional<ControllerType> controller;
  QString label;                 ///< legend text; empty: the controller's displayName
  QVector<double> t;             ///< sample times [s], ascending, size K
  QVector<double> postureError;  ///< ‖η(z_d) − Jλ⁺·q‖ [rad], size K
  QVector<double> tipError;      ///< ‖tip_d − tip‖ [m], size K (may be empty: no tip panel data)
};

}  // namespace posturelab::widgets
