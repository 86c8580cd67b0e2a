// The agent side of RL-Glue: connect to a core as an agent and answer its requests with a
// handler, like the C codec's agent loop (RL_client_agent.c) but with C++ types and errors.
//
//   struct Greedy final : rlbridge::client::AgentHandler { ... };
//   Greedy agent;
//   rlbridge::client::RunAgent(agent, rlbridge::client::ConnectionOptions::FromEnvironment());
//
// Observations arrive as references into the loop's decoder (valid during the call); actions go
// back as views, so a handler can point at its own reusable wire::AbstractType or native arrays
// and nothing is allocated per step once buffers are warm.
#pragma once

#include <string>
#include <string_view>

#include "codec/client/connection_options.h"
#include "codec/client/transport.h"
#include "codec/wire/types.h"

namespace rlbridge::client {

class AgentHandler {
 public:
  virtual ~AgentHandler() = default;
  virtual void AgentInit(std::string_view task_spec) = 0;
  // The returned view must stay valid until the handler is called again.
  virtual wire::AbstractTypeView AgentStart(const wire::AbstractType& observation) = 0;
  virtual wire::AbstractTypeView AgentStep(double reward, const wire::AbstractType& observation) = 0;
  virtual void AgentEnd(double reward) = 0;
  virtual void AgentCleanup() {}
  virtual std::string AgentMessage(std::string_view /*text*/) { return {}; }
};

// Connects and sends the agent handshake (kAgentConnection, payload "session=<name>" if named).
Transport ConnectAgent(const ConnectionOptions& options);

// Serves requests until kRLTerm, which it answers with `35, 0` (as the C codec does) before
// returning. Throws ClientError if the core closes without kRLTerm or sends what does not decode.
void RunAgent(Transport& connection, AgentHandler& handler, const wire::Limits& limits = {});
void RunAgent(AgentHandler& handler, const ConnectionOptions& options);

}  // namespace rlbridge::client
