// What serving an agent and serving an environment share: building the registered component by
// name with its parameters. (Values move to and from the wire through proxies/wire_values.h.)
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/registry.h"
#include "core/types.h"

namespace rlbridge::proxies {

using ParameterValues = std::vector<std::pair<std::string, std::string>>;

// The problem types `name` is registered for; throws std::invalid_argument listing the valid names
// when there is none.
std::vector<ProblemType> RegisteredProblemTypes(ComponentKind kind, std::string_view name);

// "(int state, int action), (double state, int action)".
std::string ProblemTypeList(const std::vector<ProblemType>& types);

// Builds the component and applies the parameters (paths relative to it), then ParametersChanged.
// Throws ParameterError "name: no parameter 'x'...; did you mean ..." or std::invalid_argument.
std::unique_ptr<Component> MakeConfiguredComponent(ComponentKind kind, std::string_view name,
                                                   ProblemType problem_type, const ParameterValues& parameters);

}  // namespace rlbridge::proxies
