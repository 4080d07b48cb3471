// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_file.hpp"

namespace posturelab {

bool writesLinksAsCount(const SceneArm& arm, LinksForm form) {
  const auto& links = arm.definition.links;
  if (form != LinksForm::Uniform || links.empty() || links.front().comOffset) return false;
  for (const auto& link : links)
    if (link != links.front()) return false;
  return true;
}

}  // namespace posturelab
