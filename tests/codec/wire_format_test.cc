// One-line message text, as `rlbridge decode` prints it.
#include <gtest/gtest.h>

#include "codec/wire/format.h"

namespace rlbridge::wire {
namespace {

TEST(WireFormat, StepShowsRewardAndOnlyNonEmptyArrays) {
  EXPECT_EQ(ToString(AgentRequest{AgentStep{.reward = 0, .observation = {.ints = {1}, .doubles = {}, .chars = {}}}}),
            "AgentStep reward=0 observation{ints=[1]}");
  EXPECT_EQ(ToString(EnvReply{EnvStepResult{.terminal = 1, .reward = -0.5, .observation = {}}}),
            "EnvStepResult terminal=1 reward=-0.5 observation{}");
}

TEST(WireFormat, LongArraysAndStringsAreAbbreviatedWithTheirSize) {
  AbstractType big;
  for (int i = 0; i < 50'000; ++i) big.ints.push_back(i);
  big.doubles = {0.25};
  big.chars = "ab'c";
  EXPECT_EQ(ToString(AgentRequest{AgentStart{big}}, FormatOptions{.max_items = 3, .max_text = 60}),
            "AgentStart observation{ints=[0,1,2,... (50000 ints)] doubles=[0.25] chars=\"ab'c\"}");
  EXPECT_EQ(ToString(ExperimentReply{RLInitReply{.task_spec = std::string(10, 'v')}}, FormatOptions{.max_items = 8, .max_text = 4}),
            "RLInitReply task_spec='vvvv...'(10 bytes)");
}

TEST(WireFormat, BytesThatAreNotPrintableAreEscaped) {
  EXPECT_EQ(ToString(AgentReply{AgentMessageReply{.text = std::string("a\nb\x00\xff", 5)}}),
            "AgentMessageReply text='a\\x0ab\\x00\\xff'");
}

TEST(WireFormat, HandshakeNamesTheRoleNotAMessageCode) {
  EXPECT_EQ(ToString(Connect{.connection_type = 2, .payload = {}}), "Connect type=2 (agent)");
  EXPECT_EQ(ToString(Connect{.connection_type = 7, .payload = "x"}), "Connect type=7 (unknown connection type) payload='x'");
}

TEST(WireFormat, AnyMessageFormatsItsStream) {
  EXPECT_EQ(ToString(AnyMessage{ExperimentRequest{RLEpisode{.max_steps = 100}}}), "RLEpisode max_steps=100");
  EXPECT_EQ(ToString(AnyMessage{ExperimentRequest{RLTerm{}}}), "RLTerm");
}

}  // namespace
}  // namespace rlbridge::wire
