// SPDX-License-Identifier: GPL-3.0-or-later
// The paper run's numbers, bit for bit: scenes/paper.json under feedforward on the rigid plant,
// its trace as CSV (what `posturelab-cli run` writes: the shortest digits that read back exactly), hashed with
// 64-bit FNV-1a and compared with a checked-in constant. The engine is built with
// -ffp-contract=off (engine/CMakeLists.txt), so no compiler or optimisation level may fuse
// a·b + c differently: the release and the sanitizer builds give the same bytes.
//
// Updating the constant: only when a change is meant to change the paper run's numbers (or the
// trace CSV format, which the hash covers too). Run
// build/tests/engine/sim/test_golden_trace; it prints the hash it got ("trace hash 0x…"). Put that
// into kPaperFeedforwardTraceHash and say in the commit message why the numbers moved (and
// that the paper's figures, README "The paper's experiment", still hold).
#include <QtTest/QtTest>

#include <cstdint>
#include <string>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/io/trace_csv.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

namespace {

/// FNV-1a, 64 bits (offset basis 14695981039346656037, prime 1099511628211).
std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

/// fnv1a64(traceToCsv(trace of scenes/paper.json under feedforward)).
constexpr std::uint64_t kPaperFeedforwardTraceHash = 0x363a29c5a9e2c48aULL;

}  // namespace

class TestGoldenTrace : public QObject {
  Q_OBJECT

 private slots:
  void hashFunctionIsFnv1a() {
    // the published FNV-1a 64 test vectors
    QCOMPARE(fnv1a64(""), 0xcbf29ce484222325ULL);
    QCOMPARE(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
    QCOMPARE(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  }

  void paperFeedforwardTraceIsTheCheckedInOne() {
    auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
    QVERIFY2(scene.ok(), scene.ok() ? "" : scene.error().c_str());
    auto run = simulate(*scene, ControllerType::Feedforward);
    QVERIFY2(run.ok(), run.ok() ? "" : run.error().c_str());
    QVERIFY(run->outcome.status == RunStatus::Ok);
    const std::string csv = traceToCsv(run->trace);
    const std::uint64_t hash = fnv1a64(csv);
    qInfo("trace hash 0x%016llx (%zu bytes, %d rows, max posture error %.17g rad)",
          static_cast<unsigned long long>(hash), csv.size(), run->trace.rows(),
          run->summary.maxPostureError);
    QCOMPARE(hash, kPaperFeedforwardTraceHash);
  }
};

QTEST_APPLESS_MAIN(TestGoldenTrace)
#include "test_golden_trace.moc"
