// SPDX-License-Identifier: GPL-3.0-or-later
// The yardstick of bench_around_loop.cpp's process-start rows: the smallest C++ program that
// prints through iostream, built with the project's flags (hardening, linker), so that
// posturelab-cli's start-up is compared with what any C++ program of this build costs.
#include <iostream>

int main() {
  std::cout << "hello\n";
  return 0;
}
