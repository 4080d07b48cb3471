#include "widgets/torque_plot.hpp"

#include <QComboBox>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace posturelab::widgets {

struct TorquePlot::Impl {};

TorquePlot::TorquePlot(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  selector_ = new QComboBox(this);
  plot_ = new QCustomPlot(this);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(selector_);
  layout->addWidget(plot_);
}

TorquePlot::~TorquePlot() = default;

void TorquePlot::setTorques(const JointSeries&, const JointSeries&) {}
void TorquePlot::clear() {}
void TorquePlot::setPlaybackTime(double) {}
void TorquePlot::setSelectedJoint(int) {}
int TorquePlot::selectedJoint() const { return -1; }
int TorquePlot::jointCount() const { return 0; }
int TorquePlot::shownSampleCount() const { return 0; }
void TorquePlot::resetView() {}

}  // namespace posturelab::widgets
