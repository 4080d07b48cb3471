// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/transport_bar.hpp"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPolygonF>
#include <QProxyStyle>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <algorithm>
#include <cmath>

#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

namespace {

QToolButton* makeButton(QAction* action, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setDefaultAction(action);
  button->setAutoRaise(true);
  button->setIconSize(QSize(20, 20));
  return button;
}

/// The transport glyphs, drawn in the palette's button text colour (the style's media icons are
/// fixed dark pixmaps, invisible on a dark palette).
enum class Glyph { Play, Pause, StepBack, StepForward, ToStart, ToEnd };

QIcon glyphIcon(Glyph glyph, const QColor& colour) {
  QIcon icon;
  for (int size : {16, 20, 24, 32, 40}) {
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 32.0, size / 32.0);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    auto right = [&p](double x0, double x1) {  // a triangle pointing right from x0 to x1
      p.drawPolygon(QPolygonF({QPointF(x0, 7), QPointF(x1, 16), QPointF(x0, 25)}));
    };
    auto left = [&p](double x0, double x1) {  // a triangle pointing left from x1 to x0
      p.drawPolygon(QPolygonF({QPointF(x1, 7), QPointF(x0, 16), QPointF(x1, 25)}));
    };
    switch (glyph) {
      case Glyph::Play: right(9, 25); break;
      case Glyph::Pause:
        p.drawRect(QRectF(9, 7, 5, 18));
        p.drawRect(QRectF(18, 7, 5, 18));
        break;
      case Glyph::StepBack: left(4, 16); left(16, 28); break;
      case Glyph::StepForward: right(4, 16); right(16, 28); break;
      case Glyph::ToStart: p.drawRect(QRectF(6, 7, 4, 18)); left(10, 26); break;
      case Glyph::ToEnd: right(6, 22); p.drawRect(QRectF(22, 7, 4, 18)); break;
    }
    p.end();
    icon.addPixmap(pixmap);
  }
  return icon;
}

QAction* makeAction(QWidget* owner, const QString& text, const QKeySequence& key) {
  auto* action = new QAction(text, owner);
  action->setShortcut(key);
  action->setShortcutContext(Qt::WindowShortcut);
  action->setToolTip(QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
  owner->addAction(action);
  return action;
}

/// The application's style, except that a left click on a slider's groove moves the handle
/// there (and starts a drag) instead of paging towards the click.
class ClickToSeekStyle : public QProxyStyle {
 public:
  int styleHint(StyleHint hint, const QStyleOption* option, const QWidget* widget,
                QStyleHintReturn* returned) const override {
    if (hint == SH_Slider_AbsoluteSetButtons) return Qt::LeftButton;
    return QProxyStyle::styleHint(hint, option, widget, returned);
  }
};

}  // namespace

TransportBar::TransportBar(QWidget* parent) : QWidget(parent) {
  setAccessibleName(tr("Playback"));
  setAccessibleDescription(tr("Play, step and seek through the simulated run; the time and the playback speed."));
  playAction_ = makeAction(this, tr("Play"), QKeySequence(Qt::Key_Space));
  stepBackAction_ = makeAction(this, tr("Step back"), QKeySequence(Qt::Key_Left));
  stepForwardAction_ = makeAction(this, tr("Step forward"), QKeySequence(Qt::Key_Right));
  resetAction_ = makeAction(this, tr("Reset to t = 0"), QKeySequence(Qt::Key_Home));
  endAction_ = makeAction(this, tr("Jump to the end"), QKeySequence(Qt::Key_End));
  updateIcons();
  followPalette(this, [this] { updateIcons(); });
  // End seeks to t = T, as the timeline's own End key does.
  connect(endAction_, &QAction::triggered, this, [this] { emit scrubbed(duration_); });

  connect(playAction_, &QAction::triggered, this, &TransportBar::playPauseRequested);
  connect(stepBackAction_, &QAction::triggered, this, &TransportBar::stepBackwardRequested);
  connect(stepForwardAction_, &QAction::triggered, this, &TransportBar::stepForwardRequested);
  connect(resetAction_, &QAction::triggered, this, &TransportBar::resetRequested);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->setSpacing(4);
  layout->addWidget(makeButton(resetAction_, this));
  layout->addWidget(makeButton(stepBackAction_, this));
  playButton_ = makeButton(playAction_, this);
  layout->addWidget(playButton_);
  layout->addWidget(makeButton(stepForwardAction_, this));
  layout->addWidget(makeButton(endAction_, this));

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, 0);
  slider_->setFocusPolicy(Qt::StrongFocus);
  auto* seekStyle = new ClickToSeekStyle;
  seekStyle->setParent(slider_);
  slider_->setStyle(seekStyle);
  slider_->setToolTip(tr("Timeline: click or drag to seek"));
  slider_->setAccessibleName(tr("Timeline"));
  slider_->setAccessibleDescription(tr("Playback time; click or drag to seek, Home and End jump"));
  layout->addWidget(slider_, 1);
  connect(slider_, &QSlider::sliderMoved, this, [this](int value) {
    emit scrubbed(static_cast<double>(value) / kSliderStepsPerSecond);
  });
  // Keyboard paging and stepping arrive as actionTriggered without sliderMoved.
  // A click on the groove moves the handle there first (SliderMove before the slider is down,
  // ClickToSeekStyle); a drag then reports through sliderMoved.
  connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
    if (action == QAbstractSlider::SliderNoAction) return;
    if (action == QAbstractSlider::SliderMove && slider_->isSliderDown()) return;
    emit scrubbed(static_cast<double>(slider_->sliderPosition()) / kSliderStepsPerSecond);
  });

  timeLabel_ = new QLabel(this);
  timeLabel_->setFont(QFont(QStringLiteral("monospace")));
  timeLabel_->setMinimumWidth(timeLabel_->fontMetrics().horizontalAdvance(QStringLiteral("000.000 / 000.000 s")));
  timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  layout->addWidget(timeLabel_);

  speedBox_ = new QComboBox(this);
  for (double factor : kSpeeds) speedBox_->addItem(QStringLiteral("%1×").arg(factor), factor);
  speedBox_->setToolTip(tr("Playback speed"));
  speedBox_->setFocusPolicy(Qt::StrongFocus);
  speedBox_->setAccessibleName(tr("Playback speed"));
  setSpeed(1.0);
  layout->addWidget(speedBox_);
  connect(speedBox_, &QComboBox::activated, this,
          [this](int index) { emit speedChanged(speedBox_->itemData(index).toDouble()); });

  updateLabel();
}

void TransportBar::setDuration(double duration) {
  duration_ = std::max(0.0, duration);
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(std::lround(duration_ * kSliderStepsPerSecond)));
  slider_->setPageStep(std::max(1, slider_->maximum() / 20));
  slider_->setSingleStep(std::max(1, slider_->maximum() / 200));
  updateLabel();
}

void TransportBar::setTime(double t) {
  time_ = std::clamp(t, 0.0, duration_);
  if (!slider_->isSliderDown()) {
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(std::lround(time_ * kSliderStepsPerSecond)));
  }
  updateLabel();
}

void TransportBar::setPlaying(bool playing) {
  playing_ = playing;
  playAction_->setText(playing ? tr("Pause") : tr("Play"));
  updateIcons();
  playAction_->setToolTip(QStringLiteral("%1 (%2)").arg(
      playAction_->text(), playAction_->shortcut().toString(QKeySequence::NativeText)));
}

void TransportBar::setSpeed(double factor) {
  int best = 0;
  for (int i = 1; i < speedBox_->count(); ++i) {
    // nearest on a log scale: speeds are ratios
    if (std::abs(std::log(speedBox_->itemData(i).toDouble() / factor)) <
        std::abs(std::log(speedBox_->itemData(best).toDouble() / factor)))
      best = i;
  }
  const QSignalBlocker block(speedBox_);
  speedBox_->setCurrentIndex(best);
}

double TransportBar::speed() const { return speedBox_->currentData().toDouble(); }

QString TransportBar::timeText() const {
  return QStringLiteral("%1 / %2 s").arg(time_, 0, 'f', 3).arg(duration_, 0, 'f', 3);
}

void TransportBar::updateIcons() {
  const QColor colour = palette().color(QPalette::ButtonText);
  playAction_->setIcon(glyphIcon(playing_ ? Glyph::Pause : Glyph::Play, colour));
  stepBackAction_->setIcon(glyphIcon(Glyph::StepBack, colour));
  stepForwardAction_->setIcon(glyphIcon(Glyph::StepForward, colour));
  resetAction_->setIcon(glyphIcon(Glyph::ToStart, colour));
  endAction_->setIcon(glyphIcon(Glyph::ToEnd, colour));
}

void TransportBar::updateLabel() { timeLabel_->setText(timeText()); }

}  // namespace posturelab::widgets
