#include "tools/bench/proxy_bench.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

#include "codec/client/agent_client.h"
#include "codec/wire/encoder.h"
#include "core/experiment.h"
#include "proxies/rlglue_agent.h"

namespace rlbridge::bench {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr std::int64_t kRounds = 7;

// A grid-like tiny environment that never ends: 16 cells on a ring, action 1 moves right, 0 left,
// -1 a step. Without terminal states every step is exactly one kAgentStep round trip.
class Ring final : public Environment<int, int> {
 public:
  static constexpr int kCells = 16;
  Ring() { current_state_.SetSingleValue(0); }
  EnvironmentDescription<int, int> Description() const override {
    EnvironmentDescription<int, int> description;
    description.state.dimensions = {{.min = 0, .max = kCells - 1}};
    description.action.dimensions = {{.min = 0, .max = 1}};
    description.reward = {.min = -1.0, .max = -1.0};
    return description;
  }
  void StartEpisode() override { current_state_.SetSingleValue(0); }
  double PerformAction(const Action<int>& action) override {
    const int cell = current_state_.SingleValue() + (action.SingleValue() == 1 ? 1 : kCells - 1);
    current_state_.SetSingleValue(cell % kCells);
    return -1;
  }
};

// The remote agent: always action 1, from a buffer it reuses.
class FixedActionAgent final : public client::AgentHandler {
 public:
  FixedActionAgent() { action_.ints = {1}; }
  void AgentInit(std::string_view) override {}
  wire::AbstractTypeView AgentStart(const wire::AbstractType&) override { return action_; }
  wire::AbstractTypeView AgentStep(double, const wire::AbstractType&) override { return action_; }
  void AgentEnd(double) override {}

 private:
  wire::AbstractType action_;
};

// Times the steps after the warm-up.
class StepClock final : public ExperimentObserver {
 public:
  StepClock(std::int64_t warmup, std::int64_t measured) : warmup_(warmup), last_(warmup + measured) {}
  void StepDone() override {
    ++steps_;
    if (steps_ == warmup_) start_ = Clock::now();
    if (steps_ == last_) end_ = Clock::now();
  }
  double Seconds() const { return std::chrono::duration<double>(end_ - start_).count(); }

 private:
  std::int64_t warmup_, last_, steps_ = 0;
  Clock::time_point start_, end_;
};

// Quiet while measuring: no per-connection info lines (the proxy's port line included).
struct QuietLogs {
  spdlog::level::level_enum saved = spdlog::get_level();
  QuietLogs() { spdlog::set_level(spdlog::level::warn); }
  ~QuietLogs() { spdlog::set_level(saved); }
};

double ProxyStepsPerSecond(std::int64_t warmup, std::int64_t steps) {
  auto agent = std::make_unique<proxies::RLGlueAgent<int, int>>();
  agent->Parameters().Find("port")->SetText("0");
  const std::uint16_t port = agent->Listen();

  std::exception_ptr remote_error;
  std::thread remote([&] {
    try {
      FixedActionAgent handler;
      client::ConnectionOptions options;
      options.port = port;
      client::RunAgent(handler, options);
    } catch (...) {
      remote_error = std::current_exception();
    }
  });
  const std::int64_t total = warmup + steps;
  Experiment<int, int> experiment(std::move(agent), std::make_unique<Ring>(),
                                  ExperimentConfig{.seed = 1,
                                                   .parameters = {{"experiment.episodes", "1"},
                                                                  {"experiment.steps_per_episode", std::to_string(total)}}});
  StepClock clock(warmup, steps);
  std::array<ExperimentObserver*, 1> observers{&clock};
  const RunResult result = experiment.Run(observers);
  remote.join();
  if (result.outcome != RunResult::Outcome::kCompleted)
    throw std::runtime_error("proxy bench: the run through RLGlueAgent failed: " + result.error);
  if (remote_error) std::rethrow_exception(remote_error);
  return static_cast<double>(steps) / clock.Seconds();
}

// The same two frames the proxy path exchanges per step, bounced between two plain sockets.
double FloorRoundTripsPerSecond(std::int64_t warmup, std::int64_t steps) {
  wire::Encoder encoder;
  const std::array<std::int32_t, 1> one{1};
  const auto request_frame =
      encoder.EncodeRewardAbstractType(wire::Code::kAgentStep, -1, wire::AbstractTypeView(one, {}, {}));
  const std::vector<std::uint8_t> request(request_frame.begin(), request_frame.end());
  const auto reply_frame = encoder.EncodeAbstractType(wire::Code::kAgentStep, wire::AbstractTypeView(one, {}, {}));
  const std::vector<std::uint8_t> reply(reply_frame.begin(), reply_frame.end());

  asio::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  tcp::socket near(io), far(io);
  near.connect(acceptor.local_endpoint());
  acceptor.accept(far);
  near.set_option(tcp::no_delay(true));
  far.set_option(tcp::no_delay(true));

  const std::int64_t total = warmup + steps;
  std::exception_ptr echo_error;
  std::thread echo([&] {
    try {
      std::vector<std::uint8_t> in(request.size());
      for (std::int64_t i = 0; i < total; ++i) {
        asio::read(far, asio::buffer(in));
        asio::write(far, asio::buffer(reply));
      }
    } catch (...) {
      echo_error = std::current_exception();
    }
  });
  std::vector<std::uint8_t> in(reply.size());
  Clock::time_point start;
  for (std::int64_t i = 0; i < total; ++i) {
    if (i == warmup) start = Clock::now();
    asio::write(near, asio::buffer(request));
    asio::read(near, asio::buffer(in));
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  echo.join();
  if (echo_error) std::rethrow_exception(echo_error);
  return static_cast<double>(steps) / seconds;
}

}  // namespace

ProxyBenchResult MeasureProxyPath(std::int64_t steps) {
  if (steps < 1) throw std::invalid_argument("proxy bench: steps must be positive");
  const QuietLogs quiet;
  // Alternating rounds, best rate of each side: on a shared machine a burst of other load then
  // slows one round of each side instead of one whole side.
  const std::int64_t rounds = std::min<std::int64_t>(kRounds, steps);
  ProxyBenchResult result;
  result.steps = steps;
  for (std::int64_t round = 0; round < rounds; ++round) {
    const std::int64_t round_steps = steps / rounds + (round < steps % rounds ? 1 : 0);
    const std::int64_t warmup = std::max<std::int64_t>(100, round_steps / 10);
    result.floor_round_trips_per_second =
        std::max(result.floor_round_trips_per_second, FloorRoundTripsPerSecond(warmup, round_steps));
    result.proxy_steps_per_second = std::max(result.proxy_steps_per_second, ProxyStepsPerSecond(warmup, round_steps));
  }
  result.ratio = result.floor_round_trips_per_second / result.proxy_steps_per_second;
  return result;
}

}  // namespace rlbridge::bench
