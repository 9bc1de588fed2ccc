// The one run loop. A run is a Simulation stepped at its fixed time step, a TargetSource that
// gives the servo targets before every step, and RunObservers that look at the simulation after
// every step. Open-loop playback (key-frames, or the noisy linear transitions of Sec. III-C),
// graph recording (Sec. II-A: key-frames + the recorder as an observer) and graph replay
// (Sec. II-B: the graph player as the source) are this loop with different parts; so are the
// app's simulation thread (its hook is an observer) and the benchmarks. A new kind of run adds
// a small source or observer, never another copy of the loop (STYLE.md, 8).
//
//   build Simulation(robot, condition, config, q0, rpy); settle (targets q0)
//   sim.start_motion_clock(); source.begin(sim); observer.begin(sim) for each, in order
//   for step = 0 .. steps-1:
//     sim.set_servo_targets(source.targets(sim, step)); sim.step()
//     observer.after_step(sim, step + 1) for each, in order; any false: stop after this step
//   observer.finish(sim) for each, in order   (not after a SimulationError: the state is void)
//
// A SimulationError (a blow-up) ends the run with ok = false and its message; it never
// escapes. Other exceptions (bad arguments, a source's invariant) do.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>

#include "core/robot/robot_model.h"
#include "core/sim/condition.h"
#include "core/sim/simulation.h"

namespace sg {

// Seconds the robot holds its start posture before the motion's clock starts: it is placed
// just clear of the ground and must come to rest on it first.
constexpr double kSettleTime = 1.0;

class TargetSource {
 public:
  virtual ~TargetSource() = default;
  // Once, after settling, before the first step.
  virtual void begin(const Simulation& sim) { (void)sim; }
  // The servo targets for step `step` (0-based: the step from motion time step * dt to
  // (step + 1) * dt), with the simulation as the previous step left it. The reference must
  // stay valid until the next call.
  virtual const Eigen::VectorXd& targets(const Simulation& sim, long step) = 0;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Once, after settling and after the source's begin, at motion time 0.
  virtual void begin(const Simulation& sim) { (void)sim; }
  // After every step; steps_done counts the run's steps so far (motion time steps_done * dt).
  // Returning false ends the run after this step (the app's stop button).
  virtual bool after_step(const Simulation& sim, long steps_done) {
    (void)sim;
    (void)steps_done;
    return true;
  }
  // Once, when the run ended without a blow-up (all its steps, or stopped by an observer).
  virtual void finish(const Simulation& sim) { (void)sim; }
};

// Where and how long a run is.
struct RunSetup {
  const RobotModel& robot;
  Condition condition;
  SimConfig config;
  Eigen::VectorXd start_posture;  // q0, the servo targets while settling
  Eigen::Vector3d start_rpy = Eigen::Vector3d::Zero();
  double settle_time = kSettleTime;
  long steps = 0;  // of config.dt each, after settling
  // Called now and then (200 times a run) with the fraction of steps done; may be empty.
  std::function<void(double)> progress;
};

struct RunOutcome {
  bool ok = true;
  std::string error;     // the SimulationError's message when !ok
  bool stopped = false;  // an observer ended the run early
  long steps = 0;        // steps completed
  double wall_time_s = 0;
};

// The steps of config.dt in `seconds` (rounded to the nearest).
long steps_in(double seconds, const SimConfig& config);

// Runs setup.steps steps of the simulation it builds from setup. Observers are called in the
// order given.
RunOutcome run_simulation(const RunSetup& setup, TargetSource& source,
                          std::span<RunObserver* const> observers);

// The same loop driven one step at a time on a simulation the caller owns (the benchmarks:
// the cost of one step of the whole loop).
class RunStepper {
 public:
  RunStepper(Simulation& sim, TargetSource& source, std::span<RunObserver* const> observers);
  void begin();  // source and observers' begin
  bool step();   // one step; false when an observer asked to stop
  void finish();
  long steps_done() const { return steps_; }

 private:
  Simulation& sim_;
  TargetSource& source_;
  std::span<RunObserver* const> observers_;
  long steps_ = 0;
};

}  // namespace sg
