#include "core/ode_runtime.h"

#include <ode/ode.h>

#include <mutex>

namespace sg {

namespace {

std::once_flag ode_init_once;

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
  std::call_once(ode_init_once, [] { dInitODE2(0); });
  if (!thread_data.allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_data.allocated = true;
  }
}

}  // namespace sg
