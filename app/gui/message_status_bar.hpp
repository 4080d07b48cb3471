// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's status bar: QStatusBar, except that a message wider than the room beside the
/// permanent widgets is drawn shortened so that its advice is never the part lost. QStatusBar
/// itself clips a long message at its end ("…> 1 for feedfor"), which is where the advice is.
/// The message stays whole (currentMessage()); only what is drawn is shortened (shownMessage()):
/// - the advice is the message's last clause (after the last "; ", ": ", " — " or ", so "), kept
///   whole when it takes at most kAdviceShare of the room, else its last kAdviceShare of it;
/// - the rest is elided in its middle ("Feedforward diverged at…joint 8 ran away; so use …").
/// A shortened message is the bar's tooltip, and a click on it opens it whole (showDetails(),
/// a message box named "statusMessageDetails").

#include <QStatusBar>

class QFontMetrics;

namespace posturelab::gui {

/// Share of the message's room [-] the advice may take when the message is shortened.
inline constexpr double kAdviceShare = 0.6;

/// `message` shortened to `width` [px] in `metrics` as the file comment says; `message` itself
/// when it fits.
QString shortenKeepingAdvice(const QString& message, const QFontMetrics& metrics, int width);

class MessageStatusBar : public QStatusBar {
  Q_OBJECT
 public:
  explicit MessageStatusBar(QWidget* parent = nullptr);

  /// The message as drawn now: currentMessage() shortened to messageRect()'s width.
  QString shownMessage() const;
  /// Whether the message on display is drawn shortened.
  bool isShortened() const;
  /// Where the message is drawn [px]: from the left edge to the first visible permanent widget
  /// (or the size grip), as QStatusBar places it.
  QRect messageRect() const;
  /// QStatusBar's height, and a width of kMinimumWidth: what the permanent widgets would
  /// need is not a minimum of the window (beside both progress bars at 1280 px it was 1496 px,
  /// and a window grown to it stays that wide). The StatusBarPresenter makes them fit.
  QSize minimumSizeHint() const override;
  /// The narrowest the bar asks for [px].
  static constexpr int kMinimumWidth = 240;

 public slots:
  /// Opens the whole message (object name "statusMessageDetails"); nothing without a message.
  void showDetails();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The tooltip: the whole message while it is shortened, else none.
  void updateToolTip();
};

}  // namespace posturelab::gui
