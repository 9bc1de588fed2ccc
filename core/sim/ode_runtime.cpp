#include "core/sim/ode_runtime.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <string>

namespace sg {

namespace {

std::once_flag ode_init_once;

// dMessageFunction: ODE must not go on after dError or dDebug (its default handlers exit or
// abort), so the handler never returns; it unwinds back to Simulation::step.
[[noreturn]] void throw_ode_error(int number, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  throw OdeInternalError("ODE internal error " + std::to_string(number) + ": " + text);
}

// Releases ODE's per-thread data when the thread ends.
struct ThreadData {
  bool allocated = false;
  ~ThreadData() {
    if (allocated) dCleanupODEAllDataForThread();
  }
};
thread_local ThreadData thread_data;

}  // namespace

void ensure_ode_ready_for_this_thread() {
  std::call_once(ode_init_once, [] {
    dInitODE2(0);
    dSetErrorHandler(&throw_ode_error);
    dSetDebugHandler(&throw_ode_error);
  });
  if (!thread_data.allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_data.allocated = true;
  }
}

}  // namespace sg
