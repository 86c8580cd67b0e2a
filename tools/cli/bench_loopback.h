// The physical floor of an RL-Glue exchange on this machine: an 8-byte frame echoed over a
// TCP_NODELAY loopback socket pair between two threads, i.e. one round trip with nothing else.
#pragma once

#include <chrono>

namespace rlbridge::cli {

struct RoundTrip {
  std::chrono::nanoseconds mean{0};
  std::chrono::nanoseconds median{0};
};

// Measures `round_trips` echoes after a short warm-up; throws std::runtime_error on socket errors.
RoundTrip MeasureLoopbackRoundTrip(int round_trips);

}  // namespace rlbridge::cli
