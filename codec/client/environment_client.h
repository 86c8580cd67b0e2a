// The environment side of RL-Glue: connect to a core as an environment and answer its requests
// with a handler, like the C codec's environment loop (RL_client_environment.c).
// Actions arrive as references into the loop's decoder (valid during the call); observations go
// back as views (of the handler's reusable wire::AbstractType or of native arrays).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "codec/client/connection_options.h"
#include "codec/client/transport.h"
#include "codec/wire/types.h"

namespace rlbridge::client {

// reward_observation_terminal, as the environment hands it back (PROTOCOL.md §7). terminal is an
// int on the wire: the reference core treats only 1 as terminal.
struct EnvStepOutcome {
  std::int32_t terminal = 0;
  double reward = 0;
  wire::AbstractTypeView observation;
};

class EnvironmentHandler {
 public:
  virtual ~EnvironmentHandler() = default;
  virtual std::string EnvInit() = 0;  // the task spec
  // Returned views must stay valid until the handler is called again.
  virtual wire::AbstractTypeView EnvStart() = 0;
  virtual EnvStepOutcome EnvStep(const wire::AbstractType& action) = 0;
  virtual void EnvCleanup() {}
  virtual std::string EnvMessage(std::string_view /*text*/) { return {}; }
};

Transport ConnectEnvironment(const ConnectionOptions& options);

// Serves requests until kRLTerm (answered with `35, 0`); throws ClientError on EOF or bad bytes.
void RunEnvironment(Transport& connection, EnvironmentHandler& handler, const wire::Limits& limits = {});
void RunEnvironment(EnvironmentHandler& handler, const ConnectionOptions& options);

}  // namespace rlbridge::client
