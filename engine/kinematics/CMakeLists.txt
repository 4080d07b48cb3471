# SPDX-License-Identifier: GPL-3.0-or-later
# Serpenoid curve, forward and inverse kinematics, the posture Jacobian Jλ.
# Boost.Math (Bessel functions, quadrature) is header-only and used by the sources only.
posturelab_engine_library(kinematics PUBLIC posturelab_core PRIVATE $<BUILD_INTERFACE:Boost::headers>)
