// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/background_work_bar.hpp"

#include <algorithm>

#include <QAction>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include "app/gui/runners/obstacle_map_runner.hpp"
#include "app/gui/runners/simulation_runner.hpp"

namespace posturelab::gui {

BackgroundWorkBar::BackgroundWorkBar(QStatusBar* bar, QWidget* window, SimulationRunner* simulation,
                                     ObstacleMapRunner* map, QObject* parent)
    : QObject(parent), simulation_(simulation), map_(map) {
  // Not a shortcut (a shortcut would take Esc from the tools first); the menu shows the key
  // after the tab, and eventFilter handles it.
  cancelAction_ = new QAction(tr("Ca&ncel background work") + QStringLiteral("\t") + tr("Esc"), this);
  cancelAction_->setObjectName("cancelBackgroundWorkAction");
  cancelAction_->setToolTip(tr("Stop the simulation or obstacle map in progress (Esc)"));
  cancelAction_->setEnabled(false);
  window->installEventFilter(this);
  connect(cancelAction_, &QAction::triggered, this, &BackgroundWorkBar::cancelAll);

  simulationGroup_ = addGroup(bar, "simulation", tr("Simulating"));
  mapGroup_ = addGroup(bar, "obstacleMap", tr("Obstacle map"));
  connect(simulationGroup_.cancel, &QToolButton::clicked, simulation_, &SimulationRunner::cancel);
  connect(mapGroup_.cancel, &QToolButton::clicked, map_, &ObstacleMapRunner::cancel);

  connect(simulation_, &SimulationRunner::progress, this,
          [this](int done, int total) { showProgress(simulationGroup_, done, total); });
  connect(simulation_, &SimulationRunner::busyChanged, this, [this](bool busy) {
    if (!busy) hide(simulationGroup_);
  });
  connect(simulation_, &SimulationRunner::cancelled, this, [this](double time) {
    hide(simulationGroup_);
    emit message(tr("Simulation cancelled at t = %1 s").arg(time, 0, 'f', 3));
  });
  connect(map_, &ObstacleMapRunner::progress, this, [this](int done, int total) {
    // The rows of the grid in work: the coarse grid first, then the full one.
    mapGroup_.label->setText(tr("Obstacle map %1 × %1").arg(total));
    showProgress(mapGroup_, done, total);
  });
  connect(map_, &ObstacleMapRunner::busyChanged, this, [this](bool busy) {
    if (!busy) hide(mapGroup_);
  });
  connect(map_, &ObstacleMapRunner::cancelled, this, [this] {
    hide(mapGroup_);
    emit message(tr("Obstacle map cancelled: the map on display is of an earlier scene"));
  });
}

BackgroundWorkBar::Group BackgroundWorkBar::addGroup(QStatusBar* bar, const QString& name, const QString& label) {
  Group group;
  group.box = new QWidget(bar);
  group.box->setObjectName(name + "ProgressGroup");
  auto* layout = new QHBoxLayout(group.box);
  layout->setContentsMargins(6, 0, 0, 0);
  layout->setSpacing(4);
  group.label = new QLabel(label, group.box);
  group.label->setObjectName(name + "ProgressLabel");
  group.bar = new QProgressBar(group.box);
  group.bar->setObjectName(name + "Progress");
  group.bar->setMaximumWidth(120);
  group.bar->setMaximumHeight(14);
  group.bar->setTextVisible(false);
  group.bar->setAccessibleName(label);
  group.cancel = new QToolButton(group.box);
  group.cancel->setObjectName(name + "CancelButton");
  group.cancel->setText(tr("Cancel"));
  group.cancel->setToolTip(tr("Stop this work; the result on display stays (Esc)"));
  group.cancel->setAccessibleName(tr("Cancel %1").arg(label.toLower()));
  group.cancel->setAutoRaise(true);
  layout->addWidget(group.label);
  layout->addWidget(group.bar);
  layout->addWidget(group.cancel);
  group.box->setVisible(false);
  bar->addPermanentWidget(group.box);
  return group;
}

void BackgroundWorkBar::showProgress(Group& group, int done, int total) {
  group.bar->setRange(0, std::max(total, 1));
  group.bar->setValue(done);
  // Only long work reports progress at all; the last report (done = total) needs no Cancel.
  if (done < total) group.box->setVisible(true);
  updateCancelAction();
}

void BackgroundWorkBar::hide(Group& group) {
  group.box->setVisible(false);
  updateCancelAction();
}

void BackgroundWorkBar::updateCancelAction() {
  cancelAction_->setEnabled(!simulationGroup_.box->isHidden() || !mapGroup_.box->isHidden());
}

bool BackgroundWorkBar::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress && cancelAction_->isEnabled()) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_Escape && key->modifiers() == Qt::NoModifier) {
      cancelAll();
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

void BackgroundWorkBar::cancelAll() {
  simulation_->cancel();
  map_->cancel();
}

}  // namespace posturelab::gui
