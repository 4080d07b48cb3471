// SPDX-License-Identifier: GPL-3.0-or-later
// TransportBar: keys and the timeline emit requests; setters do not emit.
#include <QAction>
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTest>

#include <cmath>

#include "widgets/transport_bar.hpp"

using posturelab::widgets::TransportBar;

class TestGuiWidgetsTransport : public QObject {
  Q_OBJECT

 private:
  TransportBar* bar_ = nullptr;

 private slots:
  void init() {
    bar_ = new TransportBar;
    bar_->setFixedSize(700, 40);
    bar_->setDuration(8.0);
    bar_->show();
    QVERIFY(QTest::qWaitForWindowExposed(bar_));
    bar_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(bar_));
  }
  void cleanup() { delete bar_; }

  void keysEmitRequests() {
    QSignalSpy play(bar_, &TransportBar::playPauseRequested);
    QSignalSpy back(bar_, &TransportBar::stepBackwardRequested);
    QSignalSpy forward(bar_, &TransportBar::stepForwardRequested);
    QSignalSpy reset(bar_, &TransportBar::resetRequested);
    QTest::keyClick(bar_, Qt::Key_Space);
    QCOMPARE(play.count(), 1);
    QTest::keyClick(bar_, Qt::Key_Right);
    QTest::keyClick(bar_, Qt::Key_Left);
    QTest::keyClick(bar_, Qt::Key_Home);
    QCOMPARE(forward.count(), 1);
    QCOMPARE(back.count(), 1);
    QCOMPARE(reset.count(), 1);
    // the app answers; the bar shows it without emitting
    bar_->setPlaying(true);
    QCOMPARE(bar_->playPauseAction()->text(), QStringLiteral("Pause"));
    QCOMPARE(play.count(), 1);
  }

  void sliderDragScrubs() {
    QSignalSpy scrubbed(bar_, &TransportBar::scrubbed);
    QSlider* slider = bar_->timelineSlider();
    QStyleOptionSlider option;
    option.initFrom(slider);
    option.orientation = Qt::Horizontal;
    option.minimum = slider->minimum();
    option.maximum = slider->maximum();
    option.sliderPosition = slider->sliderPosition();
    option.sliderValue = slider->value();
    const QRect handle = slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider);
    const QRect groove = slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, slider);
    QTest::mousePress(slider, Qt::LeftButton, {}, handle.center());
    const QPoint middle(groove.left() + groove.width() / 2, handle.center().y());
    QMouseEvent move(QEvent::MouseMove, QPointF(middle), slider->mapToGlobal(QPointF(middle)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(slider, &move);
    QTest::mouseRelease(slider, Qt::LeftButton, {}, middle);
    QVERIFY(!scrubbed.isEmpty());
    const double t = scrubbed.last().at(0).toDouble();
    // the handle centre travels over groove − handle width: half-way is T/2 within a handle's worth
    const double tolerance = 8.0 * handle.width() / std::max(1, groove.width());
    QVERIFY2(std::abs(t - 4.0) < tolerance, qPrintable(QString::number(t)));
  }

  void sliderKeysScrub() {
    QSignalSpy scrubbed(bar_, &TransportBar::scrubbed);
    bar_->timelineSlider()->setFocus();
    QTest::keyClick(bar_->timelineSlider(), Qt::Key_End);
    QCOMPARE(scrubbed.count(), 1);
    QCOMPARE(scrubbed.at(0).at(0).toDouble(), 8.0);
  }

  void settersShowWithoutEmitting() {
    QSignalSpy scrubbed(bar_, &TransportBar::scrubbed);
    QSignalSpy speed(bar_, &TransportBar::speedChanged);
    bar_->setTime(1.25);
    bar_->setSpeed(0.3);
    QCOMPARE(bar_->timeText(), QStringLiteral("1.250 / 8.000 s"));
    QCOMPARE(bar_->timelineSlider()->value(), 1250);
    QCOMPARE(bar_->speed(), 0.25);  // nearest offered speed on a log scale
    QCOMPARE(scrubbed.count(), 0);
    QCOMPARE(speed.count(), 0);
    // the user picks a speed
    QComboBox* box = bar_->speedSelector();
    box->setFocus();
    QTest::keyClick(box, Qt::Key_Down);
    QCOMPARE(speed.count(), 1);
    QCOMPARE(speed.at(0).at(0).toDouble(), 0.5);
  }
};

QTEST_MAIN(TestGuiWidgetsTransport)
#include "test_gui_widgets_transport.moc"
