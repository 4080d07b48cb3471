// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/tip_path_tool.hpp"

#include <new>

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QUndoCommand>
#include <QUndoStack>

#include "app/gui/document/scene_document.hpp"
#include "app/gui/runners/job_progress_dialog.hpp"
#include "posturelab/core/plane_math.hpp"
#include "posturelab/model/scene.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {
namespace {

/// QUndoCommand::id of the tip path edits (merging the results of one point drag).
constexpr int kTipPathCommandId = 0x7470;

/// Replaces the posture path by a tracked one; the results of one drag (same non-zero id) merge.
class TipPathCommand : public QUndoCommand {
 public:
  TipPathCommand(SceneDocument* document, std::vector<Posture> waypoints, PathInterpolation interpolation, int dragId)
      : QUndoCommand(QObject::tr("Draw tip path")),
        document_(document),
        before_(document->scene().path.waypoints),
        after_(std::move(waypoints)),
        interpolationBefore_(document->scene().path.interpolation),
        interpolationAfter_(interpolation),
        dragId_(dragId) {}
  int id() const override { return kTipPathCommandId; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const TipPathCommand*>(other);
    if (dragId_ == 0 || next->dragId_ != dragId_) return false;
    after_ = next->after_;
    interpolationAfter_ = next->interpolationAfter_;
    return true;
  }
  void undo() override { apply(before_, interpolationBefore_); }
  void redo() override { apply(after_, interpolationAfter_); }

 private:
  void apply(const std::vector<Posture>& waypoints, PathInterpolation interpolation) {
    Scene scene = document_->scene();
    scene.path.waypoints = waypoints;
    scene.path.interpolation = interpolation;
    document_->replaceScene(scene, SceneChange::Path);
  }
  SceneDocument* document_;
  std::vector<Posture> before_, after_;
  PathInterpolation interpolationBefore_, interpolationAfter_;
  int dragId_;
};

void simplifyRange(const std::vector<Eigen::Vector2d>& stroke, std::size_t first, std::size_t last, double tolerance,
                   std::vector<char>& keep) {
  if (last <= first + 1) return;
  double worst = -1.0;
  std::size_t index = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = distanceToSegment(stroke[i], stroke[first], stroke[last]);
    if (d > worst) {
      worst = d;
      index = i;
    }
  }
  if (worst <= tolerance) return;
  keep[index] = 1;
  simplifyRange(stroke, first, index, tolerance, keep);
  simplifyRange(stroke, index, last, tolerance, keep);
}

Eigen::Vector2d toEigen(const QPointF& p) { return {p.x(), p.y()}; }

}  // namespace

std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& stroke, double tolerance) {
  if (stroke.size() <= 2) return stroke;
  std::vector<char> keep(stroke.size(), 0);
  keep.front() = keep.back() = 1;
  simplifyRange(stroke, 0, stroke.size() - 1, tolerance, keep);
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t i = 0; i < stroke.size(); ++i)
    if (keep[i] && (kept.empty() || (stroke[i] - kept.back()).norm() > 0.0)) kept.push_back(stroke[i]);
  return kept;
}

TipPathTool::TipPathTool(SceneDocument* document, widgets::WorkspaceView* workspace, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), workspace_(workspace), dialogParent_(dialogParent), job_(0) {
  draw_ = new QAction(tr("Draw &tip path"), this);
  draw_->setObjectName("drawTipPathAction");
  draw_->setCheckable(true);
  draw_->setShortcut(QKeySequence(tr("Ctrl+T")));
  draw_->setStatusTip(tr("Click points (or drag freehand) in the workspace: the arm finds postures "
                         "whose tip follows them, α0 chosen for the most room"));
  connect(draw_, &QAction::toggled, this, &TipPathTool::setDrawMode);
  // A different scene: the drawn path belonged to the old one.
  connect(document_, &SceneDocument::sceneReplaced, this, [this] {
    if (isRunning()) cancel();
    points_.clear();
    failed_ = false;
    showPoints();
  });
  // Another edit replaced the path the drawn points were tracked into: they no longer describe it.
  connect(document_, &SceneDocument::sceneChanged, this, [this](SceneChanges what) {
    if (!(what & SceneChange::Path) || points_.empty() || isRunning()) return;
    if (document_->scene().path.waypoints == applied_) return;
    points_.clear();
    failed_ = false;
    showPoints();
  });
}

TipPathTool::~TipPathTool() = default;  // job_ cancels and waits for its worker

void TipPathTool::cancel() {
  // A request not started yet is dropped without a delivery: say so here. A running one
  // delivers, cancelled, and finish() says so.
  if (job_.cancel() == DebouncedJob::Cancelled::Request) reportCancelled();
}

void TipPathTool::reportCancelled() {
  if (progress_) progress_->finish();
  progress_.reset();
  emit trackingFinished(false, tr("Draw tip path: cancelled"));
}

void TipPathTool::setDrawMode(bool on) {
  if (on) {
    workspace_->installEventFilter(this);
    workspace_->setCursor(Qt::CrossCursor);
    workspace_->setFocus();
    emit trackingFinished(false, tr("Click tip points in the workspace or drag freehand; drag a point to move "
                                    "it; Backspace removes the last, Escape leaves the tool"));
  } else {
    workspace_->removeEventFilter(this);
    workspace_->unsetCursor();
    gesture_ = Gesture{};
  }
}

void TipPathTool::setPoints(std::vector<Eigen::Vector2d> points) {
  points_ = std::move(points);
  dragId_ = 0;
  pointsChanged();
}

int TipPathTool::pointNear(const QPointF& pixel) const {
  int best = -1;
  double bestDistance = kPointGrabPixels;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const QPointF p = workspace_->mapFromWorld(QPointF(points_[i].x(), points_[i].y()));
    const double d = QLineF(p, pixel).length();
    if (d <= bestDistance) {
      bestDistance = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool TipPathTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != workspace_) return QObject::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::KeyPress: {
      const int key = static_cast<QKeyEvent*>(event)->key();
      if (key == Qt::Key_Escape) {
        draw_->setChecked(false);
        return true;
      }
      if (key == Qt::Key_Backspace && !points_.empty()) {
        points_.pop_back();
        dragId_ = 0;
        pointsChanged();
        return true;
      }
      if (key == Qt::Key_Delete) {
        points_.clear();
        dragId_ = 0;
        pointsChanged();
        return true;
      }
      return key == Qt::Key_Backspace;
    }
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return false;
      gesture_ = Gesture{};
      gesture_.active = true;
      gesture_.pressPixel = mouse->position();
      gesture_.point = pointNear(mouse->position());
      if (gesture_.point >= 0) dragId_ = nextDragId_++;
      gesture_.stroke.push_back(toEigen(workspace_->mapToWorld(mouse->position())));
      return true;
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (!gesture_.active) return false;
      const Eigen::Vector2d world = toEigen(workspace_->mapToWorld(mouse->position()));
      if (gesture_.point >= 0) {
        points_[static_cast<std::size_t>(gesture_.point)] = world;
        pointsChanged();
        return true;
      }
      if (!gesture_.freehand && QLineF(gesture_.pressPixel, mouse->position()).length() > kFreehandPixels)
        gesture_.freehand = true;
      if (gesture_.freehand) {
        gesture_.stroke.push_back(world);
        std::vector<Eigen::Vector2d> preview = points_;
        preview.insert(preview.end(), gesture_.stroke.begin(), gesture_.stroke.end());
        QVector<QPointF> shown;
        for (const auto& p : preview) shown.push_back(QPointF(p.x(), p.y()));
        workspace_->setDrawnTipPath(shown, false);
      }
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || !gesture_.active) return false;
      const Gesture gesture = gesture_;
      gesture_ = Gesture{};
      if (gesture.point >= 0) {
        points_[static_cast<std::size_t>(gesture.point)] = toEigen(workspace_->mapToWorld(mouse->position()));
      } else if (gesture.freehand) {
        std::vector<Eigen::Vector2d> stroke = gesture.stroke;
        stroke.push_back(toEigen(workspace_->mapToWorld(mouse->position())));
        const double tolerance = kSimplifyPixels / workspace_->pixelsPerMetre();
        for (const Eigen::Vector2d& p : simplifyPolyline(stroke, tolerance))
          if (points_.empty() || (p - points_.back()).norm() > 0.0) points_.push_back(p);
        dragId_ = 0;
      } else {
        const Eigen::Vector2d p = toEigen(workspace_->mapToWorld(mouse->position()));
        if (points_.empty() || (p - points_.back()).norm() > 0.0) points_.push_back(p);
        dragId_ = 0;
      }
      pointsChanged();
      return true;
    }
    case QEvent::MouseButtonDblClick:
      return static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton;
    default:
      return false;
  }
}

void TipPathTool::showPoints() {
  QVector<QPointF> shown;
  shown.reserve(static_cast<qsizetype>(points_.size()));
  for (const auto& p : points_) shown.push_back(QPointF(p.x(), p.y()));
  workspace_->setDrawnTipPath(shown, failed_);
}

void TipPathTool::pointsChanged() {
  failed_ = false;
  showPoints();
  if (points_.size() < 2) {
    if (isRunning()) cancel();
    return;
  }
  start();  // supersedes a tracking under way: its result would be stale
}

void TipPathTool::start() {
  TipPathRequest request = settings_;
  request.points = points_;
  if (!progress_) {
    // Non-modal: drawing and dragging go on while it runs.
    progress_ = std::make_unique<JobProgressDialog>(dialogParent_, tr("Draw tip path"),
                                                    tr("Finding postures whose tip follows the drawn path…"),
                                                    Qt::NonModal);
    connect(progress_.get(), &JobProgressDialog::cancelRequested, this, &TipPathTool::cancel);
    connect(&job_, &DebouncedJob::progress, progress_.get(), &JobProgressDialog::setProgress);
  } else {
    progress_->restart();
  }
  job_.request([this, scene = document_->scene(), request, dragId = dragId_](
                   const JobContext& context) mutable -> std::function<void()> {
    request.control = context.control;
    std::shared_ptr<const Result<TipPathResult>> result;
    // Out of memory on the worker (a big arm) is a failed track, never std::terminate.
    try {
      result = std::make_shared<const Result<TipPathResult>>(trackTipPath(scene, request));
    } catch (const std::bad_alloc&) {
      result = std::make_shared<const Result<TipPathResult>>(fail(FailureKind::Memory, "track-tip: out of memory"));
    }
    return [this, result, cancelled = context.control.cancelled(), dragId] { finish(*result, cancelled, dragId); };
  });
}

void TipPathTool::finish(const Result<TipPathResult>& result, bool cancelled, int dragId) {
  if (cancelled || points_.size() < 2) {
    // Cancelled, or the points (or the scene) went away meanwhile: nothing to apply.
    reportCancelled();
    return;
  }
  if (progress_) progress_->finish();
  progress_.reset();
  if (!result.ok()) {
    failed_ = true;
    showPoints();
    emit trackingFinished(false, QString::fromStdString(result.error()));
    return;
  }
  const TipPathResult& tracked = result.value();
  failed_ = false;
  showPoints();
  applied_ = tracked.waypoints;
  document_->undoStack()->push(new TipPathCommand(document_, tracked.waypoints, tracked.interpolation, dragId));
  QString message = tr("Tip path: %1 points, %2 waypoints in %3 ms, min clearance %4 m, α0 %5…%6 rad")
                        .arg(points_.size())
                        .arg(tracked.waypoints.size())
                        .arg(1e3 * tracked.planSeconds, 0, 'f', 0)
                        .arg(tracked.minClearance, 0, 'f', 4)
                        .arg(tracked.alpha0Range.lo, 0, 'f', 2)
                        .arg(tracked.alpha0Range.hi, 0, 'f', 2);
  if (!tracked.branchChanges.empty())
    message += tr("; the branch of a1 changes %1 time(s), first on segment %2")
                   .arg(tracked.branchChanges.size())
                   .arg(tracked.branchChanges.front().segment + 1);
  emit trackingFinished(true, message);
}

}  // namespace posturelab::gui
