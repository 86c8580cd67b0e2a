#include "codec/wire/codes.h"

#include <string>

namespace rlbridge::wire {

std::optional<std::string_view> CodeName(std::int32_t code) {
  switch (static_cast<Code>(code)) {
    case Code::kExperimentConnection: return "kExperimentConnection";
    case Code::kAgentConnection: return "kAgentConnection";
    case Code::kEnvironmentConnection: return "kEnvironmentConnection";
    case Code::kAgentInit: return "kAgentInit";
    case Code::kAgentStart: return "kAgentStart";
    case Code::kAgentStep: return "kAgentStep";
    case Code::kAgentEnd: return "kAgentEnd";
    case Code::kAgentCleanup: return "kAgentCleanup";
    case Code::kAgentMessage: return "kAgentMessage";
    case Code::kEnvInit: return "kEnvInit";
    case Code::kEnvStart: return "kEnvStart";
    case Code::kEnvStep: return "kEnvStep";
    case Code::kEnvCleanup: return "kEnvCleanup";
    case Code::kEnvMessage: return "kEnvMessage";
    case Code::kRLInit: return "kRLInit";
    case Code::kRLStart: return "kRLStart";
    case Code::kRLStep: return "kRLStep";
    case Code::kRLCleanup: return "kRLCleanup";
    case Code::kRLReturn: return "kRLReturn";
    case Code::kRLNumSteps: return "kRLNumSteps";
    case Code::kRLNumEpisodes: return "kRLNumEpisodes";
    case Code::kRLEpisode: return "kRLEpisode";
    case Code::kRLAgentMessage: return "kRLAgentMessage";
    case Code::kRLEnvMessage: return "kRLEnvMessage";
    case Code::kRLTerm: return "kRLTerm";
    case Code::kRLEnvStart: return "kRLEnvStart";
    case Code::kRLEnvStep: return "kRLEnvStep";
    case Code::kRLAgentStart: return "kRLAgentStart";
    case Code::kRLAgentStep: return "kRLAgentStep";
    case Code::kRLAgentEnd: return "kRLAgentEnd";
  }
  // The switch covers every enumerator; any other int32 is not an RL-Glue code.
  return std::nullopt;
}

std::string DescribeCode(std::int32_t code) {
  std::string text;
  if (auto name = CodeName(code)) {
    text.append(*name).append(" (").append(std::to_string(code)).append(")");
  } else {
    text.append(std::to_string(code)).append(" (unknown)");
  }
  return text;
}

std::string_view RoleName(Role role) {
  switch (role) {
    case Role::kExperiment: return "experiment";
    case Role::kAgent: return "agent";
    case Role::kEnvironment: return "environment";
  }
  return "invalid role";
}

Code ConnectionCode(Role role) {
  switch (role) {
    case Role::kExperiment: return Code::kExperimentConnection;
    case Role::kAgent: return Code::kAgentConnection;
    case Role::kEnvironment: return Code::kEnvironmentConnection;
  }
  return Code::kExperimentConnection;  // unreachable for a valid Role
}

std::optional<Role> RoleFromConnectionCode(std::int32_t code) {
  switch (code) {
    case ToInt(Code::kExperimentConnection): return Role::kExperiment;
    case ToInt(Code::kAgentConnection): return Role::kAgent;
    case ToInt(Code::kEnvironmentConnection): return Role::kEnvironment;
    default: return std::nullopt;
  }
}

}  // namespace rlbridge::wire
