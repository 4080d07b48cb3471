// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The pen of a data curve (torques, errors, posture paths, phase-plane curves): one device
/// pixel wide, cosmetic.
///
/// Why not wider: Qt's raster engine draws a cosmetic pen of width ≤ 1 with its line
/// rasterizer, while any other width strokes the polyline into an outline polygon and fills it.
/// Measured: the torque dock's replot of the paper run (20 curves of 1601 samples, 900×300)
/// takes 2.7 ms with 1-px pens and 23.9 ms with the 1.2-px pens it had (posturelab-bench
/// --benchmark_filter=TorquePlotReplot); 20 synthetic zig-zag curves of the same length (what a
/// min/max-decimated series looks like) took 5 ms against 240–340 ms in a scratch program at
/// 1621×179, and the monkey (seed 1) saw one replot hold the GUI thread for 1.2–2 s. Emphasis is
/// by colour and dash, never by width.

#include <QColor>
#include <QPen>

namespace posturelab::widgets {

/// A 1-device-pixel cosmetic pen for a curve of many samples.
inline QPen curvePen(const QColor& colour, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(colour, 1.0, style);
  pen.setCosmetic(true);
  return pen;
}

/// True when `pen` is drawn by Qt's fast line path (what curvePen gives).
inline bool isFastCurvePen(const QPen& pen) { return pen.isCosmetic() && pen.widthF() <= 1.0; }

}  // namespace posturelab::widgets
