# SPDX-License-Identifier: GPL-3.0-or-later
# RNEA, ABA, CRBA and energy over a preallocated workspace.
posturelab_engine_library(dynamics PUBLIC posturelab_model)
