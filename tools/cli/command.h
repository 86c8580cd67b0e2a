// The rlbridge subcommands. Each command's source file registers itself with one line:
//   RLBRIDGE_COMMAND(AddRunCommand);
// where AddRunCommand(CLI::App& root, int& exit_code) adds the subcommand and its callback.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

namespace CLI {
class App;
}

namespace rlbridge::cli {

using CommandAdder = void (*)(CLI::App& root, int& exit_code);

std::vector<CommandAdder>& Commands();

// Exit codes every subcommand shares: 0 success, kExitFailed when what it ran failed (a run, a
// check, a session), kExitBadInput for flags or files it refused before starting.
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

// A --*-timeout flag in seconds (a double, as users write them) as the milliseconds the options take.
inline std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
}

struct CommandRegistration {
  explicit CommandRegistration(CommandAdder add) { Commands().push_back(add); }
};

}  // namespace rlbridge::cli

#define RLBRIDGE_COMMAND_CONCAT2(a, b) a##b
#define RLBRIDGE_COMMAND_CONCAT(a, b) RLBRIDGE_COMMAND_CONCAT2(a, b)
#define RLBRIDGE_COMMAND(adder) \
  static const ::rlbridge::cli::CommandRegistration RLBRIDGE_COMMAND_CONCAT(rlbridge_command_, __COUNTER__){adder}
