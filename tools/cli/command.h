// The rlbridge subcommands. Each command's source file registers itself with one line:
//   RLBRIDGE_COMMAND(AddRunCommand);
// where AddRunCommand(CLI::App& root, int& exit_code) adds the subcommand and its callback.
#pragma once

#include <functional>
#include <vector>

namespace CLI {
class App;
}

namespace rlbridge::cli {

using CommandAdder = void (*)(CLI::App& root, int& exit_code);

std::vector<CommandAdder>& Commands();

struct CommandRegistration {
  explicit CommandRegistration(CommandAdder add) { Commands().push_back(add); }
};

}  // namespace rlbridge::cli

#define RLBRIDGE_COMMAND_CONCAT2(a, b) a##b
#define RLBRIDGE_COMMAND_CONCAT(a, b) RLBRIDGE_COMMAND_CONCAT2(a, b)
#define RLBRIDGE_COMMAND(adder) \
  static const ::rlbridge::cli::CommandRegistration RLBRIDGE_COMMAND_CONCAT(rlbridge_command_, __LINE__){adder}
