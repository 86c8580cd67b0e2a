// Runs of one setting side by side on the machine's cores.
#pragma once

#include <functional>

namespace rlbridge {

// min(runs, hardware threads), and at least 1 (hardware_concurrency() may report 0).
int DefaultRunThreads(int runs);

// Calls run(k) for k = 1..runs on `threads` std::jthreads (one: on the calling thread), each taking the lowest index not yet
// taken when it finishes one, so runs start in index order. Returns when every run has returned; if
// any threw, rethrows the exception of the lowest-numbered such run (the others are dropped).
void RunInParallel(int runs, int threads, const std::function<void(int run)>& run);

}  // namespace rlbridge
