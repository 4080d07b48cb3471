// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A long time series reduced for plotting without losing a peak: the key range [t_0, t_K−1]
/// is cut into `columns` equal spans (one per pixel column of the widest plot), and of the
/// samples in each span only the first, the smallest, the largest and the last are kept, in
/// time order (each sample at most once). Every kept sample is one of the input's, and the
/// minimum and the maximum of every span are exactly the input's, so a plot whose pixel
/// columns are no narrower than a span draws the same vertical extent in every column.

#include <QVector>

namespace posturelab::widgets {

/// Spans the plots' series are reduced to: at least the width in pixels of any plot shown.
inline constexpr int kPlotColumns = 2048;

/// Keys and values of a decimated series.
struct DecimatedSeries {
  QVector<double> t;  ///< kept keys, ascending
  QVector<double> v;  ///< kept values, same size
};

/// The series (t ascending, v of the same size) reduced to at most 4 samples per span of
/// `columns` (see @file). A series of at most 4·columns samples, one with a non-finite key or
/// value, or mismatched sizes is returned as it is.
DecimatedSeries decimateMinMax(const QVector<double>& t, const QVector<double>& v, int columns = kPlotColumns);

}  // namespace posturelab::widgets
