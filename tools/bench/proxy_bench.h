// The proxy path's speed: steps per second of the native loop driving a remote agent through
// RLGlueAgent, against the one-round-trip floor measured in the same call. Each proxy step is one
// kAgentStep request and its action reply on loopback, so the floor is a bare ping-pong of frames of
// the same sizes between two blocking TCP_NODELAY sockets, with no codec, no experiment and no agent
// logic. Target: ratio <= 1.2 (a proxy step costs at most 20 % more than the round trip it needs).
//
//   const ProxyBenchResult result = MeasureProxyPath(200'000);
//   std::printf("%.0f steps/s, floor %.0f round trips/s, ratio %.2f\n", result.proxy_steps_per_second,
//               result.floor_round_trips_per_second, result.ratio);
#pragma once

#include <cstdint>

namespace rlbridge::bench {

struct ProxyBenchResult {
  std::int64_t steps = 0;                     // measured steps (after warm-ups), and as many round trips
  double proxy_steps_per_second = 0;          // Experiment(tiny ring, RLGlueAgent) <-> remote agent thread
  double floor_round_trips_per_second = 0;    // raw ping-pong of the same frame sizes
  double ratio = 0;                           // floor rate / proxy rate = proxy step time / round-trip time
};

// Runs `steps` measured steps each way, in this process, in seven alternating rounds (floor, proxy)
// with a warm-up of a tenth of a round (at least 100 steps) each; the best rate of each side is kept.
// The remote agent is codec/client's RunAgent on a thread. Throws std::runtime_error if a side fails.
ProxyBenchResult MeasureProxyPath(std::int64_t steps);

}  // namespace rlbridge::bench
