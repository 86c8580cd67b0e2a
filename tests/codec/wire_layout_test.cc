// Every payload layout against bytes written by hand from PROTOCOL.md §3/§5/§7, both ways:
// Encode gives exactly these bytes, and Parse of these bytes gives the message back.
#include <gtest/gtest.h>

#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "tests/codec/wire_test_util.h"

namespace rlbridge::wire {
namespace {

using testing::Hex;
using testing::OnlyFrame;
using testing::ToVector;

// Encodes `message`, compares with `hex`, then parses `hex` as a `Stream` and compares back.
template <class Stream, class Message>
void ExpectLayout(const Message& message, std::string_view hex) {
  const std::vector<std::uint8_t> expected = Hex(hex);
  Encoder encoder;
  EXPECT_EQ(ToVector(encoder.Encode(message)), expected);
  EXPECT_EQ(ToVector(encoder.Encode(Stream{message})), expected) << "variant form";

  FrameDecoder frames;
  Stream parsed;
  ASSERT_EQ(Parse(OnlyFrame(frames, expected), Limits{}, parsed), std::nullopt);
  ASSERT_TRUE(std::holds_alternative<Message>(parsed));
  EXPECT_EQ(std::get<Message>(parsed), message);
}

AbstractType Ints(std::vector<std::int32_t> ints) { return AbstractType{.ints = std::move(ints), .doubles = {}, .chars = {}}; }

TEST(WireLayout, AgentStepIsRewardThenCountsThenIntsDoublesChars) {
  ExpectLayout<AgentRequest>(AgentStep{.reward = 1.5, .observation = {.ints = {1, -2}, .doubles = {0.5}, .chars = "ab"}},
                             "00000006 00000026  3FF8000000000000  00000002 00000001 00000002"
                             "  00000001 FFFFFFFE  3FE0000000000000  6162");
}

TEST(WireLayout, AgentStartIsOneAbstractType) {
  ExpectLayout<AgentRequest>(AgentStart{.observation = Ints({2147483647, -2147483648})},
                             "00000005 00000014  00000002 00000000 00000000  7FFFFFFF 80000000");
}

TEST(WireLayout, AgentInitIsLengthPrefixedStringWithoutNul) {
  ExpectLayout<AgentRequest>(AgentInit{.task_spec = "VERSION"}, "00000004 0000000B  00000007 56455253494F4E");
}

TEST(WireLayout, AgentEndIsOneDouble) {
  ExpectLayout<AgentRequest>(AgentEnd{.reward = 1.0}, "00000007 00000008  3FF0000000000000");
}

TEST(WireLayout, TermIsCode35WithEmptyPayload) {
  ExpectLayout<AgentRequest>(Term{}, "00000023 00000000");
  ExpectLayout<EnvRequest>(Term{}, "00000023 00000000");
  ExpectLayout<AgentReply>(TermDone{}, "00000023 00000000");
  ExpectLayout<EnvReply>(TermDone{}, "00000023 00000000");
}

TEST(WireLayout, AgentRepliesCarryTheRequestCode) {
  ExpectLayout<AgentReply>(AgentInitDone{}, "00000004 00000000");
  ExpectLayout<AgentReply>(AgentStartAction{.action = Ints({1})}, "00000005 00000010  00000001 00000000 00000000  00000001");
  ExpectLayout<AgentReply>(AgentStepAction{.action = {.ints = {}, .doubles = {}, .chars = "z"}},
                           "00000006 0000000D  00000000 00000000 00000001  7A");
  ExpectLayout<AgentReply>(AgentEndDone{}, "00000007 00000000");
  ExpectLayout<AgentReply>(AgentCleanupDone{}, "00000008 00000000");
  ExpectLayout<AgentReply>(AgentMessageReply{.text = "hi"}, "0000000A 00000006  00000002 6869");
}

TEST(WireLayout, EnvRequests) {
  ExpectLayout<EnvRequest>(EnvInit{}, "0000000B 00000000");
  ExpectLayout<EnvRequest>(EnvStart{}, "0000000C 00000000");
  ExpectLayout<EnvRequest>(EnvStep{.action = {}}, "0000000D 0000000C  00000000 00000000 00000000");
  ExpectLayout<EnvRequest>(EnvCleanup{}, "0000000E 00000000");
  ExpectLayout<EnvRequest>(EnvMessage{.text = ""}, "00000013 00000004  00000000");
}

TEST(WireLayout, EnvStepResultIsTerminalRewardObservation) {
  ExpectLayout<EnvReply>(EnvStepResult{.terminal = 1, .reward = -1.0, .observation = Ints({7})},
                         "0000000D 0000001C  00000001  BFF0000000000000  00000001 00000000 00000000  00000007");
}

TEST(WireLayout, EnvRepliesOtherThanStep) {
  ExpectLayout<EnvReply>(EnvInitTaskSpec{.task_spec = "ab"}, "0000000B 00000006  00000002 6162");
  ExpectLayout<EnvReply>(EnvStartObservation{.observation = {.ints = {}, .doubles = {-0.0}, .chars = {}}},
                         "0000000C 00000014  00000000 00000001 00000000  8000000000000000");
  ExpectLayout<EnvReply>(EnvCleanupDone{}, "0000000E 00000000");
  ExpectLayout<EnvReply>(EnvMessageReply{.text = "x"}, "00000013 00000005  00000001 78");
}

TEST(WireLayout, ExperimentRequests) {
  ExpectLayout<ExperimentRequest>(RLInit{}, "00000014 00000000");
  ExpectLayout<ExperimentRequest>(RLStart{}, "00000015 00000000");
  ExpectLayout<ExperimentRequest>(RLStep{}, "00000016 00000000");
  ExpectLayout<ExperimentRequest>(RLCleanup{}, "00000017 00000000");
  ExpectLayout<ExperimentRequest>(RLReturn{}, "00000018 00000000");
  ExpectLayout<ExperimentRequest>(RLNumSteps{}, "00000019 00000000");
  ExpectLayout<ExperimentRequest>(RLNumEpisodes{}, "0000001A 00000000");
  ExpectLayout<ExperimentRequest>(RLEpisode{.max_steps = 100}, "0000001B 00000004  00000064");
  ExpectLayout<ExperimentRequest>(RLAgentMessage{.text = "a"}, "00000021 00000005  00000001 61");
  ExpectLayout<ExperimentRequest>(RLEnvMessage{.text = "e"}, "00000022 00000005  00000001 65");
  ExpectLayout<ExperimentRequest>(RLEnvStart{}, "00000024 00000000");
  ExpectLayout<ExperimentRequest>(RLEnvStep{.action = Ints({3})}, "00000025 00000010  00000001 00000000 00000000  00000003");
  ExpectLayout<ExperimentRequest>(RLAgentStart{.observation = Ints({4})},
                                  "00000026 00000010  00000001 00000000 00000000  00000004");
  ExpectLayout<ExperimentRequest>(RLAgentStep{.reward = 2.0, .observation = {}},
                                  "00000027 00000014  4000000000000000  00000000 00000000 00000000");
  ExpectLayout<ExperimentRequest>(RLAgentEnd{.reward = 0.0}, "00000028 00000008  0000000000000000");
}

TEST(WireLayout, RLTermFromTheExperimentKeepsItsPayload) {
  ExpectLayout<ExperimentRequest>(RLTerm{.payload = "\x01\x02"}, "00000023 00000002  0102");
  ExpectLayout<ExperimentRequest>(RLTerm{}, "00000023 00000000");
}

TEST(WireLayout, RLStepReplyIsTerminalRewardObservationAction) {
  ExpectLayout<ExperimentReply>(RLStepReply{.terminal = 0, .reward = 0.0, .observation = {}, .action = Ints({3})},
                                "00000016 00000028  00000000  0000000000000000  00000000 00000000 00000000"
                                "  00000001 00000000 00000000  00000003");
}

TEST(WireLayout, RLStartReplyIsObservationThenAction) {
  ExpectLayout<ExperimentReply>(
      RLStartReply{.observation = {.ints = {}, .doubles = {2.0}, .chars = {}}, .action = {.ints = {}, .doubles = {}, .chars = "x"}},
      "00000015 00000021  00000000 00000001 00000000  4000000000000000  00000000 00000000 00000001  78");
}

TEST(WireLayout, ExperimentRepliesOtherThanStartAndStep) {
  ExpectLayout<ExperimentReply>(RLInitReply{.task_spec = ""}, "00000014 00000004  00000000");
  ExpectLayout<ExperimentReply>(RLCleanupReply{}, "00000017 00000000");
  ExpectLayout<ExperimentReply>(RLReturnReply{.total_reward = 2.5}, "00000018 00000008  4004000000000000");
  ExpectLayout<ExperimentReply>(RLNumStepsReply{.num_steps = 5}, "00000019 00000004  00000005");
  ExpectLayout<ExperimentReply>(RLNumEpisodesReply{.num_episodes = -1}, "0000001A 00000004  FFFFFFFF");
  ExpectLayout<ExperimentReply>(RLEpisodeReply{.terminal = 1}, "0000001B 00000004  00000001");
  ExpectLayout<ExperimentReply>(RLAgentMessageReply{.text = "a"}, "00000021 00000005  00000001 61");
  ExpectLayout<ExperimentReply>(RLEnvMessageReply{.text = "e"}, "00000022 00000005  00000001 65");
  ExpectLayout<ExperimentReply>(RLTermReply{}, "00000023 00000000");
  ExpectLayout<ExperimentReply>(RLEnvStartReply{.observation = Ints({9})},
                                "00000024 00000010  00000001 00000000 00000000  00000009");
  ExpectLayout<ExperimentReply>(RLEnvStepReply{.terminal = 1, .reward = 1.0, .observation = {}},
                                "00000025 00000018  00000001  3FF0000000000000  00000000 00000000 00000000");
  ExpectLayout<ExperimentReply>(RLAgentStartReply{.action = Ints({1})}, "00000026 00000010  00000001 00000000 00000000  00000001");
  ExpectLayout<ExperimentReply>(RLAgentStepReply{.action = Ints({0})}, "00000027 00000010  00000001 00000000 00000000  00000000");
  ExpectLayout<ExperimentReply>(RLAgentEndReply{}, "00000028 00000000");
}

TEST(WireLayout, ConnectCarriesTheRoleAsItsCode) {
  Encoder encoder;
  EXPECT_EQ(ToVector(encoder.Encode(Connect{.connection_type = 2, .payload = {}})), Hex("00000002 00000000"));
  EXPECT_EQ(ToVector(encoder.Encode(Connect{.connection_type = 1, .payload = "s1"})), Hex("00000001 00000002 7331"));

  FrameDecoder frames;
  Connect parsed;
  ASSERT_EQ(Parse(OnlyFrame(frames, Hex("00000003 00000002 7331")), Limits{}, parsed), std::nullopt);
  EXPECT_EQ(parsed, (Connect{.connection_type = 3, .payload = "s1"}));
}

TEST(WireLayout, ViewFormsWriteTheSameBytesAsTheTypedForms) {
  const std::vector<std::int32_t> ints{1, 2, 3, 4, 5};
  const std::vector<double> doubles{0.1, 0.2, 0.3, 0.4, 0.5};
  const AbstractTypeView view(ints, doubles, "c");
  const AbstractType owned{.ints = ints, .doubles = doubles, .chars = "c"};
  Encoder typed, viewed;

  EXPECT_EQ(ToVector(viewed.EncodeAbstractType(Code::kAgentStart, view)), ToVector(typed.Encode(AgentStart{owned})));
  EXPECT_EQ(ToVector(viewed.EncodeRewardAbstractType(Code::kAgentStep, 0.25, view)),
            ToVector(typed.Encode(AgentStep{.reward = 0.25, .observation = owned})));
  EXPECT_EQ(ToVector(viewed.EncodeStepResult(Code::kEnvStep, 1, -3.0, view)),
            ToVector(typed.Encode(EnvStepResult{.terminal = 1, .reward = -3.0, .observation = owned})));
  EXPECT_EQ(ToVector(viewed.EncodeString(Code::kAgentMessage, "hello")), ToVector(typed.Encode(AgentMessage{"hello"})));
  EXPECT_EQ(ToVector(viewed.EncodeEmpty(Code::kEnvCleanup)), Hex("0000000E 00000000"));
}

TEST(WireLayout, ShorterFrameAfterLongerOneIsExactlyItsOwnSize) {
  Encoder encoder;
  encoder.Encode(AgentMessage{.text = std::string(1000, 'x')});
  EXPECT_EQ(ToVector(encoder.Encode(AgentCleanup{})), Hex("00000008 00000000"));
}

}  // namespace
}  // namespace rlbridge::wire
