// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test and benchmark helper: the MuJoCo model equivalent to an ArmModel. Header-only.
///
/// A chain of nested bodies, body i at x = L_{i−1} of its parent, one hinge about z per body
/// at the body origin, centre of mass at (c_i, 0, 0), inertia I_i about z (diaginertia
/// "I I I": the x and y moments never act in planar motion), joint damping b_i for the
/// viscous friction, armature 0, contacts disabled, gravity (0, −g, 0). MuJoCo's XML loader
/// refuses nesting deeper than about 100 bodies: keep n ≤ 80.

#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include <mujoco/mujoco.h>

#include "posturelab/model/arm_model.hpp"

namespace posturelab::testing {

/// MJCF text of the chain; integrator "Euler" or "RK4", timestep dt [s].
inline std::string mujocoChainXml(const ArmModel& arm, double dt = 0.005,
                                  const std::string& integrator = "Euler") {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"posturelab-chain\">\n"
      << "  <option timestep=\"" << dt << "\" integrator=\"" << integrator << "\" gravity=\"0 "
      << -arm.gravity() << " 0\">\n"
      << "    <flag contact=\"disable\"/>\n  </option>\n  <worldbody>\n";
  const int n = arm.links();
  for (int i = 0; i < n; ++i) {
    const double shift = i == 0 ? 0.0 : arm.lengths()[i - 1];
    const double inertia = arm.inertias()[i];
    xml << "<body pos=\"" << shift << " 0 0\">"
        << "<joint type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\" damping=\"" << arm.frictions()[i]
        << "\" armature=\"0\"/>"
        << "<inertial pos=\"" << arm.comOffsets()[i] << " 0 0\" mass=\"" << arm.masses()[i]
        << "\" diaginertia=\"" << inertia << ' ' << inertia << ' ' << inertia << "\"/>\n";
  }
  for (int i = 0; i < n; ++i) xml << "</body>";
  xml << "\n  </worldbody>\n</mujoco>\n";
  return xml.str();
}

/// An mjModel with its mjData, freed together.
struct MujocoChain {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::string error;  ///< MuJoCo's message when loading failed (model == nullptr)

  MujocoChain() = default;
  MujocoChain(const MujocoChain&) = delete;
  MujocoChain& operator=(const MujocoChain&) = delete;
  ~MujocoChain() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

/// Loads mujocoChainXml(arm, dt, integrator) from memory through a virtual file system.
inline std::unique_ptr<MujocoChain> makeMujocoChain(const ArmModel& arm, double dt = 0.005,
                                                    const std::string& integrator = "Euler") {
  auto chain = std::make_unique<MujocoChain>();
  const std::string xml = mujocoChainXml(arm, dt, integrator);
  auto vfs = std::make_unique<mjVFS>();  // ≈ 2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "posturelab-chain.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    chain->error = "cannot create the virtual file";
    return chain;
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  chain->model = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!chain->model) {
    chain->error = error;
    return chain;
  }
  chain->data = mj_makeData(chain->model);
  return chain;
}

}  // namespace posturelab::testing
