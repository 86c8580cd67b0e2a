// Wire codec throughput: encode and decode of a step message, small (5 ints + 5 doubles, the
// size of a classic-control step) and large (50,000 ints + 50,000 doubles, ~600 KB).
#include <benchmark/benchmark.h>

#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"

namespace rlbridge::wire {
namespace {

AbstractType Observation(std::size_t n) {
  AbstractType a;
  for (std::size_t i = 0; i < n; ++i) {
    a.ints.push_back(static_cast<std::int32_t>(i * 7));
    a.doubles.push_back(0.001 * static_cast<double>(i));
  }
  return a;
}

void EncodeStepResult(benchmark::State& state) {
  const EnvStepResult step{.terminal = 0, .reward = -1.0, .observation = Observation(state.range(0))};
  Encoder encoder;
  std::size_t frame_bytes = 0;
  for (auto _ : state) {
    auto frame = encoder.Encode(step);
    benchmark::DoNotOptimize(frame.data());
    frame_bytes = frame.size();
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame_bytes));
  state.counters["frame_bytes"] = static_cast<double>(frame_bytes);
}

void DecodeStepResult(benchmark::State& state) {
  const EnvStepResult step{.terminal = 0, .reward = -1.0, .observation = Observation(state.range(0))};
  Encoder encoder;
  const auto encoded = encoder.Encode(step);
  const std::vector<std::uint8_t> frame(encoded.begin(), encoded.end());
  Decoder<EnvReply> decoder;
  for (auto _ : state) {
    decoder.Feed(frame);
    const EnvReply* message = decoder.Next();
    benchmark::DoNotOptimize(message);
    if (message == nullptr) state.SkipWithError("decoding failed");
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.size()));
  state.counters["frame_bytes"] = static_cast<double>(frame.size());
}

void EncodeAgentStepFromViews(benchmark::State& state) {
  const AbstractType observation = Observation(state.range(0));
  Encoder encoder;
  std::size_t frame_bytes = 0;
  for (auto _ : state) {
    auto frame = encoder.EncodeRewardAbstractType(Code::kAgentStep, 1.0, observation);
    benchmark::DoNotOptimize(frame.data());
    frame_bytes = frame.size();
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame_bytes));
}

void DecodeAgentStep(benchmark::State& state) {
  Encoder encoder;
  const auto encoded = encoder.Encode(AgentStep{.reward = 1.0, .observation = Observation(state.range(0))});
  const std::vector<std::uint8_t> frame(encoded.begin(), encoded.end());
  Decoder<AgentRequest> decoder;
  for (auto _ : state) {
    decoder.Feed(frame);
    const AgentRequest* message = decoder.Next();
    benchmark::DoNotOptimize(message);
    if (message == nullptr) state.SkipWithError("decoding failed");
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.size()));
}

BENCHMARK(EncodeStepResult)->Arg(5)->Arg(50'000);
BENCHMARK(DecodeStepResult)->Arg(5)->Arg(50'000);
BENCHMARK(EncodeAgentStepFromViews)->Arg(5)->Arg(50'000);
BENCHMARK(DecodeAgentStep)->Arg(5)->Arg(50'000);

}  // namespace
}  // namespace rlbridge::wire

BENCHMARK_MAIN();
