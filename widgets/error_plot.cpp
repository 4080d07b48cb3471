#include "widgets/error_plot.hpp"

#include <QCheckBox>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace posturelab::widgets {

struct ErrorPlot::Impl {};

ErrorPlot::ErrorPlot(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  compareBox_ = new QCheckBox(tr("Compare controllers"), this);
  logBox_ = new QCheckBox(tr("Log scale"), this);
  plot_ = new QCustomPlot(this);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(compareBox_);
  layout->addWidget(logBox_);
  layout->addWidget(plot_);
}

ErrorPlot::~ErrorPlot() = default;

void ErrorPlot::setRuns(const QVector<ErrorSeries>&) {}
void ErrorPlot::clear() {}
void ErrorPlot::setPlaybackTime(double) {}
void ErrorPlot::setCompare(bool) {}
void ErrorPlot::setLogScale(bool) {}
bool ErrorPlot::compare() const { return false; }
bool ErrorPlot::logScale() const { return false; }
int ErrorPlot::runCount() const { return 0; }
int ErrorPlot::shownSampleCount() const { return 0; }
int ErrorPlot::visibleCurveCount() const { return 0; }
void ErrorPlot::resetView() {}

}  // namespace posturelab::widgets
