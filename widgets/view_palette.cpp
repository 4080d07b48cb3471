// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view_palette.hpp"

#include <QEvent>
#include <QGuiApplication>
#include <QThread>
#include <QWidget>

#include <array>

namespace posturelab::widgets {

namespace {

/// (1 − t)·a + t·b per channel, alpha of a.
QColor mix(const QColor& a, const QColor& b, double t) {
  auto channel = [t](int x, int y) { return static_cast<int>(x + t * (y - x) + 0.5); };
  return QColor(channel(a.red(), b.red()), channel(a.green(), b.green()), channel(a.blue(), b.blue()), a.alpha());
}

QColor withAlpha(QColor colour, int alpha) {
  colour.setAlpha(alpha);
  return colour;
}

/// Forwards palette and style changes of one widget to a callback.
class PaletteFollower : public QObject {
 public:
  PaletteFollower(QWidget* widget, std::function<void()> apply)
      : QObject(widget), apply_(std::move(apply)) {
    widget->installEventFilter(this);
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    const QEvent::Type type = event->type();
    if (type == QEvent::PaletteChange || type == QEvent::ApplicationPaletteChange ||
        type == QEvent::StyleChange)
      apply_();
    return QObject::eventFilter(watched, event);
  }

 private:
  std::function<void()> apply_;
};

}  // namespace

bool isDarkPalette(const QPalette& palette) {
  return palette.color(QPalette::Base).lightness() < palette.color(QPalette::Text).lightness();
}

ViewPalette viewPaletteFor(const QPalette& palette) {
  ViewPalette v;
  const QColor base = palette.color(QPalette::Base);
  const QColor ink = palette.color(QPalette::Text);
  v.dark = isDarkPalette(palette);
  // neutrals: fractions of the way from the background to the text
  v.background = mix(base, ink, 0.02);
  v.gridMinor = mix(base, ink, 0.06);
  v.grid = mix(base, ink, v.dark ? 0.16 : 0.11);
  v.axis = mix(base, ink, 0.32);
  v.reach = mix(base, ink, 0.4);
  v.text = mix(base, ink, 0.82);
  v.neutral = mix(base, ink, 0.65);
  v.obstacle = mix(base, ink, v.dark ? 0.45 : 0.5);
  v.mapObstacle = withAlpha(v.obstacle, 150);
  v.paper = base;
  v.legendFill = withAlpha(base, 215);
  v.cursor = withAlpha(ink, 160);
  v.bannerFill = withAlpha(mix(base, v.contact, v.dark ? 0.3 : 0.09), 240);
  if (v.dark) {
    // hues that read on a dark background: the arm's outline light, its body a little lighter
    v.arm = v.arm.lighter(125);
    v.armOutline = QColor(31, 119, 180).lighter(190);
    v.desiredGhost = withAlpha(v.arm, 90);
    v.actualTrail = withAlpha(v.arm.lighter(115), 220);
    v.computedTorque = v.computedTorque.lighter(130);
    v.waypointGhost = withAlpha(v.computedTorque, 110);
    v.contact = QColor(240, 70, 70);
    v.openLoop = v.contact;
    v.mapSelfIntersecting = QColor(200, 120, 40, 170);
  }
  return v;
}

ViewPalette viewPalette() {
  if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr ||
      QThread::currentThread() != QCoreApplication::instance()->thread())
    return ViewPalette{};
  return viewPaletteFor(QGuiApplication::palette());
}

QPalette darkPalette() {
  QPalette p;
  const QColor window(45, 47, 52), base(32, 34, 38), text(225, 228, 232), disabled(120, 124, 130);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::ToolTipBase, window);
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, disabled);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, window);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, QColor(255, 90, 90));
  p.setColor(QPalette::Light, window.lighter(150));
  p.setColor(QPalette::Midlight, window.lighter(125));
  p.setColor(QPalette::Mid, window.darker(120));
  p.setColor(QPalette::Dark, window.darker(160));
  p.setColor(QPalette::Shadow, Qt::black);
  p.setColor(QPalette::Highlight, QColor(42, 130, 218));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Link, QColor(90, 170, 255));
  p.setColor(QPalette::LinkVisited, QColor(170, 130, 255));
  for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
    p.setColor(QPalette::Disabled, role, disabled);
  p.setColor(QPalette::Disabled, QPalette::Base, window);
  return p;
}

void followPalette(QWidget* widget, std::function<void()> apply) {
  new PaletteFollower(widget, std::move(apply));
}

QColor controllerColor(std::optional<ControllerType> controller) {
  const ViewPalette p;
  if (!controller) return p.neutral;
  switch (*controller) {
    case ControllerType::Feedforward: return p.feedforward;
    case ControllerType::Pd: return p.pd;
    case ControllerType::OpenLoop: return p.openLoop;
    case ControllerType::ComputedTorque: return p.computedTorque;
  }
  return p.neutral;
}

QColor jointColor(int joint) {
  // the "tab10" qualitative hues
  static const std::array<QColor, 10> hues{
      QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),  QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127),
      QColor(188, 189, 34),  QColor(23, 190, 207)};
  const int n = static_cast<int>(hues.size());
  return hues[static_cast<std::size_t>(((joint % n) + n) % n)];
}

}  // namespace posturelab::widgets
