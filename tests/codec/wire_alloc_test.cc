// A warm codec does not touch the heap: encoder buffer, decoder buffer and the parsed message's
// vectors are all reused. Counted with a replaced global operator new, so this is its own binary.
#include <gtest/gtest.h>

#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "tests/support/counting_allocator.h"

namespace rlbridge::wire {
namespace {

constexpr int kWarmUp = 10, kIterations = 1000;

AbstractType Observation(std::size_t n) {
  AbstractType a;
  for (std::size_t i = 0; i < n; ++i) {
    a.ints.push_back(static_cast<std::int32_t>(i));
    a.doubles.push_back(0.5 * static_cast<double>(i));
  }
  return a;
}

// Runs `round` kWarmUp times, then counts allocations over kIterations more.
template <class Round>
std::size_t AllocationsWhenWarm(Round round) {
  bool ok = true;
  for (int i = 0; i < kWarmUp; ++i) ok = round() && ok;
  long allocations = 0;
  {
    rlbridge::testing::CountAllocations counting;
    for (int i = 0; i < kIterations; ++i) ok = round() && ok;
    allocations = counting.Count();
  }
  EXPECT_TRUE(ok) << "a round failed to decode what it encoded";
  return static_cast<std::size_t>(allocations);
}

TEST(WireAllocation, CounterSeesTheColdEncoderGrow) {
  Encoder encoder;
  rlbridge::testing::CountAllocations counting;
  encoder.Encode(AgentStep{.reward = 1.0, .observation = {}});
  EXPECT_GE(counting.Count(), 1) << "the counter must see the first buffer allocation";
}

TEST(WireAllocation, WarmAgentStepEncodeDecodeLoopDoesNotAllocate) {
  const AgentStep step{.reward = 1.0, .observation = Observation(5)};
  Encoder encoder;
  Decoder<AgentRequest> decoder;
  EXPECT_EQ(AllocationsWhenWarm([&] {
              decoder.Feed(encoder.Encode(step));
              const AgentRequest* m = decoder.Next();
              return m != nullptr && std::get<AgentStep>(*m).observation.ints.size() == 5;
            }),
            0u);
}

TEST(WireAllocation, WarmLargeStepResultLoopThroughViewsAndPrepareDoesNotAllocate) {
  const AbstractType observation = Observation(50'000);
  Encoder encoder;
  Decoder<EnvReply> decoder;
  EXPECT_EQ(AllocationsWhenWarm([&] {
              const auto frame = encoder.EncodeStepResult(Code::kEnvStep, 0, -1.0, observation);
              // As a socket read would: straight into the decoder's buffer, in two parts.
              const std::size_t half = frame.size() / 2;
              std::copy(frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(half), decoder.Prepare(half).begin());
              decoder.Commit(half);
              const auto rest = frame.size() - half;
              std::copy(frame.begin() + static_cast<std::ptrdiff_t>(half), frame.end(), decoder.Prepare(rest).begin());
              decoder.Commit(rest);
              const EnvReply* m = decoder.Next();
              return m != nullptr && std::get<EnvStepResult>(*m).observation.doubles.size() == 50'000;
            }),
            0u);
}

TEST(WireAllocation, WarmExperimentStepReplyLoopDoesNotAllocate) {
  const RLStepReply reply{.terminal = 0, .reward = 2.0, .observation = Observation(5), .action = Observation(1)};
  const ExperimentReply as_variant = reply;
  Encoder encoder;
  Decoder<ExperimentReply> decoder;
  EXPECT_EQ(AllocationsWhenWarm([&] {
              // Header from the variant form, payload from the struct form: the same bytes.
              decoder.Feed(encoder.Encode(as_variant).first(8));
              decoder.Feed(encoder.Encode(reply).subspan(8));
              const ExperimentReply* m = decoder.Next();
              return m != nullptr && std::get<RLStepReply>(*m).reward == 2.0;
            }),
            0u);
}

}  // namespace
}  // namespace rlbridge::wire
