// ODE's process-wide pieces, made safe for several worlds on several threads.
//
// - dInitODE2 once per process, per-thread data in every thread that steps a world.
// - dWorldQuickStep reorders constraints with ODE's random generator (dRandInt), whose state
//   is one global for the whole process: two worlds stepped on two threads interleave its
//   draws, and a run would depend on what else ran before it. ode_random.cpp interposes
//   dRand/dRandInt/dRandReal/dRandGetSeed/dRandSetSeed (libode calls them through the PLT)
//   with a thread-local state, and each Simulation swaps its own state in around its step.
//   Every world then draws its own sequence: same seed -> same run, serial or parallel.
//
// - ODE reports its internal errors (a quaternion that cannot be normalised because the state
//   is NaN, a singular matrix) through handlers whose default prints and aborts the whole
//   process, and with it every other run in the batch. Ours throw OdeInternalError instead;
//   Simulation::step turns it into the run's SimulationError and the world is destroyed.
#pragma once

#include <cstdint>
#include <stdexcept>

namespace sg {

// ODE's dError or dDebug, raised from inside a step.
class OdeInternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Initialises ODE once per process and allocates ODE's data for the calling thread (released
// when the thread exits). Cheap after the first call in a thread.
void ensure_ode_ready_for_this_thread();

// The calling thread's ODE random state.
std::uint32_t ode_random_state();
void set_ode_random_state(std::uint32_t state);
// Number of dRand draws made on this thread since it started (for tests: proves ODE's
// quickstep goes through our interposed generator).
std::uint64_t ode_random_draws();

}  // namespace sg
