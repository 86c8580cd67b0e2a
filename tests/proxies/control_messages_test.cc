#include "proxies/control_messages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace rlbridge::proxies {
namespace {

using Kind = ParsedControlMessage::Kind;

TEST(ControlMessages, EveryCommandFormatsToTheDocumentedTextAndParsesBack) {
  const struct {
    ControlCommand command;
    const char* text;
  } cases[] = {
      {{.verb = ControlVerb::kHello}, "rlbridge/1 hello"},
      {{.verb = ControlVerb::kFreezeLearning}, "rlbridge/1 freeze-learning"},
      {{.verb = ControlVerb::kUnfreezeLearning}, "rlbridge/1 unfreeze-learning"},
      {{.verb = ControlVerb::kSeed, .seed = 12345}, "rlbridge/1 seed 12345"},
      {{.verb = ControlVerb::kSeed, .seed = std::numeric_limits<std::uint64_t>::max()},
       "rlbridge/1 seed 18446744073709551615"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(FormatControlCommand(c.command), c.text);
    const ParsedControlMessage parsed = ParseControlMessage(c.text);
    ASSERT_EQ(parsed.kind, Kind::kCommand) << c.text << ": " << parsed.problem;
    EXPECT_EQ(parsed.command, c.command) << c.text;
  }
}

TEST(ControlMessages, ExtraSpacesBetweenTokensAreAccepted) {
  const ParsedControlMessage parsed = ParseControlMessage("  rlbridge/1   seed  7 ");
  ASSERT_EQ(parsed.kind, Kind::kCommand) << parsed.problem;
  EXPECT_EQ(parsed.command.seed, 7u);
}

TEST(ControlMessages, TextsOfStockPeersAreNotControlMessages) {
  for (const char* text : {"", "what is your name?", "freeze-learning", "rlbridge", "xrlbridge/1 hello"})
    EXPECT_EQ(ParseControlMessage(text).kind, Kind::kNotControl) << "'" << text << "'";
}

TEST(ControlMessages, MalformedCommandsSayWhatIsWrong) {
  const struct {
    const char* text;
    const char* problem_part;
  } cases[] = {
      {"rlbridge/1", "no command"},
      {"rlbridge/1 dance", "unknown command 'dance'"},
      {"rlbridge/1 seed", "one unsigned decimal seed"},
      {"rlbridge/1 seed -3", "seed '-3' is not an unsigned 64-bit decimal"},
      {"rlbridge/1 seed 18446744073709551616", "not an unsigned 64-bit decimal"},
      {"rlbridge/1 seed 12ab", "not an unsigned 64-bit decimal"},
      {"rlbridge/1 hello there", "'hello' takes no argument"},
      {"rlbridge/2 hello", "unsupported control version 'rlbridge/2'"},
  };
  for (const auto& c : cases) {
    const ParsedControlMessage parsed = ParseControlMessage(c.text);
    ASSERT_EQ(parsed.kind, Kind::kMalformed) << c.text;
    EXPECT_NE(parsed.problem.find(c.problem_part), std::string::npos) << c.text << " -> " << parsed.problem;
  }
}

TEST(ControlMessages, HelloReplyListsCapabilitiesAndParsesBack) {
  const std::string reply = FormatHelloReply({ControlVerb::kFreezeLearning, ControlVerb::kUnfreezeLearning,
                                              ControlVerb::kSeed});
  EXPECT_EQ(reply, "rlbridge/1 ok freeze-learning unfreeze-learning seed");
  const auto capabilities = ParseHelloReply(reply);
  ASSERT_TRUE(capabilities.has_value());
  EXPECT_EQ(*capabilities, (std::vector<ControlVerb>{ControlVerb::kFreezeLearning, ControlVerb::kUnfreezeLearning,
                                                     ControlVerb::kSeed}));
}

TEST(ControlMessages, HelloReplyFromANewerPeerKeepsTheCapabilitiesWeKnow) {
  const auto capabilities = ParseHelloReply("rlbridge/1 ok teleport seed");
  ASSERT_TRUE(capabilities.has_value());
  EXPECT_EQ(*capabilities, std::vector<ControlVerb>{ControlVerb::kSeed});
}

TEST(ControlMessages, AnswersOfStockPeersAndErrorsAreNotOk) {
  for (const char* reply : {"", "I don't know how to respond to your message", "rlbridge/1", "rlbridge/1 okay",
                            "rlbridge/1 error unknown command 'x'"}) {
    EXPECT_FALSE(IsControlOkReply(reply)) << reply;
    EXPECT_FALSE(ParseHelloReply(reply).has_value()) << reply;
  }
  EXPECT_TRUE(IsControlOkReply(kControlOkReply));
  EXPECT_EQ(FormatErrorReply("no such thing"), "rlbridge/1 error no such thing");
}

}  // namespace
}  // namespace rlbridge::proxies
