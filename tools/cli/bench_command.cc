// rlbridge bench: how close a step through `rlbridge core` comes to the physical floor of the
// machine. Measures, in one run on loopback: the round trip of a bare 8-byte ping-pong (the
// floor), steps per second inside RL_episode with small (5 ints + 5 doubles) and 600 KB (50,000
// ints + 50,000 doubles) observations, aggregate steps/s with 1, 2 and 4 concurrent sessions, and
// the proxy path (the native loop driving a remote agent through RLGlueAgent).
//
// A step of RL_episode costs at least two round trips through any core (core -> env and back,
// then core -> agent and back; the experiment waits for the whole episode), so each step figure
// is compared with 2 x floor. A proxy step is one round trip (kAgentStep and its action), so it is
// compared with the one-round-trip floor measured by the proxy bench itself.
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "tools/bench/proxy_bench.h"
#include "tools/cli/bench_loopback.h"
#include "tools/cli/bench_session.h"
#include "tools/cli/command.h"

namespace rlbridge::cli {

namespace {

struct BenchOptions {
  int floor_round_trips = 20'000;
  int steps = 20'000;       // small observations, per session
  int large_steps = 400;    // 600 KB observations
  int warm_up = 200;
  int proxy_steps = 20'000;  // native loop -> RLGlueAgent -> remote agent
  std::string core = "in-process";  // or "spawn": this binary's `core` subcommand in a child process
};

double Micros(std::chrono::nanoseconds d) { return static_cast<double>(d.count()) / 1e3; }

void PrintRow(const char* what, const StepsFigure& figure, double floor_us, bool in_ms) {
  const double per_step_us = figure.MicrosecondsPerStep();
  char ms[32] = "-";
  if (in_ms) std::snprintf(ms, sizeof ms, "%.3f", per_step_us / 1e3);
  std::printf("%-36s %8lld %12.0f %12.2f %10s %10.2f\n", what, static_cast<long long>(figure.steps),
              figure.StepsPerSecond(), per_step_us, ms, per_step_us / (2 * floor_us));
}

int RunBench(const BenchOptions& options) {
  const RoundTrip floor = MeasureLoopbackRoundTrip(options.floor_round_trips);
  const double floor_us = Micros(floor.mean);
  std::printf("floor: 8-byte ping-pong, TCP_NODELAY loopback, two threads: mean %.2f us, median %.2f us per round "
              "trip (%d round trips); step floor 2 x RTT = %.2f us\n\n",
              floor_us, Micros(floor.median), options.floor_round_trips, 2 * floor_us);

  // Per-session info lines of an in-process core would interleave with the table.
  if (spdlog::get_level() < spdlog::level::warn) spdlog::set_level(spdlog::level::warn);
  std::unique_ptr<InProcessCore> in_process;
  std::unique_ptr<SpawnedCore> spawned;
  std::uint16_t port = 0;
  if (options.core == "spawn") {
    spawned = std::make_unique<SpawnedCore>();
    port = spawned->port();
  } else {
    in_process = std::make_unique<InProcessCore>();
    port = in_process->port();
  }
  std::printf("core: %s (net::CoreServer), 127.0.0.1:%u\n\n",
              options.core == "spawn" ? "`rlbridge core` child process" : "in-process", static_cast<unsigned>(port));
  const ObservationSize small{5, 5}, large{50'000, 50'000};
  const StepsFigure small_one = MeasureSteps(port, 1, small, options.steps, options.warm_up);
  const StepsFigure large_one = MeasureSteps(port, 1, large, options.large_steps, options.warm_up / 10);
  std::vector<StepsFigure> concurrent;
  for (int sessions : {1, 2, 4}) {
    concurrent.push_back(MeasureSteps(port, sessions, small, options.steps / 2, options.warm_up));
  }

  std::printf("%-36s %8s %12s %12s %10s %10s\n", "through rlbridge core", "steps", "steps/s", "us/step", "ms/step",
              "x 2xRTT");
  PrintRow("small obs (5 ints + 5 doubles)", small_one, floor_us, false);
  PrintRow("600 KB obs (50k ints + 50k doubles)", large_one, floor_us, true);
  for (const StepsFigure& figure : concurrent) {
    const std::string label = std::to_string(figure.sessions) + " concurrent session(s), small obs";
    PrintRow(label.c_str(), figure, floor_us, false);
  }

  const bench::ProxyBenchResult proxy = bench::MeasureProxyPath(options.proxy_steps);
  std::printf("\nproxy path: native loop (ring env) -> RLGlueAgent -> remote agent on loopback\n");
  std::printf("  %lld steps: %.0f steps/s (%.2f us/step); same-size frame ping-pong floor %.0f round trips/s "
              "(%.2f us); ratio %.2f\n",
              static_cast<long long>(proxy.steps), proxy.proxy_steps_per_second, 1e6 / proxy.proxy_steps_per_second,
              proxy.floor_round_trips_per_second, 1e6 / proxy.floor_round_trips_per_second, proxy.ratio);

  const double small_ratio = small_one.MicrosecondsPerStep() / (2 * floor_us);
  const double large_ms = large_one.MicrosecondsPerStep() / 1e3;
  const double scaling = concurrent[1].StepsPerSecond() / concurrent[0].StepsPerSecond();
  const double scaling4 = concurrent[2].StepsPerSecond() / concurrent[0].StepsPerSecond();
  std::printf("\ntargets:\n");
  std::printf("  small step within 10%% of 2 x RTT:  %.2fx  %s\n", small_ratio, small_ratio <= 1.10 ? "met" : "NOT met");
  std::printf("  600 KB step under 1.5 ms:          %.3f ms  %s\n", large_ms, large_ms < 1.5 ? "met" : "NOT met");
  std::printf("  2 sessions >= 1.6 x one:           %.2fx  %s   (4 sessions: %.2fx)\n", scaling,
              scaling >= 1.6 ? "met" : "NOT met", scaling4);
  std::printf("  proxy step <= 1.2 x one round trip: %.2fx  %s\n", proxy.ratio, proxy.ratio <= 1.2 ? "met" : "NOT met");
  std::printf("(per-session us/step with k sessions = k / aggregate steps/s; machine has %u hardware threads)\n",
              std::thread::hardware_concurrency());
  return 0;
}

void AddBenchCommand(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command = root.add_subcommand(
      "bench", "Measure the loopback round-trip floor, steps/s through `rlbridge core` (small and 600 KB "
               "observations, 1/2/4 concurrent sessions) and the RLGlueAgent proxy path");
  command->add_option("--steps", options->steps, "timed steps with small observations (per session: half each "
                                                 "for the 1/2/4-session runs)")
      ->check(CLI::Range(100, 10'000'000));
  command->add_option("--large-steps", options->large_steps, "timed steps with 600 KB observations")
      ->check(CLI::Range(10, 1'000'000));
  command->add_option("--proxy-steps", options->proxy_steps, "timed steps of the RLGlueAgent proxy path")
      ->check(CLI::Range(1'000, 100'000'000));
  command->add_option("--floor-round-trips", options->floor_round_trips, "8-byte ping-pongs for the floor")
      ->check(CLI::Range(100, 100'000'000));
  command->add_option("--core", options->core, "where the core runs: in this process, or a spawned `rlbridge core`")
      ->check(CLI::IsMember({"in-process", "spawn"}))
      ->capture_default_str();
  command->callback([options, &exit_code] {
    try {
      exit_code = RunBench(*options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rlbridge bench: %s\n", e.what());
      exit_code = 1;
    }
  });
}

}  // namespace

RLBRIDGE_COMMAND(AddBenchCommand);

}  // namespace rlbridge::cli
