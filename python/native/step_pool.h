// A fixed set of threads that run one function together, once per Run(), with no allocation per
// run: the native VectorEnv steps its sub-environments in `threads` slices with it. Worker 0 is
// the calling thread; the others wait on a barrier between runs.
#pragma once

#include <barrier>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace rlbridge::python {

class StepPool {
 public:
  // work(slice) is called for slice = 0 .. threads-1 on every Run().
  StepPool(int threads, std::function<void(int slice)> work)
      : work_(std::move(work)), start_(threads), done_(threads), errors_(static_cast<std::size_t>(threads)) {
    for (int slice = 1; slice < threads; ++slice) workers_.emplace_back([this, slice] { Loop(slice); });
  }
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;
  ~StepPool() {
    stop_ = true;
    start_.arrive_and_wait();
    for (auto& worker : workers_) worker.join();
  }

  int Threads() const { return static_cast<int>(errors_.size()); }

  // Returns when every slice is done; rethrows the first slice's error (the others finished).
  void Run() {
    start_.arrive_and_wait();
    Slice(0);
    done_.arrive_and_wait();
    for (auto& error : errors_)
      if (error) std::rethrow_exception(std::exchange(error, nullptr));
  }

 private:
  void Loop(int slice) {
    while (true) {
      start_.arrive_and_wait();
      if (stop_) return;  // written before the barrier the destructor arrived at
      Slice(slice);
      done_.arrive_and_wait();
    }
  }
  void Slice(int slice) {
    try {
      work_(slice);
    } catch (...) {
      errors_[static_cast<std::size_t>(slice)] = std::current_exception();
    }
  }

  std::function<void(int)> work_;
  std::barrier<> start_, done_;
  std::vector<std::exception_ptr> errors_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace rlbridge::python
