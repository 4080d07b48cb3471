// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/model/arm_model.hpp"

#include <cmath>
#include <sstream>

namespace posturelab {
namespace {

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

Result<ArmModel> ArmModel::create(const ArmDefinition& definition) {
  const auto n = static_cast<Eigen::Index>(definition.links.size());
  if (n < 1) return fail("arm: needs at least one link");
  if (!std::isfinite(definition.gravity) || definition.gravity < 0.0)
    return fail("arm: gravity must be finite and non-negative (got " + formatNumber(definition.gravity, kExactDigits) + ")");
  ArmModel model;
  model.length_.resize(n);
  model.mass_.resize(n);
  model.com_.resize(n);
  model.inertia_.resize(n);
  model.friction_.resize(n);
  model.gravity_ = definition.gravity;
  for (Eigen::Index i = 0; i < n; ++i) {
    const LinkDefinition& link = definition.links[static_cast<std::size_t>(i)];
    const std::string name = "link " + std::to_string(i + 1) + ": ";
    if (!positiveFinite(link.length))
      return fail(name + "length must be positive and finite (got " + formatNumber(link.length, kExactDigits) + ")");
    if (!positiveFinite(link.mass))
      return fail(name + "mass must be positive and finite (got " + formatNumber(link.mass, kExactDigits) + ")");
    // Uniform beam about its centre: I = m·L²/12.
    const double inertia = link.inertia.value_or(link.mass * link.length * link.length / 12.0);
    if (!positiveFinite(inertia))
      return fail(name + "inertia must be positive and finite (got " + formatNumber(inertia, kExactDigits) + ")");
    const double com = link.comOffset.value_or(0.5 * link.length);
    if (!std::isfinite(com) || com < 0.0 || com > link.length)
      return fail(name + "centre of mass must lie on the link, in [0, length] (got " + formatNumber(com, kExactDigits) + ")");
    if (!std::isfinite(link.friction) || link.friction < 0.0)
      return fail(name + "friction must be finite and non-negative (got " + formatNumber(link.friction, kExactDigits) + ")");
    model.length_[i] = link.length;
    model.mass_[i] = link.mass;
    model.com_[i] = com;
    model.inertia_[i] = inertia;
    model.friction_[i] = link.friction;
  }
  // Parallel axis: I_joint = I_com + m·c²; first moment m·c.
  model.jointInertia_ = model.inertia_.array() + model.mass_.array() * model.com_.array().square();
  model.firstMoment_ = model.mass_.array() * model.com_.array();
  return model;
}

Result<ArmModel> ArmModel::uniform(int links, double length, double mass, double gravity) {
  if (links < 1) return fail("arm: needs at least one link (got " + std::to_string(links) + ")");
  ArmDefinition definition;
  definition.gravity = gravity;
  definition.links.assign(static_cast<std::size_t>(links), LinkDefinition{length, mass, {}, {}, 0.0});
  return create(definition);
}

}  // namespace posturelab
