#include "tests/net/support/core_process.h"

#include <chrono>
#include <stdexcept>

namespace rlbridge::testing {

namespace {

std::vector<std::string> CoreCommand(const std::vector<std::string>& extra_arguments, int port_count) {
  std::vector<std::string> argv{RlbridgeBinary(), "core"};
  for (int i = 0; i < port_count; ++i) argv.insert(argv.end(), {"--port", "0"});
  argv.insert(argv.end(), extra_arguments.begin(), extra_arguments.end());
  return argv;
}

}  // namespace

const char* RlbridgeBinary() {
#ifdef RLBRIDGE_BINARY
  return RLBRIDGE_BINARY;
#else
#error "tests of the core need RLBRIDGE_BINARY, the path of the built rlbridge"
#endif
}

CoreProcess::CoreProcess(const std::vector<std::string>& extra_arguments, int port_count)
    : process_(CoreCommand(extra_arguments, port_count)) {
  constexpr auto kStartupDeadline = std::chrono::seconds(20);
  const std::string ready = "RL-Glue is listening for connections on port=";
  while (static_cast<int>(ports_.size()) < port_count) {
    auto port_text = process_.WaitForLineStartingWith(ready, kStartupDeadline);
    if (!port_text) {
      throw std::runtime_error(std::string(RlbridgeBinary()) + " core with " + std::to_string(port_count) +
                               " --port 0 printed '" + ready + "N' " + std::to_string(ports_.size()) +
                               " time(s) within 20 s" + (process_.Running() ? "" : " (it exited)"));
    }
    const unsigned long port = std::stoul(*port_text);
    if (port == 0 || port > 65535) throw std::runtime_error("core printed an invalid port: " + *port_text);
    ports_.push_back(static_cast<std::uint16_t>(port));
  }
  process_.ForwardStdoutToStderr();
}

}  // namespace rlbridge::testing
