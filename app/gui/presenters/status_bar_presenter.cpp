// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/presenters/status_bar_presenter.hpp"

#include <QEvent>
#include <QLabel>
#include <QLayout>
#include <QToolButton>

#include <algorithm>
#include <array>

#include "app/gui/message_status_bar.hpp"
#include "app/gui/presenters/playback_clock.hpp"
#include "app/gui/presenters/playback_presenter.hpp"
#include "app/gui/presenters/properties_presenter.hpp"
#include "posturelab/sim/stability_estimate.hpp"
#include "widgets/error_growth.hpp"
#include "widgets/trace_series.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::gui {
namespace {

/// QStatusBar's own margins around its message, and the narrowest message it is given [px].
constexpr int kMessageMargin = 64;
constexpr int kMinimumMessageWidth = 120;

}  // namespace

QString formatPosture(const Posture& lambda) {
  return QObject::tr("λ = (%1, %2, %3) rad")
      .arg(lambda[kA1], 0, 'f', 3)
      .arg(lambda[kA2], 0, 'f', 3)
      .arg(lambda[kAlpha0], 0, 'f', 3);
}

StatusBarPresenter::StatusBarPresenter(MessageStatusBar* bar, const PlaybackClock* clock,
                                       const PlaybackPresenter* playback, QObject* parent)
    : QObject(parent), bar_(bar), clock_(clock), playback_(playback) {
  const auto makeLabel = [this](const QString& name, int minimumWidth) {
    auto* label = new QLabel(bar_);
    label->setObjectName(name);
    label->setMinimumWidth(minimumWidth);
    label->setContentsMargins(6, 0, 6, 0);
    bar_->addPermanentWidget(label);
    return label;
  };
  time_ = makeLabel("statusTime", 150);
  speed_ = makeLabel("statusSpeed", 170);
  fps_ = makeLabel("statusFps", 70);
  posture_ = makeLabel("statusPosture", 230);
  tip_ = makeLabel("statusTip", 150);
  contact_ = makeLabel("statusContact", 150);
  stability_ = makeLabel("statusStability", 110);
  details_ = new QToolButton(bar_);
  details_->setObjectName("statusDetails");
  details_->setText(tr("Details…"));
  details_->setToolTip(tr("The whole message"));
  details_->setAutoRaise(true);
  details_->setVisible(false);
  bar_->insertPermanentWidget(0, details_);
  connect(details_, &QToolButton::clicked, bar_, &MessageStatusBar::showDetails);
  bar_->installEventFilter(this);
  // the button goes with its message (timed out or replaced by the cursor position)
  connect(bar_, &QStatusBar::messageChanged, this, [this](const QString& text) {
    if (text.isEmpty()) {
      details_->setVisible(false);
      showAllLabels();
    }
  });
}

int StatusBarPresenter::messageWidth() const {
  // the bar's width less its permanent widgets, the size grip and QStatusBar's margins
  int used = 0;
  for (const QWidget* widget : bar_->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
    if (widget->isVisibleTo(bar_) && widget != details_)
      used += std::max(widget->width(), widget->minimumWidth()) + bar_->layout()->spacing();
  used += details_->sizeHint().width() + kMessageMargin;
  return std::max(kMinimumMessageWidth, bar_->width() - used);
}

void StatusBarPresenter::showMessage(const QString& message) {
  const QFontMetrics metrics = bar_->fontMetrics();
  // room first: the labels that matter least step aside while the message stays
  details_->setVisible(false);
  showAllLabels();
  const int wanted = metrics.horizontalAdvance(message);
  for (QLabel* label : {fps_, speed_, tip_, posture_, time_}) {
    if (wanted <= messageWidth()) break;
    label->setVisible(false);
  }
  // the whole text stays the bar's message (currentMessage); the bar draws it shortened with
  // its advice kept, and the whole is its tooltip and behind Details
  details_->setVisible(wanted > messageWidth());
  bar_->showMessage(message, kMessageMilliseconds);
  fitLabels();
}

void StatusBarPresenter::showAllLabels() {
  for (QLabel* label : {time_, speed_, fps_, posture_, tip_}) label->setVisible(true);
  fitLabels();
}

void StatusBarPresenter::fitLabels() {
  const int spacing = bar_->layout() != nullptr ? bar_->layout()->spacing() : 0;
  const auto widthOf = [](const QWidget* widget) { return std::max(widget->minimumWidth(), widget->minimumSizeHint().width()); };
  const std::array<QLabel*, 5> byImportance{time_, posture_, tip_, speed_, fps_};
  // what the other permanent widgets take, and QStatusBar's margins
  int needed = kMessageMargin;
  for (const QWidget* widget : bar_->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
    if (widget->isVisibleTo(bar_) && !widget->isWindow() &&
        std::find(byImportance.begin(), byImportance.end(), widget) == byImportance.end())
      needed += std::max(0, widthOf(widget)) + spacing;
  const bool message = !bar_->currentMessage().isEmpty();
  for (QLabel* label : byImportance) {
    const int width = widthOf(label) + spacing;
    const bool show = needed + width <= bar_->width() && (!message || label->isVisibleTo(bar_));
    if (show) needed += width;
    if (label->isVisibleTo(bar_) != show) label->setVisible(show);
  }
}

bool StatusBarPresenter::eventFilter(QObject* watched, QEvent* event) {
  if (watched == bar_ && (event->type() == QEvent::LayoutRequest || event->type() == QEvent::Resize)) fitLabels();
  return QObject::eventFilter(watched, event);
}

void StatusBarPresenter::clearRun() {
  bar_->clearMessage();
  for (QLabel* label : {time_, fps_, posture_, tip_, contact_, stability_}) {
    label->clear();
    label->setStyleSheet(QString());
    label->setToolTip(QString());
  }
}

void StatusBarPresenter::showCursor(QPointF world) {
  details_->setVisible(false);
  showAllLabels();
  bar_->showMessage(tr("x = %1 m, y = %2 m").arg(world.x(), 0, 'f', 3).arg(world.y(), 0, 'f', 3));
}

void StatusBarPresenter::showPlayback(int row) {
  speed_->setText(tr("%1× real time").arg(clock_->speed(), 0, 'g', 3));
  const auto result = playback_->result();
  if (!result || result->runs.empty()) return;
  const SimulationRun& own = result->runs.front();
  time_->setText(tr("t = %1 / %2 s").arg(clock_->time(), 0, 'f', 3).arg(clock_->duration(), 0, 'f', 3));
  if (own.simSeconds > 0.0)
    speed_->setText(tr("%1× · sim %2× real time")
                        .arg(clock_->speed(), 0, 'g', 3)
                        .arg(result->scene.timing.duration / own.simSeconds, 0, 'f', 0));
  fps_->setText(tr("%1 fps").arg(playback_->framesPerSecond(), 0, 'f', 0));
  if (row < 0) row = widgets::rowAt(own.trace, clock_->time(), own.dt);
  if (row < own.trace.rows()) {
    const double* values = own.trace.row(row);
    posture_->setText(formatPosture(Posture(values[kColA1], values[kColA2], values[kColAlpha0])));
    tip_->setText(tr("tip (%1, %2) m").arg(values[kColTipX], 0, 'f', 3).arg(values[kColTipY], 0, 'f', 3));
    const bool contact = values[own.trace.collisionColumn()] > 0.5;
    const double force = values[own.trace.contactForceColumn()];
    const int links = static_cast<int>(values[own.trace.contactLinksColumn()]);
    contact_->setText(!contact    ? tr("no contact")
                      : force > 0 ? tr("⚠ contact: %n link(s), %1 N", nullptr, links).arg(force, 0, 'g', 3)
                                  : tr("⚠ contact: %n link(s) overlap", nullptr, links));
    contact_->setStyleSheet(contact ? "color: #d62728; font-weight: bold;" : "");
    // The motors' share of the run at their limit (scenes with arm.torque_limit).
    if (own.saturatedSteps && *own.saturatedSteps > 0)
      contact_->setText(contact_->text() + tr(" · saturated %1 % of the run")
                                               .arg(100.0 * *own.saturatedSteps / std::max(1, own.steps + 1), 0, 'f', 0));
  }
  if (own.spectralRadius) {
    const bool unstable = own.stabilityLabel == StabilityLabel::Unstable;
    const double doubling = widgets::errorDoublingTime(*own.spectralRadius, own.dt);
    const QString rho = QString::fromStdString(formatSpectralRadius(*own.spectralRadius));
    // "unstable" alone alarms at ρ = 1 + 1e-8 too: say how fast, in the alarm colour only
    // when errors double within the run
    stability_->setText(unstable ? tr("ρ = %1 (×2 in %2)").arg(rho, widgets::formatSimulatedTime(doubling))
                                 : tr("ρ = %1 (%2)").arg(rho, widgets::displayText(toString(own.stabilityLabel))));
    stability_->setStyleSheet(!unstable                            ? QString()
                              : doubling <= result->scene.timing.duration ? QStringLiteral("color: #d62728; font-weight: bold;")
                                                                          : QStringLiteral("color: #c06000;"));
    stability_->setToolTip(unstable ? QString::fromStdString(own.stabilityNote)
                                    : tr("Spectral radius of the sampled loop's one-step map at "
                                         "the start: below 1 stable, 1 marginal (errors neither "
                                         "grow nor decay), above 1 unstable"));
  } else {
    stability_->setText(tr("ρ = —"));
    stability_->setToolTip(QString::fromStdString(own.stabilityNote));
  }
}

void StatusBarPresenter::showRunMessages(const SimulationResult& result) {
  const SimulationRun& own = result.runs.front();
  if (own.outcome.status == RunStatus::Diverged)
    // the engine's message says "diverged at step k (t = …)": after the controller's name
    showMessage(tr("%1 %2 %3")
                    .arg(controllerLabel(own.controller), QString::fromStdString(own.outcome.message),
                         QString::fromStdString(own.outcome.hint)));
  else if (!own.stabilityNote.empty())
    showMessage(QString::fromStdString(own.stabilityNote));
  for (const std::string& note : result.notes) showMessage(QString::fromStdString(note));
}

void StatusBarPresenter::showNotSimulated(const QString& reason) {
  showMessage(tr("Not simulated: %1").arg(reason));
  contact_->setText(tr("invalid scene"));
}

}  // namespace posturelab::gui
