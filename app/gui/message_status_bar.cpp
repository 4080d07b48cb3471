// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/message_status_bar.hpp"

#include <QFontMetrics>
#include <QLayout>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QSizeGrip>
#include <QStringList>
#include <QStyle>
#include <QStyleOption>

#include <algorithm>

namespace posturelab::gui {
namespace {

/// Where a message's advice starts: after the last of these.
const QStringList& adviceMarks() {
  static const QStringList marks = {QStringLiteral("; "), QStringLiteral(": "), QStringLiteral(" — "),
                                    QStringLiteral(", so "), QStringLiteral(". ")};
  return marks;
}

/// QStatusBar's own insets of the message: 6 px on the left, 12 on the right without a
/// permanent widget, 2 before one [px].
constexpr int kLeftInset = 6;
constexpr int kRightInset = 12;
constexpr int kWidgetGap = 2;

}  // namespace

QString shortenKeepingAdvice(const QString& message, const QFontMetrics& metrics, int width) {
  if (metrics.horizontalAdvance(message) <= width) return message;
  // the advice: after the last mark, the mark itself kept with the part before it
  qsizetype split = -1;
  for (const QString& mark : adviceMarks()) {
    const qsizetype at = message.lastIndexOf(mark);
    if (at > 0) split = std::max(split, at + mark.size());
  }
  const int adviceRoom = static_cast<int>(kAdviceShare * width);
  QString advice = split > 0 ? message.mid(split) : QString();
  QString rest = split > 0 ? message.left(split) : message;
  if (advice.isEmpty() || metrics.horizontalAdvance(advice) > adviceRoom) {
    // no clause of its own, or too long for its share: the message's end as the advice
    advice = metrics.elidedText(message, Qt::ElideLeft, adviceRoom);
    advice.remove(0, 1);  // the "…" elidedText put in front: the rest's ellipsis stands for it
    rest = message.left(message.size() - advice.size());
  }
  const int restRoom = std::max(0, width - metrics.horizontalAdvance(advice));
  return metrics.elidedText(rest, Qt::ElideMiddle, restRoom) + advice;
}

MessageStatusBar::MessageStatusBar(QWidget* parent) : QStatusBar(parent) {
  connect(this, &QStatusBar::messageChanged, this, [this] {
    // the permanent widgets a new message made room with are placed first
    if (layout() != nullptr) layout()->activate();
    updateToolTip();
  });
}

QRect MessageStatusBar::messageRect() const {
  const bool rtl = layoutDirection() == Qt::RightToLeft;
  int left = kLeftInset;
  int right = width() - kRightInset;
  for (const QWidget* child : findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
    if (!child->isVisibleTo(this) || child->isWindow()) continue;
    if (qobject_cast<const QSizeGrip*>(child) != nullptr) {
      if (rtl) left = std::max(left, child->x() + child->width());
      else right = std::min(right, child->x());
    } else if (rtl) {
      left = std::max(left, child->x() + child->width() + kWidgetGap);
    } else {
      right = std::min(right, child->x() - kWidgetGap);
    }
  }
  return {left, 0, std::max(0, right - left), height()};
}

QSize MessageStatusBar::minimumSizeHint() const {
  return {std::min(kMinimumWidth, QStatusBar::minimumSizeHint().width()), QStatusBar::minimumSizeHint().height()};
}

QString MessageStatusBar::shownMessage() const {
  return shortenKeepingAdvice(currentMessage(), fontMetrics(), messageRect().width());
}

bool MessageStatusBar::isShortened() const {
  return !currentMessage().isEmpty() && fontMetrics().horizontalAdvance(currentMessage()) > messageRect().width();
}

void MessageStatusBar::showDetails() {
  if (currentMessage().isEmpty()) return;
  auto* box = new QMessageBox(QMessageBox::Information, tr("Message"), currentMessage(), QMessageBox::Close, window());
  box->setObjectName("statusMessageDetails");
  box->setTextInteractionFlags(Qt::TextSelectableByMouse);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MessageStatusBar::paintEvent(QPaintEvent* event) {
  if (!isShortened()) {
    QStatusBar::paintEvent(event);
    return;
  }
  // QStatusBar::paintEvent with the message shortened: the panel, the frames of the widgets
  // shown beside a message (QStatusBar hides the others while one is up), the message
  QPainter painter(this);
  QStyleOption panel;
  panel.initFrom(this);
  style()->drawPrimitive(QStyle::PE_PanelStatusBar, &panel, &painter, this);
  for (QWidget* child : findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
    if (!child->isVisible() || child->isWindow() || qobject_cast<QSizeGrip*>(child) != nullptr) continue;
    QStyleOption frame(0);
    frame.rect = child->geometry().adjusted(-2, -1, 2, 1);
    frame.palette = palette();
    frame.state = QStyle::State_None;
    style()->drawPrimitive(QStyle::PE_FrameStatusBarItem, &frame, &painter, child);
  }
  painter.setPen(palette().windowText().color());
  painter.drawText(messageRect(), Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine, shownMessage());
}

void MessageStatusBar::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && isShortened() && messageRect().contains(event->position().toPoint())) {
    showDetails();
    event->accept();
    return;
  }
  QStatusBar::mouseReleaseEvent(event);
}

void MessageStatusBar::resizeEvent(QResizeEvent* event) {
  QStatusBar::resizeEvent(event);
  updateToolTip();
}

void MessageStatusBar::updateToolTip() { setToolTip(isShortened() ? currentMessage() : QString()); }

}  // namespace posturelab::gui
