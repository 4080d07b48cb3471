// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/time_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace posturelab {

TimeScaling::TimeScaling(TimingProfile profile, double duration, double accelFraction)
    : profile_(profile),
      duration_(duration),
      fraction_(std::isfinite(accelFraction) ? std::clamp(accelFraction, 1e-9, 0.5) : kDefaultAccelFraction) {}

TimeScaling::TimeScaling(std::shared_ptr<const TabulatedTiming> table)
    : profile_(TimingProfile::TimeOptimal),
      duration_(table->duration()),
      fraction_(kDefaultAccelFraction),
      table_(std::move(table)) {}

TimePoint TimeScaling::evaluate(double t) const {
  if (table_) return table_->evaluate(t);
  TimePoint point;
  if (!(t >= 0.0)) return point;  // before the start (or t NaN): at rest at z = 0
  if (!(duration_ > 0.0) || !std::isfinite(duration_) || t >= duration_) {
    point.z = 1.0;  // after the end: at rest at z = 1
    return point;
  }
  const double T = duration_;
  const double tau = t / T;
  switch (profile_) {
    case TimingProfile::BangBang: {
      const double a = 4.0 / (T * T);
      if (tau < 0.5) {
        // z = 2τ², ż = 4t/T², z̈ = 4/T²
        point.z = 2.0 * tau * tau;
        point.zdot = a * t;
        point.zddot = a;
      } else {
        // z = 1 − 2(1 − τ)², ż = 4(T − t)/T², z̈ = −4/T²
        const double s = 1.0 - tau;
        point.z = 1.0 - 2.0 * s * s;
        point.zdot = a * (T - t);
        point.zddot = -a;
      }
      break;
    }
    case TimingProfile::Trapezoidal: {
      // v = 1/((1 − f)T), a = v/(fT); z(fT) = v·fT/2
      const double f = fraction_;
      const double v = 1.0 / ((1.0 - f) * T);
      const double a = v / (f * T);
      const double t1 = f * T;
      const double t2 = T - t1;
      if (t < t1) {
        point.z = 0.5 * a * t * t;
        point.zdot = a * t;
        point.zddot = a;
      } else if (t < t2) {
        point.z = 0.5 * v * t1 + v * (t - t1);
        point.zdot = v;
        point.zddot = 0.0;
      } else {
        // mirror of the acceleration: z = 1 − a(T − t)²/2
        const double s = T - t;
        point.z = 1.0 - 0.5 * a * s * s;
        point.zdot = a * s;
        point.zddot = -a;
      }
      break;
    }
    case TimingProfile::Quintic: {
      // z = 10τ³ − 15τ⁴ + 6τ⁵, ż = 30τ²(1 − τ)²/T, z̈ = 60τ(1 − τ)(1 − 2τ)/T²
      const double tau2 = tau * tau;
      const double u = 1.0 - tau;
      point.z = tau2 * tau * (10.0 - 15.0 * tau + 6.0 * tau2);
      point.zdot = 30.0 * tau2 * u * u / T;
      point.zddot = 60.0 * tau * u * (1.0 - 2.0 * tau) / (T * T);
      break;
    }
    case TimingProfile::TimeOptimal:
      // Without its table (a scene that was not retimed): the bang-bang profile of T.
      return TimeScaling(TimingProfile::BangBang, T).evaluate(t);
  }
  return point;
}

double TimeScaling::peakSpeed() const {
  if (!(duration_ > 0.0) || !std::isfinite(duration_)) return 0.0;
  switch (profile_) {
    case TimingProfile::BangBang: return 2.0 / duration_;
    case TimingProfile::Trapezoidal: return 1.0 / ((1.0 - fraction_) * duration_);
    case TimingProfile::Quintic: return 15.0 / (8.0 * duration_);
    case TimingProfile::TimeOptimal: return table_ ? table_->peakSpeed() : 2.0 / duration_;
  }
  return 0.0;
}

}  // namespace posturelab
