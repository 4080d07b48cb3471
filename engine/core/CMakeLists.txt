# SPDX-License-Identifier: GPL-3.0-or-later
# Result, posture, batch sin/cos, atomic file writing.
posturelab_engine_library(core PUBLIC Eigen3::Eigen)
