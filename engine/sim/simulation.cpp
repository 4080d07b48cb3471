// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/simulation.hpp"

#include <chrono>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <ctime>
#include <memory>
#include <sstream>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "engine/world/box2d_plant.hpp"
#include "engine/control/controller.hpp"
#include "engine/kinematics/forward_kinematics.hpp"
#include "engine/sim/arm_pose.hpp"
#include "engine/sim/rigid_plant.hpp"
#include "engine/sim/path_stability.hpp"
#include "engine/sim/stability_estimate.hpp"

namespace posturelab {
namespace {

std::string number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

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
/// registers. Eigen's 3×n product, and GCC's vectorisation of a plain loop, both kept the
/// (a1, a2) sums in a stack slot (a store and a load per joint on the dependency chain: 40 % of
/// simulate()'s own time in perf annotate). Same order of additions in each sum, so the same bits.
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

DesiredTrajectory makeDesiredTrajectory(const Scene& scene) {
  return DesiredTrajectory(PostureJacobian(scene.linkLengths()),
                           PosturePath(scene.path.waypoints, scene.path.interpolation),
                           TimeScaling(scene.timing.profile, scene.timing.duration,
                                       scene.timing.accelFraction),
                           scene.arm.base);
}

Result<SimulationRun> simulate(const Scene& scene, ControllerType controllerType,
                               const SimulationOptions& options) {
  if (auto valid = validateScene(scene); !valid) return fail(valid.error());
  const TraceStorage storage = options.traceSink != nullptr ? TraceStorage::Streamed : TraceStorage::Memory;
  if (auto fits = checkRunMemory(estimateRunMemory(scene, 1, storage), options.memoryLimit); !fits) return fail(fits.error());
  auto model = scene.armModel();
  if (!model) return fail(model.error());
  auto plantModel = scene.plantArmModel();
  if (!plantModel) return fail(plantModel.error());
  auto gains = scene.controllerSettings();
  if (!gains) return fail(gains.error());
  const int n = model->links();
  const int steps = controlSteps(scene);
  const double dt = scene.simulation.dt;

  // The plant: the caller's, or one built from the scene.
  std::unique_ptr<Plant> ownedPlant;
  Plant* plant = options.plant;
  if (plant == nullptr) {
    const PlantType type = options.plantType.value_or(scene.simulation.plant);
    if (type == PlantType::Box2d) {
      auto box2d = makeBox2dPlant(scene);
      if (!box2d) return fail(box2d.error());
      ownedPlant = std::move(box2d.value());
    } else {
      ownedPlant = std::make_unique<RigidPlant>(*plantModel, scene.simulation.integrator,
                                                scene.simulation.substeps);
    }
    plant = ownedPlant.get();
  }
  if (plant->links() != n)
    return fail("plant has " + std::to_string(plant->links()) + " links, the scene " +
                std::to_string(n));
  if (options.feedforwardTable != nullptr &&
      (options.feedforwardTable->rows() < steps + 1 || options.feedforwardTable->dt() != dt))
    return fail("feedforward table does not match the scene (rows or dt)");

  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  FeedforwardTorque feedforward(*model, trajectory);
  Controller controller(*model, controllerType, gains->kp, gains->kv);
  const Eigen::Matrix3Xd& pseudoInverse = trajectory.postureMap().pseudoInverse();
  const Eigen::VectorXd& lengths = trajectory.postureMap().linkLengths();

  SimulationRun run;
  run.controller = controllerType;
  run.plant = plant->type();
  run.integrator = run.plant == PlantType::Box2d ? IntegratorType::SemiImplicitEuler
                                                 : scene.simulation.integrator;
  run.dt = dt;
  run.controlSubsteps = options.controlSubsteps > 0 ? options.controlSubsteps
                        : run.plant == PlantType::Box2d
                            ? std::max(1, static_cast<int>(std::ceil(dt / kBox2dControlPeriod - 1e-9)))
                            : 1;
  // The controller period h = dt / k: the sampled loop the estimate and the plant see.
  const double controlPeriod = dt / run.controlSubsteps;
  TraceSink* const sink = options.traceSink;
  run.trace = Trace(n, sink != nullptr ? std::min(steps + 1, streamBlockRows(n)) : steps + 1);

  DesiredState desired(n);
  trajectory.evaluate(0.0, desired);
  ArmPose pose(n);

  // The rows of a fixed path, off-line: the caller's table, or one built here when it is small.
  std::optional<FeedforwardTable> ownTable;
  const FeedforwardTable* table = options.feedforwardTable;
  if (table == nullptr && options.automaticTable && FeedforwardTable::bytes(n, steps) <= kAutomaticTableBytes) {
    const auto begin = std::chrono::steady_clock::now();
    ownTable.emplace(*model, trajectory, dt, steps);
    table = &*ownTable;
    run.tableSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }

  // Stability of the sampled loop at the start posture (plant model: the scene's, even when a
  // plant override is given).
  StabilityProblem problem;
  problem.plant = &plantModel.value();
  problem.controller = &model.value();
  problem.posture = desired.q;
  problem.type = controllerType;
  problem.kp = gains->kp;
  problem.kv = gains->kv;
  problem.dt = controlPeriod;
  // Box2D steps semi-implicit Euler (velocity first), whatever the scene's integrator says.
  problem.integrator = run.plant == PlantType::Box2d ? IntegratorType::SemiImplicitEuler
                                                     : scene.simulation.integrator;
  problem.substeps = scene.simulation.substeps;
  problem.cancel = options.cancel;  // the path samples can take seconds at many substeps
  // At the start the desired trajectory is at rest (q̇_d = 0) with its first acceleration.
  problem.velocity = desired.qd;
  problem.acceleration = desired.qdd;
  const auto stability = estimateStability(problem);
  if (stability) {
    run.spectralRadius = stability->spectralRadius;
    run.stabilityLabel = stability->label;
    run.stabilityNote = stability->warning;
  } else {
    run.stabilityNote = stability.error();
  }
  // And along the path: the largest ρ over a few samples, named if it matters over the run.
  if (stability && options.pathStabilitySamples > 0 && n <= kMaxPathStabilityLinks) {
    auto along = estimatePathStability(problem, trajectory, steps, options.pathStabilitySamples);
    if (along) {
      run.pathStability = *along;
      if (along->label == StabilityLabel::Unstable && along->growth >= kPathGrowthWarning &&
          run.stabilityLabel != StabilityLabel::Unstable) {
        const std::string growth = along->growth >= 1e6 ? std::string("more than a million-fold")
                                                        : "about " + number(along->growth) + "-fold";
        const std::string note = "unstable along the path: spectral radius " +
                                 formatSpectralRadius(along->spectralRadius) + " at t = " + number(along->time) +
                                 " s (errors can grow " + growth + " over the run)";
        run.pathStabilityNote = note;
      }
    }
  }

  plant->reset(desired.q, desired.qd);
  Eigen::VectorXd tauFf = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  RunOutcome& outcome = run.outcome;
  bool collided = false;
  // Contacts: the row's, and the plant's strongest step (largest total normal force) since
  // the previous row (between rows the controller may step the plant several times).
  const std::size_t contactCapacity = static_cast<std::size_t>(n) * 4 + 8;
  std::vector<ContactPoint> rowContacts, stepContacts;
  rowContacts.reserve(contactCapacity);
  stepContacts.reserve(contactCapacity);
  double stepForce = 0.0;
  if (sink == nullptr) run.contacts.reserve(steps + 1);
  // A streamed run hands each full block of rows to the sink: the summary gathers them first.
  TraceSummaryAccumulator summary;
  int streamedRows = 0;
  // Time in the sink, not the run's: wall time kept in steady_clock ticks (integer), so that
  // simSeconds below is one correctly rounded division and prints as few digits as it has.
  std::chrono::steady_clock::duration sinkTime{};
  double sinkCpuSeconds = 0.0;
  auto flushRows = [&] {
    const auto begin = std::chrono::steady_clock::now();
    const double beginCpu = threadCpuSeconds();
    for (int j = 0; j < run.trace.rows(); ++j) summary.add(run.trace, j);
    sink->write(run.trace, streamedRows);
    streamedRows += run.trace.rows();
    run.trace.clearRows();
    sinkCpuSeconds += threadCpuSeconds() - beginCpu;
    sinkTime += std::chrono::steady_clock::now() - begin;
  };
  auto noteStepContacts = [&] {
    if (!plant->reportsContacts()) return;
    const std::span<const ContactPoint> now = plant->contacts();
    if (now.empty()) return;
    const double force = totalNormalForce(now);
    if (stepContacts.empty() || force > stepForce) {
      stepContacts.assign(now.begin(), now.end());
      stepForce = force;
    }
  };

  auto diverge = [&](int k, int joint, const std::string& what) {
    outcome.status = RunStatus::Diverged;
    outcome.step = k;
    outcome.time = k * dt;
    outcome.joint = joint + 1;
    outcome.message = "diverged at step " + std::to_string(k) + " (t = " + number(k * dt) +
                      " s): joint " + std::to_string(joint + 1) + " " + what;
    if (run.spectralRadius && run.stabilityLabel == StabilityLabel::Unstable) {
      outcome.hint = "spectral radius " + formatSpectralRadius(*run.spectralRadius) +
                     " > 1 at the start: the sampled loop amplifies errors every step; try a smaller dt, rk4 or other gains";
    } else if (run.pathStability && run.pathStability->label == StabilityLabel::Unstable) {
      outcome.hint = "the loop turns unstable along the path (spectral radius " +
                     formatSpectralRadius(run.pathStability->spectralRadius) + " at t = " +
                     number(run.pathStability->time) + " s); try a smaller dt, rk4 or other gains";
    } else {
      outcome.hint = "the linearized loop is " +
                     (run.spectralRadius ? std::string(toString(run.stabilityLabel)) + " at the start (spectral radius " +
                                               formatSpectralRadius(*run.spectralRadius) + ")"
                                         : std::string("not estimated")) +
                     ", so the arm left its neighbourhood: check gains, dt and the plant model; try a smaller dt or rk4";
    }
  };

  const auto start = std::chrono::steady_clock::now();
  const double startCpu = threadCpuSeconds();
  for (int k = 0; k <= steps; ++k) {
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
      outcome.status = RunStatus::Cancelled;
      outcome.step = k;
      outcome.time = k * dt;
      outcome.message = "cancelled at step " + std::to_string(k);
      break;
    }
    const double t = k * dt;
    const Eigen::VectorXd& q = plant->q();
    const Eigen::VectorXd& qd = plant->qd();
    if (const int joint = runawayJoint(q, qd); joint >= 0) {
      const bool finite = std::isfinite(q[joint]) && std::isfinite(qd[joint]);
      diverge(k, joint, finite ? "ran away (|q| > 1e3 rad or |q̇| > 1e4 rad/s)" : "is not finite");
      break;
    }
    if (table != nullptr)
      table->desired(k, desired);
    else
      trajectory.evaluate(t, desired);
    if (controller.usesFeedforward()) {
      if (table != nullptr)
        tauFf = table->torque(k);
      else
        feedforward.torque(desired, tauFf);
    }
    controller.torque(desired, tauFf, q, qd, tau);
    if (const int joint = firstNonFinite(tau); joint >= 0) {
      diverge(k, joint, "torque is not finite");
      break;
    }

    // Row k: the state at t and the torque held from t. Every column is written (no zeroing).
    if (sink != nullptr && run.trace.rows() == run.trace.capacity()) flushRows();
    double* row = run.trace.appendRowUnset();
    const Posture lambda = postureOf(pseudoInverse, q);
    // One forward kinematics for the tip error and the collision checks.
    computeArmPose(lengths, q, trajectory.base(), pose);
    const Eigen::Vector2d& tip = pose.tip;
    row[kColT] = t;
    row[kColZ] = desired.z;
    row[kColZdot] = desired.zdot;
    row[kColZddot] = desired.zddot;
    row[kColA1Des] = desired.lambda[kA1];
    row[kColA2Des] = desired.lambda[kA2];
    row[kColAlpha0Des] = desired.lambda[kAlpha0];
    row[kColA1] = lambda[kA1];
    row[kColA2] = lambda[kA2];
    row[kColAlpha0] = lambda[kAlpha0];
    row[kColPostureError] = (desired.lambda - lambda).norm();  // ‖η(z_d) − Jλ⁺q‖
    row[kColTipXDes] = desired.tip.x();
    row[kColTipYDes] = desired.tip.y();
    row[kColTipX] = tip.x();
    row[kColTipY] = tip.y();
    row[kColTipError] = (desired.tip - tip).norm();
    // The joint groups, each a contiguous run of n columns.
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::QDes, 0), n) = desired.q;
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::QdotDes, 0), n) = desired.qd;
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::QddotDes, 0), n) = desired.qdd;
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::Q, 0), n) = q;
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::Qdot, 0), n) = qd;
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::TauFf, 0), n) = tauFf;
    Eigen::Map<Eigen::VectorXd>(row + run.trace.column(JointGroup::Tau, 0), n) = tau;
    row[run.trace.collisionColumn()] = 0.0;
    row[run.trace.contactForceColumn()] = 0.0;
    row[run.trace.contactLinksColumn()] = 0.0;
    // Contacts of row k: what the plant's solver held (Box2D), or else overlaps at q.
    rowContacts.swap(stepContacts);
    stepContacts.clear();
    const bool overlaps = options.collisions != nullptr && options.collisions->collidesAt(q, pose.joints);
    if (overlaps && rowContacts.empty()) options.collisions->contactsAt(q, pose.joints, rowContacts);
    if (sink == nullptr) run.contacts.appendRow(rowContacts);
    if (overlaps || !rowContacts.empty()) {
      row[run.trace.collisionColumn()] = 1.0;
      row[run.trace.contactForceColumn()] = totalNormalForce(rowContacts);
      row[run.trace.contactLinksColumn()] = std::max(overlaps ? 1 : 0, linksInContact(rowContacts));
      if (!collided) {
        collided = true;
        outcome.step = k;
        outcome.time = t;
        // The first collision is named once (this allocates; the rows after it do not).
        std::optional<Collision> overlap;
        if (overlaps) overlap = options.collisions->firstCollision(q);
        std::string how;
        if (plant->reportsContacts() && !rowContacts.empty()) {
          // The first contact from the base, the lowest obstacle of that link.
          const ContactPoint* first = &rowContacts.front();
          for (const ContactPoint& c : rowContacts)
            if (c.link < first->link || (c.link == first->link && c.obstacle < first->obstacle)) first = &c;
          overlap = Collision{first->link + 1, obstacleName(scene, first->obstacle)};
          how = " (" + std::string(toString(run.plant)) + " contact, normal force " + number(totalNormalForce(rowContacts)) + " N)";
        }
        outcome.message = "collision at step " + std::to_string(k) + " (t = " + number(t) +
                          " s): link " + std::to_string(overlap->link) + " touches " +
                          overlap->obstacle + how;
        outcome.collision = std::move(overlap);
      }
      if (options.stopAtCollision) break;
    }
    if (options.progress && (k % kProgressInterval == 0)) options.progress(k, steps);
    if (k == steps) break;
    plant->step(tau, controlPeriod);
    noteStepContacts();
    // Between rows (k > 1 only): the controller at t + j·h, on-line feedforward, one plant step.
    for (int j = 1; j < run.controlSubsteps; ++j) {
      trajectory.evaluate(t + j * controlPeriod, desired);
      if (controller.usesFeedforward()) feedforward.torque(desired, tauFf);
      controller.torque(desired, tauFf, plant->q(), plant->qd(), tau);
      plant->step(tau, controlPeriod);
      noteStepContacts();
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  run.simCpuSeconds = threadCpuSeconds() - startCpu - sinkCpuSeconds;
  // Integer nanoseconds over 1e9: 802258 ns gives 0.000802258, where subtracting two double
  // durations gave 0.0008022580000000001.
  const auto loopNanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start - sinkTime);
  run.simSeconds = static_cast<double>(loopNanoseconds.count()) / 1e9;

  if (outcome.status == RunStatus::Ok && collided) outcome.status = RunStatus::Collision;
  run.steps = outcome.status == RunStatus::Ok || (collided && !options.stopAtCollision &&
                                                  outcome.status == RunStatus::Collision)
                  ? steps
                  : outcome.step;
  if (sink != nullptr) {
    if (run.trace.rows() > 0) flushRows();
    run.summary = summary.summary();
  } else {
    run.summary = summarize(run.trace);
  }
  if (options.progress) options.progress(run.steps, steps);
  return run;
}

}  // namespace posturelab
