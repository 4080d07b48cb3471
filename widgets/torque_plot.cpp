// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/curve_pen.hpp"
#include "widgets/torque_plot.hpp"

#include <array>

#include <QComboBox>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "widgets/joint_list_model.hpp"
#include "widgets/live_plot.hpp"
#include "widgets/motor_legend_item.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

namespace {
/// With "all" joints, a legend is shown only up to this many joints.
constexpr int kMaxLegendJoints = 10;
/// Legend entries per column (more joints: a second column).
constexpr int kLegendRows = 5;
/// Relative margin above and below the data when fitting.
constexpr double kFitMargin = 0.06;
}  // namespace

/// Blue for negative, the plot's background at zero, red for positive torques.
QCPColorGradient torqueGradient(const ViewPalette& palette) {
  QCPColorGradient gradient;
  gradient.clearColorStops();
  gradient.setColorStopAt(0.0, QColor(33, 102, 172));
  gradient.setColorStopAt(0.5, palette.background);
  gradient.setColorStopAt(1.0, QColor(178, 24, 43));
  gradient.setColorInterpolation(QCPColorGradient::ciRGB);
  return gradient;
}

struct TorquePlot::Impl {
  std::vector<LiveGraph> feedforward;  ///< τ_ff of joint firstJoint + i (empty if none given)
  std::vector<LiveGraph> applied;      ///< τ of joint firstJoint + i
  int joints = 0;
  int firstJoint = 0;  ///< the joint of the first graph (a heat-map arm's selected joint)
  std::shared_ptr<const TorqueFigure> figure;  ///< null: data given by setTorques
  JointListModel* jointList = nullptr;
  QCPColorMap* heat = nullptr;
  QCPColorScale* scale = nullptr;
  int selected = -1;
  double playbackTime = 0.0;
  bool live = false;
  std::unique_ptr<TimeCursor> cursor;
  HoverReadout* hover = nullptr;
  QCPTextElement* styleNote = nullptr;  ///< "dashed: τ_ff …" under the legend
  QCPLayoutGrid* side = nullptr;        ///< [legend, note, filler]: right of or under the axes
  QCPLayoutElement* filler = nullptr;   ///< takes the side's spare height when it is on the right
  /// Holds the colour scale in the side grid: [scale] under the axes, [scale, scaleFiller] on
  /// the right, so that the bar is as narrow as its labels, not as wide as the note above it.
  QCPLayoutGrid* scaleHolder = nullptr;
  QCPLayoutElement* scaleFiller = nullptr;
  /// Holds the limit legend beside the joints' on a short plot: [motorLegend; motorFiller], so
  /// that its box is as tall as its entries, not as the joints' legend beside it.
  QCPLayoutGrid* motorHolder = nullptr;
  QCPLayoutElement* motorFiller = nullptr;
  bool legendBelow = false;
  /// The legend is on the right of a plot shorter than kLegendBelowMinHeight: one-line entries,
  /// and the limit legend beside the joints' instead of under it.
  bool compactSide = false;
  /// ±limit and ±f·limit [N·m] (0: none) and their lines (created when first needed).
  double limit = 0.0, feedforwardLimit = 0.0;
  std::array<QCPItemStraightLine*, 4> limitLines{};
  /// One translucent band per saturated stretch of the run (setSaturatedIntervals).
  std::vector<QCPItemRect*> saturatedBands;
  /// The entries for ±limit, ±f·limit and the shading: a legend of their own under the joints'
  /// (its columns as wide as its own entries), in the side grid only while it has entries.
  QCPLegend* motorLegend = nullptr;
};

namespace {
/// The pen of the limit lines: solid at ±limit, dashed at ±f·limit.
QPen limitPen(bool feedforward) { return QPen(QColor(120, 120, 120), 1.0, feedforward ? Qt::DashLine : Qt::SolidLine); }
/// The fill of the saturated stretches: the contact colour, faint.
QBrush saturatedFill(const ViewPalette& palette) {
  QColor fill = palette.contact;
  fill.setAlpha(40);
  return fill;
}
}  // namespace

TorquePlot::TorquePlot(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  selector_ = new QComboBox(this);
  selector_->setToolTip(tr("Joint whose torques are shown"));
  impl_->jointList = new JointListModel(selector_);
  impl_->jointList->setAllLabel(tr("all joints"));
  selector_->setModel(impl_->jointList);
  plot_ = new QCustomPlot(this);
  setAccessibleName(tr("Joint torques"));
  setAccessibleDescription(tr("Feedforward (dashed) and applied (solid) torque of every joint over time, up to the "
                              "playback time."));
  plot_->setAccessibleName(tr("Joint torque plot"));
  plot_->setAccessibleDescription(tr("Torque in newton metres against time in seconds; hover for values, wheel to "
                                     "zoom, double-click to fit."));
  selector_->setAccessibleName(tr("Joint shown"));
  styleTimePlot(plot_);
  styleAxisRect(plot_->axisRect());
  plot_->xAxis->setLabel(tr("t [s]"));
  plot_->yAxis->setLabel(tr("τ [N·m]"));
  plot_->legend->setVisible(true);
  plot_->legend->setBrush(viewPaletteFor(plot_->palette()).legendFill);
  plot_->legend->setBorderPen(QPen(viewPaletteFor(plot_->palette()).grid));
  // Legend and line-style note to the right of the axis rect, never over the data:
  // column 1 of the plot layout holds [legend, note, filler] from the top.
  auto* side = new QCPLayoutGrid;
  impl_->side = side;
  plot_->plotLayout()->addElement(0, 1, side);
  plot_->plotLayout()->setColumnStretchFactor(1, 0.001);
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  QFont noteFont = plot_->font();
  noteFont.setPointSizeF(noteFont.pointSizeF() - 1.0);
  impl_->styleNote = new QCPTextElement(plot_, QString(), noteFont);
  impl_->styleNote->setTextFlags(Qt::AlignLeft | Qt::AlignTop);
  impl_->filler = new QCPLayoutElement(plot_);
  impl_->motorLegend = new QCPLegend;
  side->addElement(0, 0, impl_->motorLegend);  // gives it the plot; arrangeSide places it
  impl_->motorLegend->setLayer(QStringLiteral("legend"));
  impl_->motorLegend->setFont(plot_->legend->font());
  impl_->motorLegend->setIconSize(plot_->legend->iconSize());
  impl_->motorLegend->setVisible(false);
  impl_->scaleHolder = new QCPLayoutGrid;
  side->addElement(1, 0, impl_->scaleHolder);  // gives it the plot; arrangeSide places it
  impl_->scaleFiller = new QCPLayoutElement(plot_);
  impl_->motorHolder = new QCPLayoutGrid;
  side->addElement(2, 0, impl_->motorHolder);  // gives it the plot; arrangeSide places it
  impl_->motorFiller = new QCPLayoutElement(plot_);
  // The heat map of a many-joint arm: τ coloured by joint (rows) and time (columns).
  impl_->heat = new QCPColorMap(plot_->xAxis, plot_->yAxis);
  impl_->heat->removeFromLegend();
  impl_->heat->setInterpolate(false);
  impl_->heat->setVisible(false);
  impl_->scale = new QCPColorScale(plot_);
  impl_->scale->setBarWidth(10);
  impl_->scale->setVisible(false);
  impl_->scale->axis()->setLabel(tr("τ [N·m]"));
  impl_->heat->setColorScale(impl_->scale);
  const auto applyPalette = [this] {
    const ViewPalette palette = viewPaletteFor(plot_->palette());
    impl_->styleNote->setTextColor(palette.text);
    impl_->motorLegend->setTextColor(palette.text);
    impl_->motorLegend->setBrush(palette.legendFill);
    impl_->motorLegend->setBorderPen(QPen(palette.grid, 1.0));
    impl_->heat->setGradient(torqueGradient(palette));
    QCPAxis* axis = impl_->scale->axis();
    axis->setBasePen(QPen(palette.axis));
    axis->setTickPen(QPen(palette.axis));
    axis->setSubTickPen(QPen(palette.axis));
    axis->setTickLabelColor(palette.text);
    axis->setLabelColor(palette.text);
  };
  applyPalette();
  followPalette(plot_, applyPalette);
  side->setMargins(QMargins(6, 10, 6, 0));
  arrangeSide();
  impl_->cursor = std::make_unique<TimeCursor>(plot_, plot_->axisRect());
  impl_->cursor->setVisible(false);
  impl_->hover = new HoverReadout(plot_, [](const QCPGraph* g, double t, double v) {
    return QStringLiteral("%1\nt = %2 s\nτ = %3 N·m").arg(g->property("readout").toString()).arg(t, 0, 'f', 3).arg(v, 0, 'g', 5);
  });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });

  auto* top = new QHBoxLayout;
  top->setContentsMargins(6, 4, 6, 0);
  auto* label = new QLabel(tr("Joint torques"), this);
  QFont bold = label->font();
  bold.setBold(true);
  label->setFont(bold);
  top->addWidget(label);
  top->addStretch(1);
  top->addWidget(new QLabel(tr("Show:"), this));
  top->addWidget(selector_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(top);
  layout->addWidget(plot_, 1);

  connect(selector_, &QComboBox::activated, this, [this](int index) {
    const int joint = selector_->itemData(index).toInt();
    setSelectedJoint(joint);
    emit jointSelected(joint);
  });
}

TorquePlot::~TorquePlot() = default;

void TorquePlot::setTorques(const JointSeries& feedforward, const JointSeries& applied) {
  impl_->figure.reset();
  const int n = static_cast<int>(std::max(feedforward.perJoint.size(), applied.perJoint.size()));
  showCurves({feedforward, applied}, 0, n);
  setSelectedJoint(impl_->selected < n ? impl_->selected : -1);
  resetView();
}

void TorquePlot::setFigure(std::shared_ptr<const TorqueFigure> figure) {
  if (!figure || figure->joints <= kMaxCurveJoints) {
    const int n = figure ? figure->joints : 0;
    impl_->figure = std::move(figure);
    showCurves(impl_->figure ? impl_->figure->all : JointTorques{}, 0, n);
    setSelectedJoint(impl_->selected < n ? impl_->selected : -1);
    resetView();
    return;
  }
  impl_->figure = std::move(figure);
  const int n = impl_->figure->joints;
  showHeatMap(impl_->figure->heat);
  // The joint on display is of the previous run: setSelectedJoint reads the new one.
  showCurves({}, 0, n);
  setSelectedJoint(impl_->selected < n ? impl_->selected : -1);
}

void TorquePlot::showCurves(const JointTorques& torques, int firstJoint, int joints) {
  const JointSeries& feedforward = torques.feedforward;
  const JointSeries& applied = torques.applied;
  plot_->clearGraphs();
  impl_->feedforward.clear();
  impl_->applied.clear();
  impl_->hover->hide();
  impl_->joints = joints;
  impl_->firstJoint = firstJoint;
  const int curves = static_cast<int>(std::max(feedforward.perJoint.size(), applied.perJoint.size()));
  for (int i = 0; i < curves; ++i) {
    const int joint = firstJoint + i;
    const QColor colour = jointColor(joint);
    if (i < feedforward.perJoint.size()) {
      QCPGraph* g = plot_->addGraph();
      g->setPen(curvePen(colour, Qt::DashLine));
      g->setName(tr("τ_ff joint %1").arg(joint + 1));
      g->setProperty("readout", tr("joint %1, τ_ff").arg(joint + 1));
      impl_->feedforward.emplace_back(g);
      impl_->feedforward.back().setData(feedforward.t, feedforward.perJoint[i]);
    }
    if (i < applied.perJoint.size()) {
      QCPGraph* g = plot_->addGraph();
      g->setPen(curvePen(colour));
      g->setName(tr("τ joint %1").arg(joint + 1));
      g->setProperty("readout", tr("joint %1, τ").arg(joint + 1));
      impl_->applied.emplace_back(g);
      impl_->applied.back().setData(applied.t, applied.perJoint[i]);
    }
  }
  impl_->jointList->setJointCount(joints);
  if (impl_->live) setPlaybackTime(impl_->playbackTime);
}

void TorquePlot::showHeatMap(const TorqueHeatMap& map) {
  const int n = impl_->figure ? impl_->figure->joints : 0;
  if (map.rows == 0 || map.columns == 0 || n == 0) {
    impl_->heat->data()->clear();
    return;
  }
  // Bin r spans joint numbers [0.5 + r·n/rows, 0.5 + (r+1)·n/rows]: its centre is
  // 0.5 + (r + ½)·n/rows (1, 2, … n when every joint has its own row).
  const double perRow = static_cast<double>(n) / map.rows;
  auto* data = new QCPColorMapData(map.columns, map.rows, QCPRange(map.t0, map.t1),
                                   QCPRange(0.5 + 0.5 * perRow, 0.5 + (map.rows - 0.5) * perRow));
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.columns; ++c)
      data->setCell(c, r, map.cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(map.columns) +
                                    static_cast<std::size_t>(c)]);
  impl_->heat->setData(data, false);
  const double peak = map.peak > 0.0 ? map.peak : 1.0;
  impl_->heat->setDataRange(QCPRange(-peak, peak));
}

bool TorquePlot::showsHeatMap() const {
  return impl_->figure && impl_->figure->joints > kMaxCurveJoints && impl_->selected < 0;
}

void TorquePlot::updateHeatMapVisibility() {
  const bool heat = showsHeatMap();
  impl_->jointList->setAllLabel(impl_->joints > kMaxCurveJoints ? tr("all joints (heat map)") : tr("all joints"));
  if (heat == impl_->heat->visible() && heat == impl_->scale->visible()) return;
  impl_->heat->setVisible(heat);
  impl_->scale->setVisible(heat);
  plot_->yAxis->setLabel(heat ? tr("joint") : tr("τ [N·m]"));
  arrangeSide();
}

void TorquePlot::arrangeSide() {
  QCPLayoutGrid* side = impl_->side;
  for (QCPLayoutElement* element : {static_cast<QCPLayoutElement*>(plot_->legend),
                                    static_cast<QCPLayoutElement*>(impl_->motorLegend),
                                    static_cast<QCPLayoutElement*>(impl_->styleNote),
                                    static_cast<QCPLayoutElement*>(impl_->scaleHolder),
                                    static_cast<QCPLayoutElement*>(impl_->motorHolder), impl_->filler})
    if (element->layout() == side) side->take(element);
  QCPLayoutGrid* motorHolder = impl_->motorHolder;
  for (QCPLayoutElement* element : {static_cast<QCPLayoutElement*>(impl_->motorLegend), impl_->motorFiller})
    if (element->layout() == motorHolder) motorHolder->take(element);
  motorHolder->simplify();
  side->simplify();
  const bool heat = impl_->scale->visible();
  QList<double> stretch;
  int row = 0;
  // An empty legend would cap the side's width at its own few pixels (a grid column is no
  // wider than its narrowest maximum): only a legend with entries takes part.
  if (plot_->legend->itemCount() > 0) {
    side->addElement(row++, 0, plot_->legend);
    stretch << 0.001;
  }
  if (impl_->motorLegend->itemCount() > 0) {
    if (impl_->compactSide && row > 0) {
      // beside the joints' legend: the side's height is the taller of the two, not their sum
      motorHolder->addElement(0, 0, impl_->motorLegend);
      motorHolder->addElement(1, 0, impl_->motorFiller);
      motorHolder->setRowStretchFactors({0.001, 1.0});
      side->addElement(0, 1, motorHolder);
    } else {
      side->addElement(row++, 0, impl_->motorLegend);
      stretch << 0.001;
    }
  }
  side->addElement(row++, 0, impl_->styleNote);
  stretch << 0.001;
  if (heat) {
    impl_->scale->setType(impl_->legendBelow ? QCPAxis::atBottom : QCPAxis::atRight);
    QCPLayoutGrid* holder = impl_->scaleHolder;
    for (QCPLayoutElement* element : {static_cast<QCPLayoutElement*>(impl_->scale), impl_->scaleFiller})
      if (element->layout() == holder) holder->take(element);
    holder->simplify();
    holder->addElement(0, 0, impl_->scale);
    if (!impl_->legendBelow) {
      holder->addElement(0, 1, impl_->scaleFiller);
      holder->setColumnStretchFactors({0.001, 1.0});
    }
    side->addElement(row++, 0, holder);
    // on the right the scale takes the height the filler would
    stretch << (impl_->legendBelow ? 0.001 : 1.0);
  }
  if (!impl_->legendBelow && !heat) {
    side->addElement(row++, 0, impl_->filler);
    stretch << 1.0;
  }
  side->simplify();
  side->setRowStretchFactors(stretch);
}

void TorquePlot::clear() { setTorques({}, {}); }

void TorquePlot::setPlaybackTime(double t) {
  impl_->live = true;
  impl_->playbackTime = t;
  for (LiveGraph& g : impl_->feedforward) g.showUpTo(t);
  for (LiveGraph& g : impl_->applied) g.showUpTo(t);
  impl_->cursor->setTime(t);
  impl_->cursor->setVisible(impl_->joints > 0);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TorquePlot::setSelectedJoint(int joint) {
  impl_->selected = (joint >= 0 && joint < impl_->joints) ? joint : -1;
  const bool all = impl_->selected < 0;
  if (impl_->figure && impl_->figure->joints > kMaxCurveJoints) {
    // One joint's curves at a time, read from the run: O(trace rows), whatever n.
    const bool shown = !all && impl_->firstJoint == impl_->selected && !impl_->applied.empty();
    if (all && !impl_->applied.empty()) showCurves({}, 0, impl_->joints);
    if (!all && !shown) showCurves(jointTorques(*impl_->figure, impl_->selected), impl_->selected, impl_->joints);
  }
  updateHeatMapVisibility();
  // The grid's wrap and fill order decide where each entry added below goes: set them first,
  // so the legend looks the same however often the joint was chosen before. On the right:
  // columns of kLegendRows; underneath: rows of kLegendRows entries.
  const QCPLayoutGrid::FillOrder order =
      impl_->legendBelow ? QCPLayoutGrid::foColumnsFirst : QCPLayoutGrid::foRowsFirst;
  plot_->legend->setFillOrder(order, false);
  plot_->legend->setWrap(legendWrap());
  auto apply = [&](std::vector<LiveGraph>& graphs, bool feedforward) {
    for (int i = 0; i < static_cast<int>(graphs.size()); ++i) {
      QCPGraph* g = graphs[static_cast<std::size_t>(i)].graph();
      const int shownJoint = impl_->firstJoint + i;
      const bool visible = all || shownJoint == impl_->selected;
      g->setVisible(visible);
      g->removeFromLegend();
      if (!visible) continue;
      if (all) {
        // one legend row per joint (the solid τ), the note explains the dashes
        if (!feedforward && impl_->joints <= kMaxLegendJoints) {
          g->addToLegend();
          // under the axes the entries are short: the note says they are joint numbers
          g->setName(impl_->legendBelow ? QString::number(shownJoint + 1) : tr("joint %1").arg(shownJoint + 1));
        }
      } else {
        g->addToLegend();
        g->setName(feedforward ? tr("τ_ff (nominal)") : tr("τ (applied)"));
      }
    }
  };
  apply(impl_->feedforward, true);
  apply(impl_->applied, false);
  showMotorLegend();
  plot_->legend->setVisible(plot_->legend->itemCount() > 0);
  if ((plot_->legend->layout() == impl_->side) != plot_->legend->visible()) arrangeSide();
  const bool explainDashes = all && impl_->joints > 0 && !impl_->feedforward.empty();
  impl_->styleNote->setText(showsHeatMap() ? tr("applied τ of joints 1–%1 over time\n(pick a joint for its curves)")
                                                 .arg(impl_->joints)
                            : explainDashes && impl_->legendBelow
                                ? tr("colours: joints 1–%1\ndashed: τ_ff (nominal) · solid: τ (applied)").arg(impl_->joints)
                            : explainDashes ? tr("dashed: τ_ff (nominal)\nsolid: τ (applied)")
                                          : QString());
  if (all) plot_->legend->setColumnSpacing(impl_->legendBelow ? 10 : 4);
  plot_->legend->setFillOrder(order, true);
  {
    const QSignalBlocker block(selector_);
    selector_->setCurrentIndex(impl_->selected + 1);
  }
  resetView();
}

bool TorquePlot::legendBelow() const { return impl_->legendBelow; }

int TorquePlot::legendWrap() const {
  const bool all = impl_->selected < 0;
  if (!impl_->legendBelow || !all) return impl_->joints > kLegendRows && all ? kLegendRows : 0;
  // underneath: as many entries a row as fit the width (icon, padding, "joint 10", spacing)
  const QFontMetrics metrics(plot_->legend->font());
  const int entry = plot_->legend->iconSize().width() + plot_->legend->iconTextPadding() +
                    metrics.horizontalAdvance(QString::number(std::max(1, impl_->joints))) + 24;
  return std::max(1, (width() - 24) / std::max(1, entry));
}

void TorquePlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  placeLegend();
}

void TorquePlot::placeLegend() {
  const bool below = width() < kLegendBelowWidth && height() >= kLegendBelowMinHeight;
  const bool compact = !below && height() < kLegendBelowMinHeight;
  if (below == impl_->legendBelow && compact == impl_->compactSide) {
    if (below && plot_->legend->wrap() != legendWrap()) {
      // entries a row follow the width
      plot_->legend->setWrap(legendWrap());
      plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
      plot_->replot(QCustomPlot::rpQueuedReplot);
    }
    return;
  }
  if (below != impl_->legendBelow) {
    QCPLayoutGrid* layout = plot_->plotLayout();
    layout->take(impl_->side);
    layout->simplify();
    if (below) {
      layout->addElement(1, 0, impl_->side);
      layout->setRowStretchFactors({1.0, 0.001});
      impl_->side->setMargins(QMargins(6, 0, 6, 4));
    } else {
      layout->addElement(0, 1, impl_->side);
      layout->setColumnStretchFactors({1.0, 0.001});
      impl_->side->setMargins(QMargins(6, 10, 6, 0));
    }
  }
  impl_->legendBelow = below;
  impl_->compactSide = compact;
  // Under the axes and on a short plot's side the entries are one text line high.
  const QSize icon = below || compact ? QSize(20, 10) : QSize(32, 18);
  plot_->legend->setIconSize(icon);
  impl_->motorLegend->setIconSize(icon);
  arrangeSide();
  setSelectedJoint(impl_->selected);
}

int TorquePlot::selectedJoint() const { return impl_->selected; }
int TorquePlot::jointCount() const { return impl_->joints; }

int TorquePlot::shownSampleCount() const {
  if (!impl_->applied.empty()) return impl_->applied.front().shownCount();
  if (!impl_->feedforward.empty()) return impl_->feedforward.front().shownCount();
  return 0;
}

TorquePlot::DeliveryCost TorquePlot::deliveryCost() const {
  DeliveryCost cost;
  cost.graphs = plot_->graphCount();
  cost.legendItems = plot_->legend->itemCount();
  for (int i = 0; i < plot_->graphCount(); ++i) cost.points += plot_->graph(i)->dataCount();
  if (impl_->heat->visible())
    cost.points += static_cast<qsizetype>(impl_->heat->data()->keySize()) * impl_->heat->data()->valueSize();
  return cost;
}

void TorquePlot::resetView() {
  if (showsHeatMap()) {
    const TorqueHeatMap& map = impl_->figure->heat;
    const double halfBin = map.columns > 1 ? 0.5 * (map.t1 - map.t0) / (map.columns - 1) : 0.5;
    plot_->xAxis->setRange(map.t0 - halfBin, map.t1 + halfBin);
    plot_->yAxis->setRange(0.5, impl_->joints + 0.5);
    plot_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  bool anyKey = false, anyValue = false;
  QCPRange keys, values;
  auto include = [&](const LiveGraph& g) {
    if (!g.graph()->visible()) return;
    bool found = false;
    const QCPRange k = g.keyRange(found);
    if (found) {
      keys = anyKey ? QCPRange(std::min(keys.lower, k.lower), std::max(keys.upper, k.upper)) : k;
      anyKey = true;
    }
    const QCPRange v = g.valueRange(found, false);
    if (found) {
      values = anyValue ? QCPRange(std::min(values.lower, v.lower), std::max(values.upper, v.upper)) : v;
      anyValue = true;
    }
  };
  for (const LiveGraph& g : impl_->feedforward) include(g);
  for (const LiveGraph& g : impl_->applied) include(g);
  if (anyValue && impl_->limit > 0.0)
    values = QCPRange(std::min(values.lower, -impl_->limit), std::max(values.upper, impl_->limit));
  plot_->xAxis->setRange(anyKey && keys.size() > 0 ? keys : QCPRange(0.0, 1.0));
  if (anyValue) {
    const double pad = std::max(values.size(), 1e-9) * kFitMargin;
    plot_->yAxis->setRange(values.lower - pad, values.upper + pad);
  } else {
    plot_->yAxis->setRange(-1.0, 1.0);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TorquePlot::setTorqueLimits(double limit, double feedforwardLimit) {
  if (limit == impl_->limit && feedforwardLimit == impl_->feedforwardLimit) return;
  impl_->limit = limit;
  impl_->feedforwardLimit = feedforwardLimit;
  const double levels[4] = {limit, -limit, feedforwardLimit, -feedforwardLimit};
  for (int k = 0; k < 4; ++k) {
    QCPItemStraightLine*& line = impl_->limitLines[static_cast<std::size_t>(k)];
    if (line == nullptr) {
      line = new QCPItemStraightLine(plot_);
      line->setSelectable(false);
      line->setPen(limitPen(k >= 2));
    }
    const double level = levels[k];
    line->setVisible(level != 0.0);
    line->point1->setCoords(0.0, level);
    line->point2->setCoords(1.0, level);
  }
  showMotorLegend();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TorquePlot::setSaturatedIntervals(const std::vector<TimeInterval>& intervals) {
  for (QCPItemRect* band : impl_->saturatedBands) plot_->removeItem(band);
  impl_->saturatedBands.clear();
  const QBrush fill = saturatedFill(viewPaletteFor(plot_->palette()));
  for (const TimeInterval& interval : intervals) {
    // t across in plot coordinates, the axis rect's whole height (ratio 0 … 1) up.
    auto* band = new QCPItemRect(plot_);
    band->setSelectable(false);
    band->setLayer(QStringLiteral("background"));
    band->setPen(Qt::NoPen);
    band->setBrush(fill);
    band->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
    band->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
    band->topLeft->setCoords(interval.begin, 0.0);
    band->bottomRight->setCoords(interval.end, 1.0);
    band->setClipToAxisRect(true);
    impl_->saturatedBands.push_back(band);
  }
  showMotorLegend();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TorquePlot::showMotorLegend() {
  QCPLegend* legend = impl_->motorLegend;
  const bool wasShown = legend->itemCount() > 0;
  legend->clearItems();
  // One row under the axes, one column on the right.
  legend->setWrap(0);
  legend->setFillOrder(impl_->legendBelow ? QCPLayoutGrid::foColumnsFirst : QCPLayoutGrid::foRowsFirst, false);
  legend->setColumnSpacing(impl_->legendBelow ? 10 : 4);
  // Over the heat map the value axis is the joint: no lines there to explain.
  if (!showsHeatMap()) {
    const auto add = [&](MotorLegendMark mark, const QPen& pen, const QBrush& brush, const QString& text) {
      legend->addItem(new MotorLegendItem(legend, mark, pen, brush, text));
    };
    if (impl_->limit > 0.0) add(MotorLegendMark::Line, limitPen(false), Qt::NoBrush, tr("±limit"));
    if (impl_->feedforwardLimit > 0.0) add(MotorLegendMark::Line, limitPen(true), Qt::NoBrush, tr("±f·limit (τ_ff)"));
    if (!impl_->saturatedBands.empty())
      add(MotorLegendMark::Band, Qt::NoPen, saturatedFill(viewPaletteFor(plot_->palette())), tr("saturated"));
  }
  const bool shown = legend->itemCount() > 0;
  legend->setVisible(shown);
  if (shown != wasShown) arrangeSide();
}

QCPLegend* TorquePlot::motorLegend() const { return impl_->motorLegend; }

int TorquePlot::saturatedIntervalCount() const { return static_cast<int>(impl_->saturatedBands.size()); }

}  // namespace posturelab::widgets
