// RL-Glue 3 message codes (reference core src/rlglue/network/RL_network.h; PROTOCOL.md §2).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rlbridge::wire {

enum class Code : std::int32_t {
  kExperimentConnection = 1,
  kAgentConnection = 2,
  kEnvironmentConnection = 3,
  kAgentInit = 4,
  kAgentStart = 5,
  kAgentStep = 6,
  kAgentEnd = 7,
  kAgentCleanup = 8,
  kAgentMessage = 10,
  kEnvInit = 11,
  kEnvStart = 12,
  kEnvStep = 13,
  kEnvCleanup = 14,
  kEnvMessage = 19,
  kRLInit = 20,
  kRLStart = 21,
  kRLStep = 22,
  kRLCleanup = 23,
  kRLReturn = 24,
  kRLNumSteps = 25,
  kRLNumEpisodes = 26,
  kRLEpisode = 27,
  kRLAgentMessage = 33,
  kRLEnvMessage = 34,
  kRLTerm = 35,
  // The "experimental" experiment API; only the Java experiment codec sends these.
  kRLEnvStart = 36,
  kRLEnvStep = 37,
  kRLAgentStart = 38,
  kRLAgentStep = 39,
  kRLAgentEnd = 40,
};

// The role a client announces in its first frame.
enum class Role : std::uint8_t { kExperiment, kAgent, kEnvironment };

constexpr std::int32_t ToInt(Code c) { return static_cast<std::int32_t>(c); }

// The constant's name ("kAgentStep"), or std::nullopt for a code RL-Glue does not define.
std::optional<std::string_view> CodeName(std::int32_t code);

// "kAgentStep (6)" or "99 (unknown)": the form every log line and error message uses.
std::string DescribeCode(std::int32_t code);

std::string_view RoleName(Role role);  // "experiment", "agent", "environment"

// The connection-type code a client of this role sends, and back.
Code ConnectionCode(Role role);
std::optional<Role> RoleFromConnectionCode(std::int32_t code);

inline constexpr std::uint16_t kDefaultPort = 4096;
inline constexpr std::string_view kDefaultHost = "127.0.0.1";

}  // namespace rlbridge::wire
