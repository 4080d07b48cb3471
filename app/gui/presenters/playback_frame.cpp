// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/presenters/playback_frame.hpp"

#include <QCoreApplication>

#include "posturelab/kinematics/serpenoid_curve.hpp"
#include "widgets/trace_series.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::gui {

PlaybackFrameBuilder::PlaybackFrameBuilder(const Scene& scene, const SimulationRun& run,
                                           std::shared_ptr<const World> world, SerpenoidCurveCache* curves,
                                           const PlaybackFrameBuilder* sameMotion)
    : scene_(scene), run_(run), lengths_(scene.linkLengths()), world_(std::move(world)), curves_(curves) {
  if (sameMotion != nullptr && sameMotion->actualTrail_.size() == run.trace.rows()) {
    desiredTrail_ = sameMotion->desiredTrail_;
    actualTrail_ = sameMotion->actualTrail_;
  } else {
    desiredTrail_ = widgets::tipTrail(run.trace, true);
    actualTrail_ = widgets::tipTrail(run.trace, false);
  }
  if (!world_ && !scene.obstacles.empty()) {
    if (Result<World> built = World::fromScene(scene))
      world_ = std::make_shared<const World>(std::move(built).value());
  }
  if (world_) {
    workspace_ = std::make_unique<WorldWorkspace>(*world_);
    report_.emplace(world_->makeReport());
  }
}

int PlaybackFrameBuilder::rowAt(double t) const { return widgets::rowAt(run_.trace, t, run_.dt); }

widgets::WorkspaceFrame PlaybackFrameBuilder::frameAt(double t, const widgets::WorkspaceFrame& base) {
  widgets::WorkspaceFrame frame;
  frame.obstacles = base.obstacles;
  frame.linkWidth = base.linkWidth;
  fillFrame(t, frame);
  return frame;
}

int PlaybackFrameBuilder::fillFrame(double t, widgets::WorkspaceFrame& frame) {
  const Trace& trace = run_.trace;
  if (trace.rows() == 0) return -1;
  const int row = rowAt(t);
  const Eigen::Vector2d& origin = scene_.arm.base;
  frame.actualArm = widgets::armJoints(trace, row, JointGroup::Q, lengths_, origin);
  frame.desiredArm = widgets::armJoints(trace, row, JointGroup::QDes, lengths_, origin);
  frame.desiredTrail = desiredTrail_;
  frame.actualTrail = actualTrail_;
  frame.trailShownCount = row + 1;

  const double* values = trace.row(row);
  const Posture desired(values[kColA1Des], values[kColA2Des], values[kColAlpha0Des]);
  const double length = lengths_.sum();
  const bool cached = curves_ != nullptr && !curves_->points.isEmpty() && curves_->posture == desired &&
                      curves_->length == length && curves_->origin == origin;
  if (cached) {
    frame.curve = curves_->points;
  } else {
    frame.curve.clear();
    frame.curve.reserve(kPlaybackCurveSamples);
    for (const Eigen::Vector2d& p : sampleSerpenoid(desired, length, kPlaybackCurveSamples))
      frame.curve.push_back(QPointF(p.x() + origin.x(), p.y() + origin.y()));
    if (curves_ != nullptr) *curves_ = {desired, length, origin, frame.curve};
  }

  frame.contactObstacles.clear();
  frame.contactLinks.clear();
  frame.contactPoints.clear();
  if (run_.contacts.rows() == trace.rows()) {
    // What the run recorded: Box2D's contacts with their forces, or the rigid arm's overlaps.
    for (const ContactPoint& c : run_.contacts.row(row)) {
      if (!frame.contactObstacles.contains(c.obstacle)) frame.contactObstacles.push_back(c.obstacle);
      if (!frame.contactLinks.contains(c.link)) frame.contactLinks.push_back(c.link);
      frame.contactPoints.push_back(
          {QPointF(c.point.x(), c.point.y()), QPointF(c.normal.x(), c.normal.y()), c.normalForce});
    }
    // One arrow scale for the run: its largest force 6 cm long.
    if (run_.summary.maxContactForce > 0.0) frame.contactArrowScale = 0.06 / run_.summary.maxContactForce;
  } else if (world_ && workspace_ && report_) {
    Eigen::VectorXd q(trace.links());
    for (int i = 0; i < trace.links(); ++i) q[i] = values[trace.column(JointGroup::Q, i)];
    world_->query(q, *workspace_, *report_);
    for (const ObstacleContact& contact : report_->obstacleContacts) {
      if (!frame.contactObstacles.contains(contact.obstacle)) frame.contactObstacles.push_back(contact.obstacle);
      if (!frame.contactLinks.contains(contact.link)) frame.contactLinks.push_back(contact.link);
    }
  }
  const std::string_view controller = displayName(run_.controller);
  frame.overlayText = QCoreApplication::translate("posturelab::gui::PlaybackFrame", "t = %1 s · %2")
                          .arg(values[kColT], 0, 'f', 3)
                          .arg(widgets::displayText(controller));
  return row;
}

}  // namespace posturelab::gui
