// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/simulation.hpp"

#include <chrono>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <ctime>
#include <memory>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "posturelab/control/controller.hpp"
#include "posturelab/model/scene_models.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/core/number_text.hpp"
#include "posturelab/sim/arm_pose.hpp"
#include "posturelab/sim/scene_stability.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "posturelab/sim/path_stability.hpp"
#include "posturelab/sim/stability_estimate.hpp"

namespace posturelab {
namespace {

/// The first joint (0-based) whose angle or speed is non-finite or beyond the runaway bounds,
/// or −1 when the state is fine.
int runawayJoint(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    // !(|x| ≤ bound) is also true for NaN.
    if (!(std::abs(q[i]) <= kRunawayJointAngle) || !(std::abs(qd[i]) <= kRunawayJointSpeed))
      return static_cast<int>(i);
  }
  return -1;
}

/// The obstacle's name for messages: its own, or "obstacle <k>" (1-based).
std::string obstacleName(const Scene& scene, int obstacle) {
  const auto index = static_cast<std::size_t>(obstacle);
  if (index < scene.obstacles.size() && !scene.obstacles[index].name.empty()) return scene.obstacles[index].name;
  return "obstacle " + std::to_string(obstacle + 1);
}

/// CPU time of the calling thread [s].
double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// λ = Jλ⁺ q, the posture of q [rad]: each of the three sums accumulated from joint 1 on, in
/// registers (Eigen's 3×n product and a plain loop both keep the sums in memory, a store and a
/// load per joint on the dependency chain). Same order of additions in each sum, so the same bits.
Posture postureOf(const Eigen::Matrix3Xd& pseudoInverse, const Eigen::VectorXd& q) {
  const double* column = pseudoInverse.data();  // column-major: column i = row i of (Jλ⁺)ᵀ
  const Eigen::Index n = q.size();
  assert(pseudoInverse.cols() == n);
  double alpha0 = 0.0;
#if defined(__SSE2__)
  __m128d a12 = _mm_setzero_pd();  // (a1, a2), one lane each
  for (Eigen::Index i = 0; i < n; ++i, column += 3) {
    a12 = _mm_add_pd(a12, _mm_mul_pd(_mm_loadu_pd(column), _mm_set1_pd(q[i])));
    alpha0 += column[2] * q[i];
  }
  alignas(16) double a[2];
  _mm_store_pd(a, a12);
  return Posture(a[0], a[1], alpha0);
#else
  double a1 = 0.0, a2 = 0.0;
  for (Eigen::Index i = 0; i < n; ++i, column += 3) {
    a1 += column[0] * q[i];
    a2 += column[1] * q[i];
    alpha0 += column[2] * q[i];
  }
  return Posture(a1, a2, alpha0);
#endif
}

int firstNonFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return static_cast<int>(i);
  return -1;
}

/// Stage "check": what a run is made of, validated before anything is built.
struct RunInputs {
  ArmModel model;       ///< the controller's model (τ_ff, computed torque)
  ArmModel plantModel;  ///< the simulated arm (Scene::plantArmModel)
  ControllerSettings gains;
  int steps = 0;        ///< N control steps
  double dt = 0.0;      ///< control step [s]
  std::optional<Eigen::VectorXd> torqueLimit;  ///< arm.torque_limit per joint [N·m]; nullopt: ideal motors
};

/// Validation, the memory budget, the two arm models and the gains; the first reason not to run.
Result<RunInputs> checkRunInputs(const Scene& scene, const SimulationOptions& options) {
  if (auto valid = validateScene(scene); !valid) return valid.failure();
  const TraceStorage storage = options.traceSink != nullptr ? TraceStorage::Streamed : TraceStorage::Memory;
  if (auto fits = checkRunMemory(estimateRunMemory(scene, 1, storage), options.memoryLimit); !fits) return fits.failure();
  auto models = buildSceneModels(scene);
  if (!models) return models.failure();
  auto torqueLimit = scene.torqueLimits();
  if (!torqueLimit) return torqueLimit.failure();
  return RunInputs{std::move(models->controller), std::move(models->plant), std::move(models->gains),
                   controlSteps(scene), scene.simulation.dt, std::move(torqueLimit).value()};
}

/// The plant a run drives: the caller's, or one its factory builds (owned by `owned`).
Result<Plant*> choosePlant(const Scene& scene, const RunInputs& inputs, const SimulationOptions& options,
                           std::unique_ptr<Plant>& owned) {
  Plant* plant = options.plant;
  if (plant == nullptr) {
    const PlantType type = options.plantType.value_or(scene.simulation.plant);
    auto built = options.makePlant ? options.makePlant(scene, type) : makeRigidPlantOnly(scene, type);
    if (!built) return built.failure();
    owned = std::move(built).value();
    plant = owned.get();
  }
  if (plant->links() != inputs.model.links())
    return fail("plant has " + std::to_string(plant->links()) + " links, the scene " +
                std::to_string(inputs.model.links()));
  if (options.feedforwardTable != nullptr &&
      (options.feedforwardTable->rows() < inputs.steps + 1 || options.feedforwardTable->dt() != inputs.dt))
    return fail("feedforward table does not match the scene (rows or dt)");
  return plant;
}

/// One run after its inputs are checked and its plant chosen: the stages prepare (the desired
/// trajectory, feedforward, controller and table, the start state), stability (the estimate at
/// the start and along the path), loop (the control steps, one trace row each) and finish
/// (status, summary, timing). The members are what the stages share; FeedforwardTorque refers to
/// the trajectory, so a run is built in place and never moved.
class RunStages {
 public:
  RunStages(const Scene& scene, const RunInputs& inputs, Plant& plant, ControllerType controllerType,
            const SimulationOptions& options, SimulationRun& run, DesiredTrajectory trajectory)
      : scene_(scene), inputs_(inputs), plant_(plant), options_(options), run_(run),
        n_(inputs.model.links()), trajectory_(std::move(trajectory)),
        feedforward_(inputs.model, trajectory_), controller_(inputs.model, controllerType, inputs.gains.kp, inputs.gains.kv),
        desired_(n_), pose_(n_) {}
  RunStages(const RunStages&) = delete;
  RunStages& operator=(const RunStages&) = delete;

  void prepare();
  void estimateStability();
  void loop();
  void finish();

 private:
  bool writeRow(int k);
  /// Clamps tau_ to ±torque_limit (when the scene has one), noting |τ_i|/limit_i before the
  /// clamp; returns the number of joints clamped.
  int saturate();
  void diverge(int k, int joint, const std::string& what);
  void noteStepContacts();
  void flushRows();

  const Scene& scene_;
  const RunInputs& inputs_;
  Plant& plant_;
  const SimulationOptions& options_;
  SimulationRun& run_;
  const int n_;
  const DesiredTrajectory trajectory_;
  FeedforwardTorque feedforward_;
  Controller controller_;
  double controlPeriod_ = 0.0;  ///< h = dt / k, the controller's period [s]
  std::optional<FeedforwardTable> ownTable_;
  const FeedforwardTable* table_ = nullptr;
  DesiredState desired_;
  ArmPose pose_;
  Eigen::VectorXd tauFf_, tau_;
  int saturatedJoints_ = 0;  ///< joints clamped at the row's control step
  bool collided_ = false;
  // Contacts: the row's, and the plant's strongest step (largest total normal force) since
  // the previous row (between rows the controller may step the plant several times).
  std::vector<ContactPoint> rowContacts_, stepContacts_;
  double stepForce_ = 0.0;
  // A streamed run hands each full block of rows to the sink: the summary gathers them first.
  TraceSummaryAccumulator summary_;
  int streamedRows_ = 0;
  // Time in the sink, not the run's: wall time kept in steady_clock ticks (integer), so that
  // simSeconds is one correctly rounded division and prints as few digits as it has.
  std::chrono::steady_clock::duration sinkTime_{};
  double sinkCpuSeconds_ = 0.0;
};

void RunStages::prepare() {
  run_.controller = controller_.type();
  run_.plant = plant_.type();
  run_.integrator = run_.plant == PlantType::Box2d ? IntegratorType::SemiImplicitEuler : scene_.simulation.integrator;
  run_.dt = inputs_.dt;
  run_.controlSubsteps =
      options_.controlSubsteps > 0 ? options_.controlSubsteps : automaticControlSubsteps(run_.plant, inputs_.dt);
  // The controller period h = dt / k: the sampled loop the estimate and the plant see.
  controlPeriod_ = inputs_.dt / run_.controlSubsteps;
  const int steps = inputs_.steps;
  run_.trace = Trace(n_, options_.traceSink != nullptr ? std::min(steps + 1, streamBlockRows(n_)) : steps + 1,
                     inputs_.torqueLimit.has_value());
  run_.duration = scene_.timing.duration;
  if (inputs_.torqueLimit) {
    run_.saturatedSteps = 0;
    run_.maxTorqueRatio = 0.0;
  }
  trajectory_.evaluate(0.0, desired_);

  // The rows of a fixed path, off-line: the caller's table, or one built here when it is small.
  table_ = options_.feedforwardTable;
  if (table_ == nullptr && options_.automaticTable && FeedforwardTable::bytes(n_, steps) <= kAutomaticTableBytes) {
    const auto begin = std::chrono::steady_clock::now();
    ownTable_.emplace(inputs_.model, trajectory_, inputs_.dt, steps);
    table_ = &*ownTable_;
    run_.tableSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }

  plant_.reset(desired_.q, desired_.qd);
  tauFf_ = Eigen::VectorXd::Zero(n_);
  tau_ = Eigen::VectorXd::Zero(n_);
  const std::size_t contactCapacity = static_cast<std::size_t>(n_) * 4 + 8;
  rowContacts_.reserve(contactCapacity);
  stepContacts_.reserve(contactCapacity);
  if (options_.traceSink == nullptr) run_.contacts.reserve(steps + 1);
}

void RunStages::estimateStability() {
  // At the start posture; plant model: the scene's, even when a plant override is given.
  StabilityProblem problem = startStabilityProblem(scene_, inputs_.plantModel, inputs_.model, inputs_.gains,
                                                   run_.controller, run_.plant, controlPeriod_, desired_);
  problem.control.cancel = options_.control.cancel;  // the path samples can take seconds at many substeps
  const auto stability = posturelab::estimateStability(problem);
  if (stability) {
    run_.spectralRadius = stability->spectralRadius;
    run_.stabilityLabel = stability->label;
    run_.stabilityNote = stability->warning;
  } else {
    run_.stabilityNote = stability.error();
  }
  // And along the path: the largest ρ over a few samples, named if it matters over the run.
  if (!stability || options_.pathStabilitySamples <= 0 || n_ > kMaxPathStabilityLinks) return;
  auto along = estimatePathStability(problem, trajectory_, inputs_.steps, options_.pathStabilitySamples);
  if (!along) return;
  run_.pathStability = *along;
  if (along->label == StabilityLabel::Unstable && along->growth >= kPathGrowthWarning &&
      run_.stabilityLabel != StabilityLabel::Unstable) {
    const std::string growth = along->growth >= 1e6 ? std::string("more than a million-fold")
                                                    : "about " + formatNumber(along->growth) + "-fold";
    run_.pathStabilityNote = "unstable along the path: spectral radius " + formatSpectralRadius(along->spectralRadius) +
                             " at t = " + formatNumber(along->time) + " s (errors can grow " + growth + " over the run)";
  }
}

void RunStages::flushRows() {
  const auto begin = std::chrono::steady_clock::now();
  const double beginCpu = threadCpuSeconds();
  for (int j = 0; j < run_.trace.rows(); ++j) summary_.add(run_.trace, j);
  options_.traceSink->write(run_.trace, streamedRows_);
  streamedRows_ += run_.trace.rows();
  run_.trace.clearRows();
  sinkCpuSeconds_ += threadCpuSeconds() - beginCpu;
  sinkTime_ += std::chrono::steady_clock::now() - begin;
}

void RunStages::noteStepContacts() {
  if (!plant_.reportsContacts()) return;
  const std::span<const ContactPoint> now = plant_.contacts();
  if (now.empty()) return;
  const double force = totalNormalForce(now);
  if (stepContacts_.empty() || force > stepForce_) {
    stepContacts_.assign(now.begin(), now.end());
    stepForce_ = force;
  }
}

void RunStages::diverge(int k, int joint, const std::string& what) {
  const double dt = inputs_.dt;
  RunOutcome& outcome = run_.outcome;
  outcome.status = RunStatus::Diverged;
  outcome.step = k;
  outcome.time = k * dt;
  outcome.joint = joint + 1;
  outcome.message = "diverged at step " + std::to_string(k) + " (t = " + formatNumber(k * dt) + " s): joint " +
                    std::to_string(joint + 1) + " " + what;
  if (run_.spectralRadius && run_.stabilityLabel == StabilityLabel::Unstable) {
    outcome.hint = "spectral radius " + formatSpectralRadius(*run_.spectralRadius) +
                   " > 1 at the start: the sampled loop amplifies errors every step; try a smaller dt, rk4 or other gains";
  } else if (run_.pathStability && run_.pathStability->label == StabilityLabel::Unstable) {
    outcome.hint = "the loop turns unstable along the path (spectral radius " +
                   formatSpectralRadius(run_.pathStability->spectralRadius) + " at t = " +
                   formatNumber(run_.pathStability->time) + " s); try a smaller dt, rk4 or other gains";
  } else {
    outcome.hint = "the linearized loop is " +
                   (run_.spectralRadius ? std::string(toString(run_.stabilityLabel)) + " at the start (spectral radius " +
                                              formatSpectralRadius(*run_.spectralRadius) + ")"
                                        : std::string("not estimated")) +
                   ", so the arm left its neighbourhood: check gains, dt and the plant model; try a smaller dt or rk4";
  }
}

/// Row k: the state at t = k·dt and the torque held from t, its contacts, the first collision's
/// message. Every column is written (no zeroing). Returns false when the run stops at this row
/// (a collision with stopAtCollision).
bool RunStages::writeRow(int k) {
  const double t = k * inputs_.dt;
  const Eigen::VectorXd& q = plant_.q();
  const Eigen::VectorXd& qd = plant_.qd();
  TraceSink* const sink = options_.traceSink;
  if (sink != nullptr && run_.trace.rows() == run_.trace.capacity()) flushRows();
  double* row = run_.trace.appendRowUnset();
  const Eigen::Matrix3Xd& pseudoInverse = trajectory_.postureMap().pseudoInverse();
  const Posture lambda = postureOf(pseudoInverse, q);
  // One forward kinematics for the tip error and the collision checks.
  computeArmPose(trajectory_.postureMap().linkLengths(), q, trajectory_.base(), pose_);
  const Eigen::Vector2d& tip = pose_.tip;
  row[kColT] = t;
  row[kColZ] = desired_.z;
  row[kColZdot] = desired_.zdot;
  row[kColZddot] = desired_.zddot;
  row[kColA1Des] = desired_.lambda[kA1];
  row[kColA2Des] = desired_.lambda[kA2];
  row[kColAlpha0Des] = desired_.lambda[kAlpha0];
  row[kColA1] = lambda[kA1];
  row[kColA2] = lambda[kA2];
  row[kColAlpha0] = lambda[kAlpha0];
  row[kColPostureError] = (desired_.lambda - lambda).norm();  // ‖η(z_d) − Jλ⁺q‖
  row[kColTipXDes] = desired_.tip.x();
  row[kColTipYDes] = desired_.tip.y();
  row[kColTipX] = tip.x();
  row[kColTipY] = tip.y();
  row[kColTipError] = (desired_.tip - tip).norm();
  // The joint groups, each a contiguous run of n columns.
  const Trace& trace = run_.trace;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::QDes, 0), n_) = desired_.q;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::QdotDes, 0), n_) = desired_.qd;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::QddotDes, 0), n_) = desired_.qdd;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::Q, 0), n_) = q;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::Qdot, 0), n_) = qd;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::TauFf, 0), n_) = tauFf_;
  Eigen::Map<Eigen::VectorXd>(row + trace.column(JointGroup::Tau, 0), n_) = tau_;
  row[trace.collisionColumn()] = 0.0;
  row[trace.contactForceColumn()] = 0.0;
  row[trace.contactLinksColumn()] = 0.0;
  if (trace.hasSaturationColumn()) row[trace.saturatedColumn()] = saturatedJoints_;
  // Contacts of row k: what the plant's solver held (Box2D), or else overlaps at q.
  rowContacts_.swap(stepContacts_);
  stepContacts_.clear();
  CollisionMonitor* const monitor = options_.collisions;
  const bool overlaps = monitor != nullptr && monitor->collidesAt(q, pose_.joints);
  if (overlaps && rowContacts_.empty()) monitor->contactsAt(q, pose_.joints, rowContacts_);
  if (sink == nullptr) run_.contacts.appendRow(rowContacts_);
  if (!overlaps && rowContacts_.empty()) return true;
  row[trace.collisionColumn()] = 1.0;
  row[trace.contactForceColumn()] = totalNormalForce(rowContacts_);
  row[trace.contactLinksColumn()] = std::max(overlaps ? 1 : 0, linksInContact(rowContacts_));
  if (!collided_) {
    collided_ = true;
    RunOutcome& outcome = run_.outcome;
    outcome.step = k;
    outcome.time = t;
    // The first collision is named once (this allocates; the rows after it do not).
    std::optional<Collision> overlap;
    if (overlaps) overlap = monitor->firstCollision(q);
    std::string how;
    if (plant_.reportsContacts() && !rowContacts_.empty()) {
      // The first contact from the base, the lowest obstacle of that link.
      const ContactPoint* first = &rowContacts_.front();
      for (const ContactPoint& c : rowContacts_)
        if (c.link < first->link || (c.link == first->link && c.obstacle < first->obstacle)) first = &c;
      overlap = Collision{first->link + 1, obstacleName(scene_, first->obstacle)};
      how = " (" + std::string(toString(run_.plant)) + " contact, normal force " +
            formatNumber(totalNormalForce(rowContacts_)) + " N)";
    }
    outcome.message = "collision at step " + std::to_string(k) + " (t = " + formatNumber(t) + " s): link " +
                      std::to_string(overlap->link) + " touches " + overlap->obstacle + how;
    outcome.collision = std::move(overlap);
  }
  return !options_.stopAtCollision;
}

int RunStages::saturate() {
  if (!inputs_.torqueLimit) return 0;
  const Eigen::VectorXd& limit = *inputs_.torqueLimit;
  int clamped = 0;
  double ratio = *run_.maxTorqueRatio;
  for (int i = 0; i < n_; ++i) {
    const double magnitude = std::abs(tau_[i]);
    ratio = std::max(ratio, magnitude / limit[i]);
    if (magnitude >= limit[i]) {
      tau_[i] = std::copysign(limit[i], tau_[i]);
      ++clamped;
    }
  }
  run_.maxTorqueRatio = ratio;
  return clamped;
}

void RunStages::loop() {
  const int steps = inputs_.steps;
  const double dt = inputs_.dt;
  const auto start = std::chrono::steady_clock::now();
  const double startCpu = threadCpuSeconds();
  for (int k = 0; k <= steps; ++k) {
    if (options_.control.cancelled()) {
      RunOutcome& outcome = run_.outcome;
      outcome.status = RunStatus::Cancelled;
      outcome.step = k;
      outcome.time = k * dt;
      outcome.message = "cancelled at step " + std::to_string(k);
      break;
    }
    const double t = k * dt;
    const Eigen::VectorXd& q = plant_.q();
    const Eigen::VectorXd& qd = plant_.qd();
    if (const int joint = runawayJoint(q, qd); joint >= 0) {
      const bool finite = std::isfinite(q[joint]) && std::isfinite(qd[joint]);
      diverge(k, joint, finite ? "ran away (|q| > 1e3 rad or |q̇| > 1e4 rad/s)" : "is not finite");
      break;
    }
    if (table_ != nullptr)
      table_->desired(k, desired_);
    else
      trajectory_.evaluate(t, desired_);
    if (controller_.usesFeedforward()) {
      if (table_ != nullptr)
        tauFf_ = table_->torque(k);
      else
        feedforward_.torque(desired_, tauFf_);
    }
    controller_.torque(desired_, tauFf_, q, qd, tau_);
    if (const int joint = firstNonFinite(tau_); joint >= 0) {
      diverge(k, joint, "torque is not finite");
      break;
    }
    saturatedJoints_ = saturate();
    if (saturatedJoints_ > 0) ++*run_.saturatedSteps;
    if (!writeRow(k)) break;
    if (k % kProgressInterval == 0) options_.control.report(k, steps);
    if (k == steps) break;
    plant_.step(tau_, controlPeriod_);
    noteStepContacts();
    // Between rows (k > 1 only): the controller at t + j·h, on-line feedforward, one plant step.
    for (int j = 1; j < run_.controlSubsteps; ++j) {
      trajectory_.evaluate(t + j * controlPeriod_, desired_);
      if (controller_.usesFeedforward()) feedforward_.torque(desired_, tauFf_);
      controller_.torque(desired_, tauFf_, plant_.q(), plant_.qd(), tau_);
      saturate();
      plant_.step(tau_, controlPeriod_);
      noteStepContacts();
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  run_.simCpuSeconds = threadCpuSeconds() - startCpu - sinkCpuSeconds_;
  // Integer nanoseconds over 1e9: 802258 ns gives 0.000802258, where subtracting two double
  // durations gave 0.0008022580000000001.
  const auto loopNanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start - sinkTime_);
  run_.simSeconds = static_cast<double>(loopNanoseconds.count()) / 1e9;
}

void RunStages::finish() {
  RunOutcome& outcome = run_.outcome;
  const int steps = inputs_.steps;
  if (outcome.status == RunStatus::Ok && collided_) outcome.status = RunStatus::Collision;
  run_.steps = outcome.status == RunStatus::Ok ||
                       (collided_ && !options_.stopAtCollision && outcome.status == RunStatus::Collision)
                   ? steps
                   : outcome.step;
  if (options_.traceSink != nullptr) {
    if (run_.trace.rows() > 0) flushRows();
    run_.summary = summary_.summary();
  } else {
    run_.summary = summarize(run_.trace);
  }
  if (run_.saturatedSteps && *run_.saturatedSteps > 0) {
    // The estimate linearizes the unclamped loop; a clamped torque is not that loop.
    const std::string note = "the stability estimate is of the unsaturated loop and does not hold while torques are at "
                             "their limits (" + std::to_string(*run_.saturatedSteps) + " of " +
                             std::to_string(run_.steps + 1) + " steps saturated)";
    run_.stabilityNote = run_.stabilityNote.empty() ? note : run_.stabilityNote + "; " + note;
  }
  options_.control.report(run_.steps, steps);
}

}  // namespace

int streamBlockRows(int links) {
  const auto columns = static_cast<std::uint64_t>(kTraceFixedColumns + kJointGroups * std::max(0, links) + kTraceContactColumns);
  const std::uint64_t rows = kStreamBlockBytes / (columns * sizeof(double));
  return static_cast<int>(std::clamp<std::uint64_t>(rows, 1, kStreamBlockRows));
}

int controlSteps(const Scene& scene) {
  const double ratio = scene.timing.duration / scene.simulation.dt;
  const auto steps = static_cast<long long>(std::llround(ratio));
  return static_cast<int>(std::max(1LL, steps));
}

int automaticControlSubsteps(PlantType plant, double dt) {
  if (plant != PlantType::Box2d) return 1;
  return std::max(1, static_cast<int>(std::ceil(dt / kBox2dControlPeriod - 1e-9)));
}

DesiredTrajectory makeDesiredTrajectory(const Scene& scene, const TimeScaling& timing) {
  return DesiredTrajectory(PostureJacobian(scene.linkLengths()),
                           PosturePath(scene.path.waypoints, scene.path.interpolation), timing, scene.arm.base);
}

DesiredTrajectory makeDesiredTrajectory(const Scene& scene) {
  // A time-optimal scene that cannot be retimed (refused before any run) falls back to its
  // closed form of the same duration.
  auto timing = sceneTimeScaling(scene);
  return makeDesiredTrajectory(scene, timing ? *timing
                                             : TimeScaling(scene.timing.profile, scene.timing.duration,
                                                           scene.timing.accelFraction));
}

namespace {

/// simulate() once the scene's timing is resolved: `scene.timing.duration` is the run's T and
/// `timing` its z(t) (retimed once for a time-optimal scene).
Result<SimulationRun> simulateTimed(const Scene& scene, const TimeScaling& timing, ControllerType controller,
                                    const SimulationOptions& options) {
  auto inputs = checkRunInputs(scene, options);
  if (!inputs) return inputs.failure();
  std::unique_ptr<Plant> ownedPlant;
  auto plant = choosePlant(scene, *inputs, options, ownedPlant);
  if (!plant) return plant.failure();
  SimulationRun run;
  RunStages stages(scene, *inputs, **plant, controller, options, run, makeDesiredTrajectory(scene, timing));
  stages.prepare();
  stages.estimateStability();
  stages.loop();
  stages.finish();
  return run;
}

}  // namespace

Result<SimulationRun> simulate(const Scene& scene, ControllerType controller, const SimulationOptions& options) {
  if (options.timing != nullptr) {
    // Resolved by the caller (once for all its runs): the run lasts that timing's T.
    Scene resolved = scene;
    resolved.timing.duration = options.timing->duration();
    return simulateTimed(resolved, *options.timing, controller, options);
  }
  if (scene.timing.profile != TimingProfile::TimeOptimal)
    return simulateTimed(scene, TimeScaling(scene.timing.profile, scene.timing.duration, scene.timing.accelFraction),
                         controller, options);
  // The run lasts the retimed T: retimed once, run as the scene that says so.
  if (auto valid = validateScene(scene); !valid) return valid.failure();
  auto retimed = retimeScene(scene);
  if (!retimed) return retimed.failure();
  Scene resolved = scene;
  resolved.timing.duration = retimed->duration;
  return simulateTimed(resolved, TimeScaling(retimed->timing), controller, options);
}

}  // namespace posturelab
