// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/urdf_export.hpp"

#include <numbers>
#include <sstream>

#include "posturelab/io/scene_validation.hpp"
#include "posturelab/io/xml_text.hpp"

namespace posturelab {
namespace {

using xml::number;

std::string vector3(double x, double y, double z) { return number(x) + ' ' + number(y) + ' ' + number(z); }

}  // namespace

Result<std::string> sceneToUrdf(const Scene& scene) {
  if (auto valid = validateSceneFile(scene); !valid) return valid.failure();
  auto model = scene.armModel();
  if (!model) return model.failure();
  const ArmModel& arm = *model;
  const int n = arm.links();
  const double width = scene.arm.effectiveWidth();

  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- PostureLab arm" << (scene.name.empty() ? "" : " of the scene \"" + xml::comment(scene.name) + "\"")
      << ": " << n << " links, revolute joints about z (relative angles q_i). Gravity "
      << number(arm.gravity()) << " m/s^2 along -y (URDF does not carry it). -->\n"
      << "<robot name=\"" << xml::attribute(scene.name.empty() ? std::string("posturelab-arm") : scene.name) << "\">\n"
      << "  <link name=\"base_link\"/>\n";
  for (int i = 0; i < n; ++i) {
    const std::string id = std::to_string(i + 1);
    const double length = arm.lengths()[i];
    const double inertia = arm.inertias()[i];
    const std::string box = "<geometry><box size=\"" + vector3(length, width, width) + "\"/></geometry>";
    const std::string boxOrigin = "<origin xyz=\"" + vector3(length / 2.0, 0.0, 0.0) + "\" rpy=\"0 0 0\"/>";
    out << "  <link name=\"link_" << id << "\">\n"
        << "    <inertial>\n"
        << "      <origin xyz=\"" << vector3(arm.comOffsets()[i], 0.0, 0.0) << "\" rpy=\"0 0 0\"/>\n"
        << "      <mass value=\"" << number(arm.masses()[i]) << "\"/>\n"
        << "      <inertia ixx=\"" << number(inertia) << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << number(inertia)
        << "\" iyz=\"0\" izz=\"" << number(inertia) << "\"/>\n"
        << "    </inertial>\n"
        << "    <visual>" << boxOrigin << box << "</visual>\n"
        << "    <collision>" << boxOrigin << box << "</collision>\n"
        << "  </link>\n";
    const Eigen::Vector2d origin = i == 0 ? scene.arm.base : Eigen::Vector2d(arm.lengths()[i - 1], 0.0);
    out << "  <joint name=\"joint_" << id << "\" type=\"revolute\">\n"
        << "    <parent link=\"" << (i == 0 ? std::string("base_link") : "link_" + std::to_string(i)) << "\"/>\n"
        << "    <child link=\"link_" << id << "\"/>\n"
        << "    <origin xyz=\"" << vector3(origin.x(), origin.y(), 0.0) << "\" rpy=\"0 0 0\"/>\n"
        << "    <axis xyz=\"0 0 1\"/>\n"
        << "    <limit lower=\"" << number(-std::numbers::pi) << "\" upper=\"" << number(std::numbers::pi)
        << "\" effort=\"" << number(kUrdfEffortLimit) << "\" velocity=\"" << number(kUrdfVelocityLimit) << "\"/>\n"
        << "    <dynamics damping=\"" << number(arm.frictions()[i]) << "\" friction=\"0\"/>\n"
        << "  </joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace posturelab
