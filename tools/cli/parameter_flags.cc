#include "tools/cli/parameter_flags.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "core/parameter.h"

namespace rlbridge::cli {
namespace {

bool HasParameterRoot(std::string_view path) {
  constexpr std::array<std::string_view, 4> kRoots{"agent.", "env.", "environment.", "experiment."};
  for (auto root : kRoots)
    if (path.starts_with(root) && path.size() > root.size()) return true;
  return false;
}

}  // namespace

std::vector<ParameterSetting> ParseParameterFlags(const std::vector<std::string>& extras,
                                                  const std::vector<std::string>& known_options) {
  std::vector<ParameterSetting> settings;
  for (std::size_t i = 0; i < extras.size(); ++i) {
    const std::string& argument = extras[i];
    const std::string_view flag = std::string_view(argument).substr(0, argument.find('='));
    if (!flag.starts_with("--") || !HasParameterRoot(flag.substr(2))) {
      std::string message = "unexpected argument '" + argument + "'";
      if (flag.starts_with("-"))
        if (auto closest = ClosestName(flag, known_options)) message += "; did you mean '" + *closest + "'?";
      throw std::invalid_argument(message + " (parameters: --agent.NAME VALUE, --env.NAME VALUE, --param PATH=VALUE)");
    }
    // `--agent.accept-timeout` is `--agent.accept_timeout`: flags are spelt with dashes
    // (`check --accept-timeout`), parameter names with underscores, and either form is accepted.
    std::string path(flag.substr(2));
    std::replace(path.begin() + static_cast<std::ptrdiff_t>(path.find('.')), path.end(), '-', '_');
    if (flag.size() < argument.size()) {
      settings.emplace_back(path, argument.substr(flag.size() + 1));
    } else if (i + 1 < extras.size() && !extras[i + 1].starts_with("--")) {
      settings.emplace_back(path, extras[++i]);
    } else {
      throw std::invalid_argument(argument + " needs a value (" + argument + " VALUE or " + argument + "=VALUE)");
    }
  }
  return settings;
}

ParameterSetting ParseParameterAssignment(std::string_view text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0)
    throw std::invalid_argument("--param " + std::string(text) + ": expected PATH=VALUE, e.g. agent.epsilon=0.2");
  return {std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

}  // namespace rlbridge::cli
