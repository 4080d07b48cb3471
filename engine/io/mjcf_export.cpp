// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/mjcf_export.hpp"

#include <sstream>
#include <variant>

#include "posturelab/io/scene_validation.hpp"
#include "posturelab/io/xml_text.hpp"
#include "posturelab/world/convex_decomposition.hpp"

namespace posturelab {
namespace {

using xml::number;

/// Largest convex part written as one mesh (MuJoCo takes the convex hull of any vertex count).
constexpr int kMaxMeshPolygonVertices = 64;

std::string vector3(double x, double y, double z) { return number(x) + ' ' + number(y) + ' ' + number(z); }

}  // namespace

Result<std::string> sceneToMjcf(const Scene& scene) {
  if (auto valid = validateSceneFile(scene); !valid) return valid.failure();
  auto model = scene.armModel();
  if (!model) return model.failure();
  const ArmModel& arm = *model;
  const int n = arm.links();
  if (n > kMaxMjcfLinks)
    return fail("/arm/links: " + std::to_string(n) + " links nest " + std::to_string(n) +
                " bodies in MJCF, deeper than MuJoCo's XML loader reads (at most " + std::to_string(kMaxMjcfLinks) +
                " links); export an arm of fewer links, or use URDF");
  const double width = scene.arm.effectiveWidth();
  const double halfThickness = width;  // obstacles span z ∈ [−w, w], the links z ∈ [−w/2, w/2]

  // Polygons first: their convex parts become mesh assets.
  std::ostringstream assets;
  std::vector<std::vector<std::string>> polygonMeshes(scene.obstacles.size());
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const auto* polygon = std::get_if<PolygonObstacle>(&scene.obstacles[k].shape);
    if (polygon == nullptr) continue;
    auto parts = convexDecomposition(polygon->points, kMaxMeshPolygonVertices);
    if (!parts) return fail("/obstacles/" + std::to_string(k) + "/points: " + parts.error());
    for (std::size_t p = 0; p < parts->size(); ++p) {
      const std::string name = "obstacle_" + std::to_string(k + 1) + "_part_" + std::to_string(p + 1);
      assets << "    <mesh name=\"" << name << "\" vertex=\"";
      bool first = true;
      for (double z : {-halfThickness, halfThickness})
        for (const Eigen::Vector2d& v : (*parts)[p]) {
          assets << (first ? "" : "  ") << vector3(v.x(), v.y(), z);
          first = false;
        }
      assets << "\"/>\n";
      polygonMeshes[k].push_back(name);
    }
  }

  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- PostureLab arm" << (scene.name.empty() ? "" : " of the scene \"" + xml::comment(scene.name) + "\"")
      << ": " << n << " links, hinge joints about z (relative angles q_i), gravity along -y. -->\n"
      << "<mujoco model=\"" << xml::attribute(scene.name.empty() ? std::string("posturelab-arm") : scene.name) << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option timestep=\"" << number(scene.simulation.dt) << "\" integrator=\""
      << (scene.simulation.integrator == IntegratorType::Rk4 ? "RK4" : "Euler") << "\" gravity=\""
      << vector3(0.0, -arm.gravity(), 0.0) << "\"/>\n";
  if (scene.plantModel.massScale != 1.0 || scene.plantModel.tipPayload != 0.0)
    out << "  <!-- The scene's plant_model (mass_scale " << number(scene.plantModel.massScale) << ", tip_payload "
        << number(scene.plantModel.tipPayload) << " kg) is not exported: this is the controller's model. -->\n";
  if (!polygonMeshes.empty() && assets.tellp() > 0) out << "  <asset>\n" << assets.str() << "  </asset>\n";
  out << "  <worldbody>\n";
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const Obstacle& obstacle = scene.obstacles[k];
    const std::string name = "obstacle_" + std::to_string(k + 1);
    if (!obstacle.name.empty()) out << "    <!-- " << name << ": " << xml::comment(obstacle.name) << " -->\n";
    const std::string common = "contype=\"0\" conaffinity=\"1\" rgba=\"0.55 0.55 0.6 1\"";
    if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) {
      out << "    <geom name=\"" << name << "\" type=\"cylinder\" pos=\""
          << vector3(circle->center.x(), circle->center.y(), 0.0) << "\" size=\"" << number(circle->radius) << ' '
          << number(halfThickness) << "\" " << common << "/>\n";
    } else if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
      out << "    <geom name=\"" << name << "\" type=\"box\" pos=\"" << vector3(box->center.x(), box->center.y(), 0.0)
          << "\" axisangle=\"0 0 1 " << number(box->angle) << "\" size=\""
          << vector3(box->size.x() / 2.0, box->size.y() / 2.0, halfThickness) << "\" " << common << "/>\n";
    } else {
      for (const std::string& mesh : polygonMeshes[k])
        out << "    <geom name=\"" << mesh << "\" type=\"mesh\" mesh=\"" << mesh << "\" " << common << "/>\n";
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::string indent(4 + 2 * static_cast<std::size_t>(i), ' ');
    const std::string id = std::to_string(i + 1);
    const Eigen::Vector2d origin = i == 0 ? scene.arm.base : Eigen::Vector2d(arm.lengths()[i - 1], 0.0);
    const double inertia = arm.inertias()[i];
    out << indent << "<body name=\"link_" << id << "\" pos=\"" << vector3(origin.x(), origin.y(), 0.0) << "\">\n"
        << indent << "  <joint name=\"joint_" << id << "\" type=\"hinge\" axis=\"0 0 1\" pos=\"0 0 0\" damping=\""
        << number(arm.frictions()[i]) << "\" armature=\"0\"/>\n"
        << indent << "  <inertial pos=\"" << vector3(arm.comOffsets()[i], 0.0, 0.0) << "\" mass=\""
        << number(arm.masses()[i]) << "\" diaginertia=\"" << vector3(inertia, inertia, inertia) << "\"/>\n"
        << indent << "  <geom name=\"link_" << id << "\" type=\"capsule\" fromto=\"0 0 0 "
        << vector3(arm.lengths()[i], 0.0, 0.0) << "\" size=\"" << number(width / 2.0)
        << "\" contype=\"1\" conaffinity=\"0\" rgba=\"0.25 0.45 0.8 1\"/>\n";
  }
  for (int i = n; i-- > 0;) out << std::string(4 + 2 * static_cast<std::size_t>(i), ' ') << "</body>\n";
  out << "  </worldbody>\n  <actuator>\n";
  for (int i = 0; i < n; ++i)
    out << "    <motor name=\"tau_" << i + 1 << "\" joint=\"joint_" << i + 1 << "\" gear=\"1\" ctrllimited=\"false\"/>\n";
  out << "  </actuator>\n</mujoco>\n";
  return out.str();
}

}  // namespace posturelab
