#include "core/experiment/run_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sg {

long steps_in(double seconds, const SimConfig& config) {
  return std::lround(seconds / config.dt);
}

RunStepper::RunStepper(Simulation& sim, TargetSource& source,
                       std::span<RunObserver* const> observers)
    : sim_(sim), source_(source), observers_(observers) {}

void RunStepper::begin() {
  // Motion time 0: what push=F@T counts T from.
  sim_.start_motion_clock();
  source_.begin(sim_);
  for (RunObserver* o : observers_) o->begin(sim_);
}

bool RunStepper::step() {
  sim_.set_servo_targets(source_.targets(sim_, steps_));
  sim_.step();
  ++steps_;
  bool go_on = true;
  // Every observer sees every step, also the one on which another asked to stop.
  for (RunObserver* o : observers_) go_on = o->after_step(sim_, steps_) && go_on;
  return go_on;
}

void RunStepper::finish() {
  for (RunObserver* o : observers_) o->finish(sim_);
}

RunOutcome run_simulation(const RunSetup& setup, TargetSource& source,
                          std::span<RunObserver* const> observers) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunOutcome out;
  const long progress_every = std::max(1L, setup.steps / 200);
  long steps_done = 0;
  try {
    Simulation sim(setup.robot, setup.condition, setup.config, setup.start_posture,
                   setup.start_rpy);
    sim.settle(setup.settle_time);
    RunStepper stepper(sim, source, observers);
    stepper.begin();
    while (stepper.steps_done() < setup.steps) {
      const bool go_on = stepper.step();
      steps_done = stepper.steps_done();
      if (setup.progress && steps_done % progress_every == 0)
        setup.progress(static_cast<double>(steps_done) / static_cast<double>(setup.steps));
      if (!go_on) {
        out.stopped = true;
        break;
      }
    }
    stepper.finish();
  } catch (const SimulationError& e) {
    out.ok = false;
    out.error = e.what();
  }
  out.steps = steps_done;
  out.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sg
