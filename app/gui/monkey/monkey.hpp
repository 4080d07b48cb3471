// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab --monkey SEED [--seconds S] [--log FILE]`: fuzzing of the interface itself. For S
/// seconds the window gets random real events chosen by a generator seeded with SEED — clicks,
/// drags and wheel turns in every view, keys and shortcuts, menu actions, spin-box edits
/// (steps and typed text), undo and redo storms, dock moves, window resizes. Modal dialogs are
/// answered: a file dialog with a path in a scratch folder (the scene to open is a copy of the
/// paper scene), a message box with one of its buttons, any other dialog closed. The log has
/// the seed and one line per event (the same seed chooses the same events). It fails — exit 1
/// naming why — on a Qt warning or critical message that is ours (the offscreen platform's
/// "not supported" notes are not), and exits 3 from a watchdog thread when the event loop did
/// not turn while the GUI thread used 2 s of CPU time (busy) or for 30 s at all (blocked): a
/// hang (14 s and 210 s in a ThreadSanitizer build, kMonkeyBuildSlowdown); a crash or a
/// sanitizer report ends the process by itself.

#include <QString>

#include <cstdint>

namespace posturelab::gui {

class MainWindow;

struct MonkeyOptions {
  std::uint32_t seed = 0;
  double seconds = 60.0;  ///< how long it runs [s]
  QString logPath;        ///< one line per event; empty: no log
};

/// Exit status of a hang found by the watchdog.
inline constexpr int kMonkeyHung = 3;
/// Most CPU time the GUI thread may spend without the event loop turning [ms], in the release
/// build; a ThreadSanitizer build allows kMonkeyHangMilliseconds · kMonkeyBuildSlowdown.
inline constexpr int kMonkeyHangMilliseconds = 2000;

#if defined(__SANITIZE_THREAD__)
#define POSTURELAB_MONKEY_UNDER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define POSTURELAB_MONKEY_UNDER_TSAN 1
#endif
#endif
/// How many times the release build's CPU time the same work of the GUI thread takes in this
/// build [1]. ThreadSanitizer routes every memory access through its runtime: the drag loop on
/// scenes/arm-1000.json took 7.1 times the release build's GUI-thread CPU a frame
/// (docs/reliability.md), so its busy limit is 7 × 2 s, else an edit the release build does
/// in 0.3 s reads as a hang. The blocked limit is scaled too: on a loaded machine the GUI
/// thread's 5 s of TSan-priced work on an arm of tens of thousands of links took 30 s of wall
/// time (seed 34), and a thread that is really blocked never turns the loop again, so a
/// longer limit still finds it, later. ASan+UBSan (about twice the release's CPU) keeps 2 s and 30 s: its 700 s of
/// monkey ran with them and found nothing of that kind.
#ifdef POSTURELAB_MONKEY_UNDER_TSAN
inline constexpr int kMonkeyBuildSlowdown = 7;
#else
inline constexpr int kMonkeyBuildSlowdown = 1;
#endif
/// Longest wall time the event loop may stay still whatever the CPU [ms] (a GUI thread blocked
/// on a lock or a worker), in the release build; a ThreadSanitizer build allows
/// kMonkeyBlockedMilliseconds · kMonkeyBuildSlowdown.
inline constexpr int kMonkeyBlockedMilliseconds = 30000;

/// Runs the monkey on the shown `window`; returns 0 when nothing was found, 1 after a warning
/// of ours (printed on stderr with the event that preceded it), 2 when the log cannot be written.
int runMonkey(MainWindow& window, const MonkeyOptions& options);

}  // namespace posturelab::gui
