// SPDX-License-Identifier: GPL-3.0-or-later
// Result and Failure: a value or a failure with its kind; the kind survives being passed on
// (Result::failure) and what a program decides by is the kind, never the wording.

#include <QTest>

#include <string>

#include "posturelab/core/result.hpp"
#include "posturelab/sim/run_memory.hpp"

using namespace posturelab;

namespace {

Result<int> passOn(const Result<int>& inner) {
  if (!inner) return inner.failure();
  return *inner + 1;
}

}  // namespace

class TestResult : public QObject {
  Q_OBJECT
 private slots:
  void aValueIsNotAFailure() {
    const Result<int> value = 41;
    QVERIFY(value.ok());
    QCOMPARE(*passOn(value), 42);
    QVERIFY(value.error().empty());
  }

  void failWithoutAKindIsInvalidInput() {
    const Result<int> refused = fail("link 3: mass must be positive");
    QVERIFY(!refused);
    QVERIFY(refused.errorKind() == FailureKind::InvalidInput);
    QCOMPARE(refused.error(), std::string("link 3: mass must be positive"));
  }

  void theKindIsPassedOn() {
    for (FailureKind kind : {FailureKind::InvalidInput, FailureKind::Memory, FailureKind::Io, FailureKind::Cancelled,
                             FailureKind::Infeasible, FailureKind::Diverged}) {
      const Result<int> inner = fail(kind, "why");
      const Result<int> outer = passOn(inner);
      QVERIFY(!outer);
      QVERIFY(outer.errorKind() == kind);
      QCOMPARE(outer.error(), std::string("why"));
    }
  }

  void everyKindHasAName() {
    QCOMPARE(std::string(toString(FailureKind::InvalidInput)), std::string("invalid input"));
    QCOMPARE(std::string(toString(FailureKind::Memory)), std::string("memory"));
    QCOMPARE(std::string(toString(FailureKind::Io)), std::string("i/o"));
    QCOMPARE(std::string(toString(FailureKind::Cancelled)), std::string("cancelled"));
    QCOMPARE(std::string(toString(FailureKind::Infeasible)), std::string("infeasible"));
    QCOMPARE(std::string(toString(FailureKind::Diverged)), std::string("diverged"));
  }

  void aRunOverItsBudgetIsAMemoryFailure() {
    RunMemoryEstimate estimate;
    estimate.traceRows = 1000;
    estimate.traceColumns = 100;
    estimate.trace = 1000 * 100 * 8;
    const auto fits = checkRunMemory(estimate, 1024);
    QVERIFY(!fits);
    QVERIFY(fits.errorKind() == FailureKind::Memory);
  }
};

QTEST_APPLESS_MAIN(TestResult)
#include "test_result.moc"
