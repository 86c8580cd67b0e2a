// The real `rlbridge core` binary on an ephemeral port: started with `--port 0`, ready once it
// has printed "RL-Glue is listening for connections on port=N" (the port is read from that line).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tests/net/support/child_process.h"

namespace rlbridge::testing {

// The path of the binary under test, from the build (compile definition RLBRIDGE_BINARY).
const char* RlbridgeBinary();

class CoreProcess {
 public:
  // Throws std::runtime_error (failing the test with the reason) if the core does not print its
  // port within a bounded wait.
  explicit CoreProcess(const std::vector<std::string>& extra_arguments = {});

  std::uint16_t port() const { return port_; }
  ChildProcess& process() { return process_; }
  bool Running() { return process_.Running(); }

 private:
  ChildProcess process_;
  std::uint16_t port_ = 0;
};

}  // namespace rlbridge::testing
