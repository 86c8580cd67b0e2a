// Exercises tools/bench's MeasureProxyPath with a small count: the proxy path and its floor both
// complete and yield rates. (Speed itself is not asserted: shared CI machines vary.) Set
// RLBRIDGE_PROXY_BENCH_STEPS for a longer measurement that prints figures worth quoting.
#include "tools/bench/proxy_bench.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace rlbridge::bench {
namespace {

TEST(ProxyBenchTest, MeasuresTheProxyPathAndItsFloorInOneCall) {
  const char* requested = std::getenv("RLBRIDGE_PROXY_BENCH_STEPS");
  const std::int64_t steps = requested ? std::stoll(requested) : 2000;

  const ProxyBenchResult result = MeasureProxyPath(steps);

  EXPECT_EQ(result.steps, steps);
  EXPECT_GT(result.proxy_steps_per_second, 0);
  EXPECT_GT(result.floor_round_trips_per_second, 0);
  EXPECT_TRUE(std::isfinite(result.ratio)) << result.ratio;
  std::printf("proxy path: %.0f steps/s; one-round-trip floor: %.0f round trips/s; ratio %.3f (target <= 1.2), "
              "%lld steps\n",
              result.proxy_steps_per_second, result.floor_round_trips_per_second, result.ratio,
              static_cast<long long>(result.steps));
}

}  // namespace
}  // namespace rlbridge::bench
