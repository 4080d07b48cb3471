// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Plain data the plots take: sampled series over one time axis. The app fills them from a
/// simulation trace once per run; the plots keep them and show them up to the playback time.

#include <QString>
#include <QVector>

namespace posturelab::widgets {

/// One quantity per joint over time, e.g. the torques of every joint of one run.
struct JointSeries {
  QVector<double> t;                  ///< sample times [s], ascending, size K
  QVector<QVector<double>> perJoint;  ///< perJoint[i][k]: joint i+1 at t[k]; n vectors of size K
};

/// The tracking errors of one run (one controller) over time.
struct ErrorSeries {
  /// The controller's scene-file name: "feedforward", "pd", "open-loop", "computed-torque"
  /// (picks the colour); any other name is drawn in a neutral colour.
  QString controller;
  QString label;                 ///< legend text; empty: derived from `controller`
  QVector<double> t;             ///< sample times [s], ascending, size K
  QVector<double> postureError;  ///< ‖η(z_d) − Jλ⁺·q‖ [rad], size K
  QVector<double> tipError;      ///< ‖tip_d − tip‖ [m], size K (may be empty: no tip panel data)
};

}  // namespace posturelab::widgets
