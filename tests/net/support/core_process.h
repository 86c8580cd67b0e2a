// The real `rlbridge core` binary on ephemeral ports: started with `--port 0` (once per port),
// ready once it has printed "RL-Glue is listening for connections on port=N" for each (the ports
// are read from those lines).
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
  explicit CoreProcess(const std::vector<std::string>& extra_arguments = {}, int port_count = 1);

  std::uint16_t port() const { return ports_.front(); }
  const std::vector<std::uint16_t>& ports() const { return ports_; }
  ChildProcess& process() { return process_; }
  bool Running() { return process_.Running(); }

 private:
  ChildProcess process_;
  std::vector<std::uint16_t> ports_;
};

}  // namespace rlbridge::testing
