// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/curve_pen.hpp"
#include "widgets/phase_plane_plot.hpp"

#include <algorithm>
#include <cmath>

#include <QFontMetrics>
#include <QLabel>
#include <QResizeEvent>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include "widgets/live_plot.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::widgets {
namespace {

/// The top of the axes over the highest point of the controllable set.
constexpr double kHeadroom = 1.3;

}  // namespace

PhasePlanePlot::PhasePlanePlot(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QCustomPlot;
  plot_->setObjectName("phasePlanePlot");
  plot_->setMinimumSize(260, 200);
  plot_->setAccessibleName(tr("Phase plane"));
  plot_->setAccessibleDescription(tr("The time-optimal time scaling ż(z) under the boundary of what the motors allow."));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  layout->addWidget(plot_, 1);
  note_ = new QLabel;
  note_->setObjectName("phasePlaneNote");
  note_->setWordWrap(true);
  layout->addWidget(note_);
  for (const QString& name : {boundaryName(), controllableName(), profileName()}) plot_->addGraph()->setName(name);
  plot_->xAxis->setLabel(tr("z (path parameter)"));
  plot_->yAxis->setLabel(tr("ż [1/s]"));
  plot_->legend->setVisible(true);
  // Above the axes, in a row of its own: inside them it hid the curves under it.
  auto* above = new QCPLayoutGrid;  // gives the legend room from the widget's edges
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(0, 0, above);
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  above->setMargins(QMargins(8, 6, 8, 0));
  above->addElement(0, 0, plot_->legend);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setMargins(QMargins(6, 2, 6, 2));
  style();
  followPalette(plot_, [this] {
    style();
    plot_->replot(QCustomPlot::rpQueuedReplot);
  });
  showExplanation(QString());
}

void PhasePlanePlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // The three entries' width in one row, icons and spacing included [px].
  const QCPLegend* legend = plot_->legend;
  const QFontMetrics metrics(legend->font());
  int oneRow = legend->margins().left() + legend->margins().right();
  for (int k = 0; k < plot_->graphCount(); ++k)
    oneRow += legend->iconSize().width() + legend->iconTextPadding() + metrics.horizontalAdvance(plot_->graph(k)->name()) +
              16 + legend->columnSpacing();  // 16: an entry's own margins (8 each side)
  const int wrap = oneRow + 40 <= width() ? 3 : 2;
  if (wrap != plot_->legend->wrap()) {
    plot_->legend->setWrap(wrap);
    plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    plot_->replot(QCustomPlot::rpQueuedReplot);
  }
}

QString PhasePlanePlot::profileName() { return tr("time-optimal ż(z)"); }
QString PhasePlanePlot::boundaryName() { return tr("maximum-velocity curve"); }
QString PhasePlanePlot::controllableName() { return tr("controllable bound"); }

void PhasePlanePlot::style() {
  stylePlotColours(plot_);
  const ViewPalette palette = viewPalette();
  plot_->graph(0)->setPen(curvePen(palette.contact));
  plot_->graph(1)->setPen(curvePen(palette.neutral, Qt::DashLine));
  plot_->graph(2)->setPen(curvePen(palette.arm));
  plot_->legend->setBrush(palette.legendFill);
}

void PhasePlanePlot::setPhasePlane(const PhasePlane& plane, double duration) {
  const auto size = static_cast<qsizetype>(plane.z.size());
  const QVector<double> z(plane.z.begin(), plane.z.end());
  double top = 0.0;
  for (double v : plane.controllable) top = std::max(top, v);
  for (double v : plane.profile) top = std::max(top, v);
  top = top > 0.0 ? kHeadroom * top : 1.0;
  // ż of the maximum-velocity curve where nothing bounds it (+∞) or far above: just over the
  // top of the axes, so the curve leaves the figure there instead of squashing the rest.
  QVector<double> boundary(size);
  for (qsizetype k = 0; k < size; ++k)
    boundary[k] = std::min(plane.maximumVelocity[static_cast<std::size_t>(k)], 2.0 * top);
  plot_->graph(0)->setData(z, boundary, true);
  plot_->graph(1)->setData(z, QVector<double>(plane.controllable.begin(), plane.controllable.end()), true);
  plot_->graph(2)->setData(z, QVector<double>(plane.profile.begin(), plane.profile.end()), true);
  for (int k = 0; k < 3; ++k) plot_->graph(k)->addToLegend();
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
  plot_->legend->setVisible(true);
  plot_->xAxis->setRange(0.0, 1.0);
  plot_->yAxis->setRange(0.0, top);
  hasCurves_ = size >= 2;
  double peak = 0.0;
  for (double v : plane.profile) peak = std::max(peak, v);
  note_->setText(tr("T = %1 s on %2 grid intervals; peak ż = %3 1/s. The profile rides the boundary where a "
                    "limit binds.")
                     .arg(duration, 0, 'f', 3)
                     .arg(size - 1)
                     .arg(peak, 0, 'g', 4));
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PhasePlanePlot::showExplanation(const QString& explanation) {
  for (int k = 0; k < plot_->graphCount(); ++k) {
    plot_->graph(k)->data()->clear();
    plot_->graph(k)->removeFromLegend();
  }
  plot_->legend->setVisible(false);
  hasCurves_ = false;
  note_->setText(explanation);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

QString PhasePlanePlot::note() const { return note_->text(); }

}  // namespace posturelab::widgets
