// Parameters on the run command line: `--agent.epsilon 0.2`, `--agent.epsilon=0.2` (roots agent,
// env, environment, experiment) and `--param agent.epsilon=0.2`. CLI11 leaves the first two forms
// as extra arguments, which these functions turn into (path, value) pairs. A name may be written
// with dashes as well as with the parameters' underscores: --agent.accept-timeout = --agent.accept_timeout.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rlbridge::cli {

using ParameterSetting = std::pair<std::string, std::string>;

// Throws std::invalid_argument for an argument that is not a parameter flag, naming the closest of
// `known_options` ("--episodes") when it looks like a misspelt option, or for a flag without value.
std::vector<ParameterSetting> ParseParameterFlags(const std::vector<std::string>& extras,
                                                  const std::vector<std::string>& known_options);

// "agent.epsilon=0.2" -> ("agent.epsilon", "0.2"); throws std::invalid_argument without '='.
ParameterSetting ParseParameterAssignment(std::string_view text);

}  // namespace rlbridge::cli
