#include "core/runs/parallel_runs.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace rlbridge {

int DefaultRunThreads(int runs) {
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, std::min(runs, hardware));
}

void RunInParallel(int runs, int threads, const std::function<void(int run)>& run) {
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(std::max(runs, 0)));
  std::atomic<int> next_run{1};
  // One thread is the caller's own: state tied to the calling thread (Python's signal handling,
  // which only the main thread sees) then reaches the runs.
  if (threads <= 1 || runs <= 1) {
    for (int k = 1; k <= runs; ++k) {
      try {
        run(k);
      } catch (...) {
        failures[static_cast<std::size_t>(k - 1)] = std::current_exception();
      }
    }
  } else {
    std::vector<std::jthread> workers;
    for (int t = 0; t < std::clamp(threads, 1, std::max(runs, 1)); ++t) {
      workers.emplace_back([&] {
        for (int k = next_run++; k <= runs; k = next_run++) {
          try {
            run(k);
          } catch (...) {
            failures[static_cast<std::size_t>(k - 1)] = std::current_exception();
          }
        }
      });
    }
  }  // the jthreads join here
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace rlbridge
