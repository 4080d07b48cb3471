// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One headless run of a scene under one controller: desired trajectory (11), feedforward
/// torque (13)(14), control law, plant, integrator, trace, summary and the stability estimate.
/// Fronts run scenes through runScene (engine/run/run_scene.hpp), which calls simulate() once per
/// controller with the scene's collision monitor and a plant factory that knows Box2D.
///
/// The run is a chain of named stages (engine/sim/simulation.cpp): check (validation, memory
/// budget, models, gains) → plant (the caller's, or the factory's) → prepare (trajectory,
/// feedforward, controller, the off-line table, the start state) → stability (the estimate at
/// the start and along the path) → loop (one trace row per control step) → finish (status,
/// summary, timing).
///
/// The run starts on the path at rest as the path does: q(0) = q_d(0), q̇(0) = q̇_d(0). Each
/// control step k = 0 … N−1 (N = round(T/dt)) evaluates the desired state at t = k·dt, reads
/// the plant's state, computes τ, writes trace row k and lets the plant advance by dt with τ
/// held. Row N is the final state (see engine/sim/trace.hpp).
///
/// Divergence: the run stops at the first step whose state is non-finite or runs away
/// (|q_i| > kRunawayJointAngle or |q̇_i| > kRunawayJointSpeed, or a non-finite torque), with
/// status diverged, the step, time, joint and a hint based on the stability estimate. The bad
/// state is not written: every value in the trace is finite.
///
/// Contacts: on a plant that reports them (Box2D) a row's contacts are those of the plant step
/// with the largest total normal force since the previous row (the row's state is where those
/// forces left the arm); otherwise the CollisionMonitor's overlaps at the row's q. Either marks
/// the row's collision column, fills contact_force and contact_links, goes into
/// SimulationRun::contacts, and the first one makes the status collision with a message naming
/// the link, the obstacle and the time.

#include <functional>
#include <optional>
#include <string>

#include "posturelab/core/run_control.hpp"
#include "posturelab/plant/collision_monitor.hpp"
#include "posturelab/plant/contact.hpp"
#include "posturelab/sim/path_stability.hpp"
#include "posturelab/sim/stability_estimate.hpp"
#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/control/feedforward_torque.hpp"
#include "posturelab/plant/plant.hpp"
#include "posturelab/plant/plant_factory.hpp"
#include "posturelab/sim/run_memory.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/sim/trace.hpp"

namespace posturelab {

/// A joint angle beyond this [rad] (≈ 160 turns) is a runaway state.
inline constexpr double kRunawayJointAngle = 1e3;
/// A joint speed beyond this [rad/s] is a runaway state (the paper's motion peaks near 1 rad/s).
inline constexpr double kRunawayJointSpeed = 1e4;

/// How to run, beyond what the scene says. Everything is optional.
struct SimulationOptions {
  /// Use this plant instead of building one from the scene (e.g. a Box2D plant). It must have
  /// the scene's number of links; simulate() resets it to the start state. Not owned.
  Plant* plant = nullptr;
  /// Override the scene's `simulation.plant` choice when no `plant` is given (a Box2D plant's
  /// stability estimate uses semi-implicit Euler, which is how Box2D steps).
  std::optional<PlantType> plantType;
  /// Builds the plant of that kind when no `plant` is given; empty: makeRigidPlantOnly (the
  /// rigid plant; runScene gives makeScenePlant, which also builds the Box2D plant).
  PlantFactory makePlant;
  /// Cancel: checked once per control step; when set, the run stops with status cancelled.
  /// Progress: (control step, total steps) every kProgressInterval steps and at the end, from
  /// the thread that runs simulate.
  RunControl control;
  /// Asked once per trace row for overlaps; a collision marks that row's `collision` column
  /// with 1. A plant that reports contacts (Box2D, Plant::reportsContacts) marks its rows
  /// itself, with or without a monitor: what its solver held is the contact.
  CollisionMonitor* collisions = nullptr;
  /// Stop the run at the first collision (status collision); otherwise the run goes on and the
  /// status is collision at the end if any row collided.
  bool stopAtCollision = false;
  /// τ_ff and the desired states precomputed off-line for exactly this scene (rows ≥ N + 1,
  /// same dt, the scene's path, timing and controller model): the run reads its rows instead of
  /// evaluating them. Shared by runs of the same path (runScene builds one for all controllers).
  const FeedforwardTable* feedforwardTable = nullptr;
  /// The scene's z(t) resolved once by the caller (sceneTimeScaling, engine/sim/scene_timing.hpp):
  /// for a time-optimal scene its retimed table, whose duration is the run's T. runScene resolves
  /// it once for the feedforward table and every controller. nullptr: simulate resolves it
  /// (retiming a time-optimal path). Not owned.
  const TimeScaling* timing = nullptr;
  /// Without a feedforwardTable, build one before the loop when it takes at most
  /// kAutomaticTableBytes (the path is fixed for the whole run, so every row is known up
  /// front); the rows are the same numbers either way. false: evaluate every row on-line.
  bool automaticTable = true;
  /// Controller evaluations per control step (the controller runs at dt / k between trace
  /// rows, one plant step each). 0 = automatic: 1 on the rigid plant; on the Box2D plant
  /// k = ⌈dt / kBox2dControlPeriod⌉, because Box2D's first-order, iterative stepping tracks the
  /// exact dynamics only when the controller runs at its step rate (engine/world/box2d_plant.hpp:
  /// at the paper's 5 ms every controller ends ≈ 1 rad off; at 1 ms feedforward stays within
  /// ≈ 2e-5 rad). The trace keeps one row per control step dt either way.
  int controlSubsteps = 0;
  /// Samples of the stability estimate along the path beyond the start (path_stability.hpp);
  /// 0: only the start.
  int pathStabilitySamples = kPathStabilitySamples;
  /// Stream the trace: rows go to this sink in blocks of streamBlockRows(n) as the run makes
  /// them, and only one block is held (memory does not grow with the number of steps). The
  /// summary is gathered row by row (the same numbers); SimulationRun::trace is left empty and
  /// SimulationRun::contacts is not kept. The time the sink takes is not in simSeconds. Not owned.
  TraceSink* traceSink = nullptr;
  /// The run is refused before anything is allocated when its estimate
  /// (engine/sim/run_memory.hpp) exceeds this [bytes].
  std::uint64_t memoryLimit = kDefaultMemoryLimit;
};

/// The largest table simulate() builds by itself (SimulationOptions::automaticTable) [bytes]:
/// a bound that does not grow with the number of steps (a longer run evaluates on-line).
inline constexpr std::uint64_t kAutomaticTableBytes = std::uint64_t{64} << 20;

/// The controller period the Box2D plant is run at when controlSubsteps is automatic [s].
inline constexpr double kBox2dControlPeriod = 0.001;

/// Rows a streamed run holds before it hands them to its TraceSink (at most).
inline constexpr int kStreamBlockRows = 256;
/// Bytes a streamed run's block of rows holds at most, unless one row alone is larger [bytes].
inline constexpr std::uint64_t kStreamBlockBytes = std::uint64_t{4} << 20;
/// The rows of a streamed run's block for an n-link arm: kStreamBlockRows, fewer when they would
/// exceed kStreamBlockBytes (≥ 1), so that the block stays in cache and O(n) for long arms.
int streamBlockRows(int links);

/// Progress is reported every this many control steps.
inline constexpr int kProgressInterval = 256;

/// Everything one run produces.
struct SimulationRun {
  ControllerType controller = ControllerType::Feedforward;
  PlantType plant = PlantType::Rigid;  ///< the plant the run was driven on
  IntegratorType integrator = IntegratorType::Euler;  ///< the scene's; semi-implicit for box2d
  double dt = 0.0;            ///< control step [s] (one trace row each)
  int controlSubsteps = 1;    ///< controller evaluations per control step (SimulationOptions)
  int steps = 0;              ///< control steps taken (N when ok; the stopping step otherwise)
  /// Every row (empty when the run streamed its rows to SimulationOptions::traceSink).
  Trace trace;
  /// Every row's contact points (what the trace's contact columns sum up), for drawing.
  ContactLog contacts;
  TraceSummary summary;
  RunOutcome outcome;
  /// ρ of the real one-step map at the start of the desired trajectory
  /// (engine/sim/stability_estimate.hpp); empty when not estimated (arm too large), see stabilityNote.
  std::optional<double> spectralRadius;
  /// The label of spectralRadius (stable, marginal, unstable).
  StabilityLabel stabilityLabel = StabilityLabel::Stable;
  /// The largest ρ along the path and where (engine/sim/path_stability.hpp); empty when not
  /// estimated (no start estimate, n > kMaxPathStabilityLinks, or no samples asked for).
  std::optional<PathStability> pathStability;
  /// The start estimate's warning (unstable), or why there is no estimate; empty otherwise.
  std::string stabilityNote;
  /// The warning of the estimate along the path: unstable there with an error growth ρ^N of at
  /// least kPathGrowthWarning over the run (and not already unstable at the start); empty otherwise.
  std::string pathStabilityNote;
  double simSeconds = 0.0;    ///< wall time of the step loop alone [s] (steady_clock)
  /// CPU time of the calling thread over the same loop [s] (what a benchmark on a shared
  /// machine compares: it does not count the time other processes held the core).
  double simCpuSeconds = 0.0;
  /// Wall time spent before the loop building the automatic FeedforwardTable [s] (0 when one
  /// was given or none was built): the off-line part of the run, not in simSeconds.
  double tableSeconds = 0.0;
  /// The run's duration T [s]: timing.duration, the retimed T for a time-optimal scene.
  double duration = 0.0;
  /// Scenes with arm.torque_limit only: control steps (rows) with at least one joint clamped
  /// to its limit, and max over the run of |τ_i| / limit_i before clamping.
  std::optional<int> saturatedSteps;
  std::optional<double> maxTorqueRatio;
};

/// N = round(T/dt) control steps of the scene (at least 1).
int controlSteps(const Scene& scene);
/// Controller evaluations per control step of dt [s] when SimulationOptions::controlSubsteps is
/// automatic: 1 on the rigid plant, k = ⌈dt / kBox2dControlPeriod⌉ on the Box2D plant.
int automaticControlSubsteps(PlantType plant, double dt);
/// The scene's desired trajectory: its arm's Jλ, its path, its time scaling and base.
DesiredTrajectory makeDesiredTrajectory(const Scene& scene);
/// The same with the scene's time scaling `timing` resolved already (no retiming).
DesiredTrajectory makeDesiredTrajectory(const Scene& scene, const TimeScaling& timing);

/// Runs the scene under `controller`. Fails (nothing run) on an invalid scene, gains of the
/// wrong size, an unavailable plant or a plant override of the wrong size.
Result<SimulationRun> simulate(const Scene& scene, ControllerType controller,
                               const SimulationOptions& options = {});

}  // namespace posturelab
