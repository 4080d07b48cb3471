// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/replay_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "posturelab/io/html_text.hpp"
#include "posturelab/io/replay_resources.hpp"
#include "posturelab/sim/run_memory.hpp"

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// v rounded to `decimals` decimal places: the JSON writer's shortest round-trip form of it
/// has at most that many.
double roundedTo(double v, double scale) { return std::round(v * scale) / scale; }

/// v to 6 significant digits.
double significant6(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return std::strtod(buffer, nullptr);
}

Json obstacleJson(const Obstacle& obstacle) {
  Json o;
  std::visit(
      [&o](const auto& shape) {
        using Shape = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<Shape, CircleObstacle>) {
          o["type"] = "circle";
          o["center"] = {shape.center.x(), shape.center.y()};
          o["radius"] = shape.radius;
        } else if constexpr (std::is_same_v<Shape, BoxObstacle>) {
          o["type"] = "box";
          o["center"] = {shape.center.x(), shape.center.y()};
          o["size"] = {shape.size.x(), shape.size.y()};
          o["angle"] = shape.angle;
        } else {
          o["type"] = "polygon";
          o["points"] = Json::array();
          for (const Eigen::Vector2d& p : shape.points) o["points"].push_back({p.x(), p.y()});
        }
      },
      obstacle.shape);
  o["name"] = obstacle.name;
  return o;
}

/// One column at the given rows, exact.
Json columnAt(const Trace& trace, int column, const std::vector<int>& rows) {
  Json values = Json::array();
  for (int row : rows) values.push_back(trace.value(row, column));
  return values;
}

/// The joint angles of `group` at the given rows, frame after frame (n values each), to 1e-5.
Json jointsAt(const Trace& trace, JointGroup group, const std::vector<int>& rows) {
  Json values = Json::array();
  for (int row : rows)
    for (int i = 0; i < trace.links(); ++i) values.push_back(roundedTo(trace.value(row, trace.column(group, i)), 1e5));
  return values;
}

/// The plot series of a run: times and, per series, values (raw or bucket envelopes).
Json plotJson(const Trace& trace) {
  const int rows = trace.rows();
  const bool envelope = rows > 2 * kReplayPlotBuckets;
  const int buckets = envelope ? kReplayPlotBuckets : rows;
  // bucket b holds rows [first(b), first(b + 1))
  auto first = [&](int b) { return static_cast<int>(static_cast<long long>(b) * rows / buckets); };
  Json t = Json::array();
  for (int b = 0; b < buckets; ++b) t.push_back(trace.value(first(b), kColT));
  auto series = [&](int column) {
    Json values = Json::array();
    for (int b = 0; b < buckets; ++b) {
      double lo = trace.value(first(b), column), hi = lo;
      for (int row = first(b) + 1; row < first(b + 1); ++row) {
        lo = std::min(lo, trace.value(row, column));
        hi = std::max(hi, trace.value(row, column));
      }
      values.push_back(significant6(lo));
      if (envelope) values.push_back(significant6(hi));
    }
    return values;
  };
  Json plot;
  plot["envelope"] = envelope;
  plot["t"] = std::move(t);
  plot["tipError"] = series(kColTipError);
  plot["tauJoints"] = Json::array();
  plot["tau"] = Json::array();
  for (int i : replayPlottedJoints(trace.links())) {
    plot["tauJoints"].push_back(i);
    plot["tau"].push_back(series(trace.column(JointGroup::Tau, i)));
  }
  return plot;
}

Json optionalNumber(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

Json runJson(const SimulationRun& run) {
  const Trace& trace = run.trace;
  const std::vector<int> rows = replayFrameRows(trace.rows(), run.dt);
  Json r;
  r["controller"] = std::string(toString(run.controller));
  r["plant"] = std::string(toString(run.plant));
  r["status"] = std::string(toString(run.outcome.status));
  r["message"] = run.outcome.message;
  r["summary"] = {{"maxPostureError", run.summary.maxPostureError},
                  {"rmsPostureError", run.summary.rmsPostureError},
                  {"maxTipError", run.summary.maxTipError},
                  {"rmsTipError", run.summary.rmsTipError},
                  {"maxAbsTorque", run.summary.maxAbsTorque},
                  {"spectralRadius", optionalNumber(run.spectralRadius)}};
  r["t"] = columnAt(trace, kColT, rows);
  r["tipX"] = columnAt(trace, kColTipX, rows);
  r["tipY"] = columnAt(trace, kColTipY, rows);
  r["a1"] = columnAt(trace, kColA1, rows);
  r["a2"] = columnAt(trace, kColA2, rows);
  r["alpha0"] = columnAt(trace, kColAlpha0, rows);
  r["q"] = jointsAt(trace, JointGroup::Q, rows);
  r["plot"] = plotJson(trace);
  return r;
}

/// Replaces every @NAME@ of `page` by fields[NAME] in one pass: nothing inserted is read again
/// (a scene name "@DATA@" stays text).
std::string fillTemplate(std::string_view page, const std::map<std::string, std::string, std::less<>>& fields) {
  std::string out;
  out.reserve(page.size());
  std::size_t at = 0;
  while (at < page.size()) {
    const std::size_t open = page.find('@', at);
    if (open == std::string_view::npos) break;
    const std::size_t close = page.find('@', open + 1);
    if (close == std::string_view::npos) break;
    const auto field = fields.find(page.substr(open + 1, close - open - 1));
    if (field == fields.end()) {  // not a field: the '@' is text
      out.append(page.substr(at, open + 1 - at));
      at = open + 1;
      continue;
    }
    out.append(page.substr(at, open - at));
    out += field->second;
    at = close + 1;
  }
  out.append(page.substr(at));
  return out;
}

/// s = max(1, ⌊1 / (kReplayFrameRate · dt)⌋): every s-th row is a frame (1 for a dt that is
/// not a positive finite number).
double frameStride(double dt) {
  return dt > 0.0 && std::isfinite(dt) ? std::max(1.0, std::floor(1.0 / (kReplayFrameRate * dt) + 1e-9)) : 1.0;
}

/// The trace rows of one run of `scene` and the frames a replay keeps of them: ⌈rows / s⌉ and
/// the last row (the count replayFrameRows gives, or one more when the last row is itself a
/// frame row: an upper bound). In doubles: an absurd scene's counts overflow any integer type.
struct PageShape {
  double rows = 0.0;
  double frames = 0.0;
};
PageShape pageShape(const Scene& scene) {
  const double rows = static_cast<double>(estimateRunMemory(scene, 1).traceRows);
  return {rows, std::ceil(rows / frameStride(scene.simulation.dt)) + 1.0};
}

}  // namespace

std::vector<int> replayFrameRows(int rows, double dt) {
  const int stride = static_cast<int>(frameStride(dt));
  std::vector<int> kept;
  for (int row = 0; row < rows; row += stride) kept.push_back(row);
  if (rows > 0 && kept.back() != rows - 1) kept.push_back(rows - 1);
  return kept;
}

std::vector<int> replayPlottedJoints(int links) {
  std::vector<int> joints;
  if (links <= kReplayPlottedJoints) {
    for (int i = 0; i < links; ++i) joints.push_back(i);
    return joints;
  }
  for (int k = 0; k < kReplayPlottedJoints; ++k)
    joints.push_back(static_cast<int>(std::lround(static_cast<double>(k) * (links - 1) / (kReplayPlottedJoints - 1))));
  return joints;
}

std::uint64_t replayPageBytesEstimate(const Scene& scene, int runs, std::size_t sceneTextBytes) {
  const auto [rows, frames] = pageShape(scene);
  const double links = std::max(0, scene.links());
  const double plotted = std::min(links, static_cast<double>(kReplayPlottedJoints)) + 1.0;  // torques, tip error
  const double plotValues = rows <= 2.0 * kReplayPlotBuckets ? rows : 2.0 * kReplayPlotBuckets;
  const double runCount = std::max(1, runs);
  const double bytes = (runCount + 1.0) * frames * (9.0 * links + 120.0) + runCount * plotValues * plotted * 13.0 +
                       6.0 * static_cast<double>(sceneTextBytes) + 30e3;
  if (!(bytes < 1.8e19)) return UINT64_MAX;
  return static_cast<std::uint64_t>(bytes);
}

Result<std::monostate> checkReplayPageSize(const Scene& scene, int runs, std::size_t sceneTextBytes) {
  const std::uint64_t bytes = replayPageBytesEstimate(scene, runs, sceneTextBytes);
  if (bytes <= kReplayPageBudgetBytes) return std::monostate{};
  char frames[32];
  std::snprintf(frames, sizeof frames, "%.0f", pageShape(scene).frames);
  return fail(FailureKind::Memory,
              "the replay of " + std::to_string(scene.links()) + " links × " + frames + " frames × " +
                  std::to_string(runs) + (runs == 1 ? " run" : " runs") + " would be ≈ " + formatBytes(bytes) +
                  ", more than a browser opens well (the limit is " + formatBinaryBytes(kReplayPageBudgetBytes) +
                  "): replay fewer controllers, a shorter /timing/duration or fewer links");
}

Result<std::string> replayReportHtml(const ReplayReportInput& input) {
  if (input.scene == nullptr || input.runs.empty()) return fail("a replay needs at least one run");
  const Scene& scene = *input.scene;
  if (auto fits = checkReplayPageSize(scene, static_cast<int>(input.runs.size()), input.sceneText.size()); !fits)
    return fits.failure();
  const SimulationRun* longest = nullptr;
  for (const SimulationRun* run : input.runs) {
    if (run->trace.rows() == 0)
      return fail("the " + std::string(toString(run->controller)) + " run kept no trace rows to replay");
    if (longest == nullptr || run->trace.rows() > longest->trace.rows()) longest = run;
  }

  Json data;
  data["format"] = "posturelab-replay";
  data["version"] = 1;
  data["scene"] = scene.name;
  data["posturelab"] = input.version;
  data["dt"] = longest->dt;
  data["links"] = scene.links();
  const Eigen::VectorXd lengths = scene.linkLengths();
  data["lengths"] = Json::array();
  for (double length : lengths) data["lengths"].push_back(length);
  data["reach"] = lengths.sum();
  data["base"] = {scene.arm.base.x(), scene.arm.base.y()};
  data["width"] = scene.arm.effectiveWidth();
  data["obstacles"] = Json::array();
  for (const Obstacle& obstacle : scene.obstacles) data["obstacles"].push_back(obstacleJson(obstacle));
  const std::vector<int> rows = replayFrameRows(longest->trace.rows(), longest->dt);
  data["desired"] = {{"t", columnAt(longest->trace, kColT, rows)},
                     {"q", jointsAt(longest->trace, JointGroup::QDes, rows)}};
  data["runs"] = Json::array();
  std::string controllers;
  for (const SimulationRun* run : input.runs) {
    data["runs"].push_back(runJson(*run));
    controllers += (controllers.empty() ? "" : ", ") + std::string(toString(run->controller));
  }

  const EmbeddedText script = replayScript();
  const EmbeddedText style = replayStyle();
  const std::string csp = "default-src 'none'; script-src " + html::cspHashSource(script.sha256) +
                          "; style-src " + html::cspHashSource(style.sha256) +
                          "; img-src data:; base-uri 'none'; form-action 'none'";
  std::string plotNote =
      longest->trace.rows() > 2 * kReplayPlotBuckets
          ? "The plots show " + std::to_string(kReplayPlotBuckets) +
                " time buckets, each drawn from its smallest to its largest value."
          : std::string("The plots show every trace row.");
  if (scene.links() > kReplayPlottedJoints) {
    const std::vector<int> joints = replayPlottedJoints(scene.links());
    plotNote += " The torque plot shows " + std::to_string(joints.size()) + " of the " +
                std::to_string(scene.links()) + " joints, evenly spaced: " + std::to_string(joints[0] + 1) + ", " +
                std::to_string(joints[1] + 1) + ", " + std::to_string(joints[2] + 1) + " … " +
                std::to_string(joints.back() + 1) + " (the trace has them all).";
  }
  const std::map<std::string, std::string, std::less<>> fields = {
      {"CSP", html::text(csp)},
      {"VERSION", html::text(input.version)},
      {"TITLE", html::text(scene.name.empty() ? "Untitled scene" : scene.name)},
      {"CONTROLLERS", html::text(controllers)},
      {"STYLE", std::string(style.text)},
      {"SCRIPT", std::string(script.text)},
      {"PLOT_NOTE", html::text(plotNote)},
      {"SCENE_TEXT", html::text(input.sceneText)},
      // error_handler::replace: a scene name with invalid UTF-8 is shown with U+FFFD, not refused
      {"DATA", html::scriptJson(data.dump(-1, ' ', false, Json::error_handler_t::replace))},
  };
  return fillTemplate(replayPageTemplate().text, fields);
}

}  // namespace posturelab
