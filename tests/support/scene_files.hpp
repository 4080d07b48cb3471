// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: the scene files of scenes/ as the file format reads them. Header-only.
/// A test that uses it is compiled with POSTURELAB_SCENES_DIR (tests/CMakeLists.txt).

#include <QtGlobal>

#include <string>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::testing {

/// scenes/`file` loaded by loadSceneFile; a scene that does not load ends the test
/// (qFatal, naming the file and why).
inline Scene sceneFile(const std::string& file) {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/" + file);
  if (!scene) qFatal("scenes/%s: %s", file.c_str(), scene.error().c_str());
  return *scene;
}

}  // namespace posturelab::testing
