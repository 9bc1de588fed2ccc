#include "core/experiment/parallel_runs.h"

namespace sg {

int available_threads() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace sg
