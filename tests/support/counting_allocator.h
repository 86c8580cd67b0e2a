// Counts heap allocations, for the tests that prove a warm step allocates nothing.
//
// It replaces the global operator new and delete, so include it in exactly one source file of a
// test binary (and give that test a binary of its own: every allocation of the process passes
// through it). Use:
//
//   rlbridge::testing::CountAllocations counting;   // starts counting at zero
//   ... warm steps ...
//   EXPECT_EQ(counting.Count(), 0);
//
// With CountAllocations(Threads::kThisOne) only the allocations of the thread that made the
// object count, for a test whose helper threads (a scripted remote peer) may allocate freely.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>
#include <optional>

namespace rlbridge::testing {

inline std::atomic<bool> counting_allocations{false};
inline std::atomic<long> allocation_count{0};
inline bool count_one_thread = false;  // written only while counting is off
inline thread_local bool on_counted_thread = false;

enum class Threads { kAll, kThisOne };

// Counting is on for the object's lifetime; scopes do not nest.
class CountAllocations {
 public:
  explicit CountAllocations(Threads threads = Threads::kAll) {
    allocation_count = 0;
    count_one_thread = threads == Threads::kThisOne;
    on_counted_thread = true;
    counting_allocations = true;
  }
  ~CountAllocations() {
    counting_allocations = false;
    on_counted_thread = false;
  }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long Count() const { return allocation_count; }
};

// A counting scope opened and closed by calls, e.g. by an observer at two step numbers:
//   window.Open() at step 1000, window.Close() at step 11000, then EXPECT_EQ(window.Count(), 0).
class CountingWindow {
 public:
  explicit CountingWindow(Threads threads = Threads::kAll) : threads_(threads) {}
  void Open() { counting_.emplace(threads_); }
  void Close() {
    if (!counting_) return;
    count_ = counting_->Count();
    counting_.reset();
  }
  // What the last window counted; closes an open one first.
  long Count() {
    Close();
    return count_;
  }

 private:
  Threads threads_;
  std::optional<CountAllocations> counting_;
  long count_ = 0;
};

}  // namespace rlbridge::testing

// These replace the global operators, so free() does match the malloc() in operator new; GCC's
// -Wmismatched-new-delete cannot see that once std::allocator's calls are inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (rlbridge::testing::counting_allocations.load(std::memory_order_relaxed) &&
      (!rlbridge::testing::count_one_thread || rlbridge::testing::on_counted_thread))
    rlbridge::testing::allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
