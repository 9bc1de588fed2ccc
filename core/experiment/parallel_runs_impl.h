// Template implementation of run_in_parallel (parallel_runs.h).
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace sg {

template <typename Result>
std::vector<Result> run_in_parallel(const std::vector<Job<Result>>& jobs, int threads,
                                    const std::function<void(int, int)>& progress) {
  std::vector<Result> results(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex progress_mutex;
  int done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      try {
        results[i] = jobs[i]();
      } catch (...) {
        // A job that throws (not a run that blew up: that is a result) stops the batch; the
        // first exception is rethrown on the calling thread once every thread has joined.
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs.size();
        return;
      }
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, static_cast<int>(jobs.size()));
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace sg
