// SPDX-License-Identifier: GPL-3.0-or-later
// `posturelab --measure-drag` (issue 18): the measurement drives real mouse events on the first
// obstacle of the paper scene, offscreen, moves it, counts frames and prints one JSON object
// with the contract's keys. Its numbers are not checked against any speed (no wall-clock limits
// in tests: the measurement itself is the benchmark); what is checked is that it measures what
// it says — the obstacle moved as one undoable drag, frames arrived, fps = frames / seconds,
// latencies ordered — and that the times print as the clock gave them (whole nanoseconds, no
// binary rounding noise such as 2.9989724260000004).
#include <QtTest>

#include <cmath>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/gui/document/scene_document.hpp"
#include "app/gui/drag_measurement.hpp"
#include "app/gui/main_window.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure; not a timing limit [ms].
constexpr int kHangGuard = 60000;

/// The digits after the decimal point of a JSON number's text ("2.5" → 1, "3" → 0).
int decimals(const std::string& text) {
  const auto point = text.find('.');
  if (point == std::string::npos) return 0;
  const auto exponent = text.find_first_of("eE", point);
  return static_cast<int>((exponent == std::string::npos ? text.size() : exponent) - point - 1);
}

/// The text of the number after "key": in a flat JSON object.
std::string numberText(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\":";
  const auto at = json.find(quoted);
  if (at == std::string::npos) return {};
  const auto begin = at + quoted.size();
  const auto end = json.find_first_of(",}", begin);
  return json.substr(begin, end - begin);
}

}  // namespace

class TestGuiMeasureDrag : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(settings_.install(QStringLiteral("test_gui_measure_drag"))); }

  void dragMovesTheObstacleAndReportsFrames() {
    auto window = testing::startupWindow(QSize(1400, 900), kHangGuard);
    QVERIFY(window);
    const Obstacle before = window->document()->scene().obstacles.front();
    DragMeasureOptions options;
    options.seconds = 0.6;
    options.compare = true;
    DragMeasurement measured;
    measured.scene = "paper.json";
    const auto done = measureDrag(*window, options, measured);
    QVERIFY2(done.ok(), done.ok() ? "" : done.error().c_str());
    // The first obstacle moved, as one drag (one undo step).
    QVERIFY(window->document()->scene().obstacles.front().shape != before.shape);
    QCOMPARE(window->document()->undoStack()->count(), 1);
    QVERIFY(measured.compare);
    QVERIFY(measured.moves > 0);
    QVERIFY(measured.frames > 0);
    QVERIFY(measured.frames <= measured.moves);
    QVERIFY(measured.seconds > 0.0);
    QCOMPARE(measured.fps, measured.frames / measured.seconds);
    QVERIFY(measured.medianLatencyMs && measured.p95LatencyMs);
    QVERIFY(*measured.medianLatencyMs > 0.0 && *measured.medianLatencyMs <= *measured.p95LatencyMs);

    const std::string json = toJson(measured);
    const auto parsed = nlohmann::json::parse(json);
    for (const char* key : {"scene", "compare", "frames", "seconds", "fps", "median_latency_ms", "p95_latency_ms"})
      QVERIFY2(parsed.contains(key), key);
    QCOMPARE(parsed["frames"].get<int>(), measured.frames);
    QCOMPARE(parsed["scene"].get<std::string>(), std::string("paper.json"));
    // Seconds are whole nanoseconds (≤ 9 decimals), latencies whole nanoseconds in ms (≤ 6).
    const std::string seconds = numberText(json, "seconds");
    QVERIFY2(decimals(seconds) <= 9, seconds.c_str());
    // Exactly (QCOMPARE on doubles is fuzzy): what a division of whole nanoseconds gives.
    QVERIFY(std::round(measured.seconds * 1e9) / 1e9 == measured.seconds);
    for (const char* key : {"median_latency_ms", "p95_latency_ms"}) {
      const std::string latency = numberText(json, key);
      QVERIFY2(decimals(latency) <= 6, (std::string(key) + " = " + latency).c_str());
    }
  }

 private:
  testing::IsolatedSettings settings_;
};

QTEST_MAIN(TestGuiMeasureDrag)
#include "test_gui_measure_drag.moc"
