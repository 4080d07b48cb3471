// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the GUI benchmark cases share: the calling thread's CPU clock and one QApplication.

#include <QApplication>
#include <QCoreApplication>

#include <ctime>

namespace posturelab::bench {

/// CPU time the calling thread has used [s]: other processes on a shared machine do not count.
inline double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// A QApplication (the plots are widgets; offscreen unless QT_QPA_PLATFORM says otherwise),
/// made once for the whole benchmark run. False if another kind of application object exists.
inline bool ensureWidgetApplication() {
  if (QCoreApplication::instance()) return qobject_cast<QApplication*>(QCoreApplication::instance()) != nullptr;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "posturelab-bench";
  static char* argv[] = {name, nullptr};
  static QApplication application(argc, argv);
  return true;
}

}  // namespace posturelab::bench
