// Control messages: how an rlbridge proxy asks a served rlbridge component to stop learning for a
// policy presentation or to reseed its randomness, using only RL-Glue's free-text agent_message /
// env_message (PROTOCOL.md §5, codes 33/34 -> 10/19). Nothing new goes on the wire, so a stock peer
// (any codec) just answers its usual reply ("" for the reference skeletons), and a proxy reads any
// reply that is not ours as "not supported" and falls back to plain RL-Glue.
//
// Grammar (version 1). Tokens are separated by one or more spaces; the first token is the prefix.
//
//   command := "rlbridge/1" SP verb
//   verb    := "hello"                  ask which commands the peer honours
//            | "freeze-learning"        agent: until unfreeze, agent_start/agent_step answer with
//                                       GetActionWhenNotLearning and nothing is learned or recorded,
//                                       so a presentation episode can be interleaved and the
//                                       learning episode resumes exactly where it stopped
//            | "unfreeze-learning"      agent: learn again
//            | "seed" SP uint64         agent or environment: rebind the component's Rng to a fresh
//                                       stream seeded with this value (decimal, 0..2^64-1)
//
//   reply   := "rlbridge/1 ok" [SP capability]*     done; for hello, the commands honoured
//            | "rlbridge/1 error" SP text           ours, but not done (unknown verb, bad seed,
//                                                   another version); the component is unchanged
//   anything else (e.g. "")                         not an rlbridge peer: nothing was done
//
// Examples: "rlbridge/1 hello" -> "rlbridge/1 ok freeze-learning unfreeze-learning seed" from a
// served agent, "rlbridge/1 ok seed" from a served environment; "rlbridge/1 seed 12345" ->
// "rlbridge/1 ok". A message whose first token does not start with "rlbridge/" is not a control
// message; a served component answers it with "" like the reference codecs (PROTOCOL.md §7).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rlbridge::proxies {

inline constexpr std::string_view kControlPrefix = "rlbridge/1";
inline constexpr std::string_view kControlOkReply = "rlbridge/1 ok";
inline constexpr std::string_view kControlErrorReplyPrefix = "rlbridge/1 error";
// The verbs, as written on the wire; also the capability names a hello reply lists.
inline constexpr std::string_view kHelloVerb = "hello";
inline constexpr std::string_view kFreezeLearningVerb = "freeze-learning";
inline constexpr std::string_view kUnfreezeLearningVerb = "unfreeze-learning";
inline constexpr std::string_view kSeedVerb = "seed";

enum class ControlVerb { kHello, kFreezeLearning, kUnfreezeLearning, kSeed };

struct ControlCommand {
  ControlVerb verb = ControlVerb::kHello;
  std::uint64_t seed = 0;  // only for kSeed

  friend bool operator==(const ControlCommand&, const ControlCommand&) = default;
};

// What a received agent_message / env_message text is.
struct ParsedControlMessage {
  enum class Kind {
    kNotControl,  // not addressed to rlbridge: answer as a stock peer would ("")
    kCommand,     // a well-formed command: `command` holds it
    kMalformed,   // starts with "rlbridge/" but is not a valid version-1 command: `problem` says why
  };
  Kind kind = Kind::kNotControl;
  ControlCommand command;
  std::string problem;
};

ParsedControlMessage ParseControlMessage(std::string_view text);

// "rlbridge/1 seed 12345" etc.; ParseControlMessage(FormatControlCommand(c)).command == c.
std::string FormatControlCommand(const ControlCommand& command);

// Replies a served component sends.
std::string FormatHelloReply(const std::vector<ControlVerb>& honoured);  // "rlbridge/1 ok seed ..."
std::string FormatErrorReply(std::string_view problem);                   // "rlbridge/1 error ..."

// Reading a reply on the proxy side.
// True only for an ok reply ("rlbridge/1 ok", with or without capabilities).
bool IsControlOkReply(std::string_view reply);
// The capabilities of an ok reply to hello; nullopt when the reply is not an rlbridge ok (a stock
// peer: nothing is supported). Unknown capability words (from a newer peer) are skipped.
std::optional<std::vector<ControlVerb>> ParseHelloReply(std::string_view reply);

std::string_view VerbName(ControlVerb verb);

}  // namespace rlbridge::proxies
