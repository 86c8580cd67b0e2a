// The experiment side of RL-Glue: the calls of the C codec's RL_glue.h (RL_init, RL_start,
// RL_step, ...) as methods of one connection object. Like the C codec it connects lazily on the
// first call. Each call sends one request and waits for the reply with the same code; a reply
// with another code throws ClientError{kUnexpectedReply}.
//
// Results that carry observations and actions refer to the object's decode buffers: they stay
// valid until the next call, and the buffers are reused, so a warm Step() does not allocate.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "codec/client/connection_options.h"
#include "codec/client/transport.h"
#include "codec/wire/encoder.h"
#include "codec/wire/messages.h"
#include "codec/wire/parse.h"

namespace rlbridge::client {

struct StartResult {
  const wire::AbstractType& observation;
  const wire::AbstractType& action;
};

// reward_observation_action_terminal (PROTOCOL.md §7). The action of a terminal step is the
// last action the agent gave, as the reference core sends it.
struct StepResult {
  std::int32_t terminal;
  double reward;
  const wire::AbstractType& observation;
  const wire::AbstractType& action;
};

struct EnvStepResult {
  std::int32_t terminal;
  double reward;
  const wire::AbstractType& observation;
};

class Experiment {
 public:
  explicit Experiment(ConnectionOptions options);

  // Connects now instead of on the first call (e.g. to fail early when no core is up).
  void Connect();

  std::string Init();  // the task spec
  StartResult Start();
  StepResult Step();
  void Cleanup();
  double Return();
  std::int32_t NumSteps();
  std::int32_t NumEpisodes();
  // Runs a whole episode inside the core: 0 = no step limit, n = at most n-1 env steps
  // (PROTOCOL.md §6). Returns the terminal flag (1 natural end, 0 cut off).
  std::int32_t Episode(std::uint32_t max_steps);
  std::string AgentMessage(std::string_view text);
  std::string EnvMessage(std::string_view text);

  // The "experimental" calls (codes 36-40), which only the Java codec sends; the core forwards
  // them to one side without touching the other.
  const wire::AbstractType& EnvStart();
  EnvStepResult EnvStep(wire::AbstractTypeView action);
  const wire::AbstractType& AgentStart(wire::AbstractTypeView observation);
  const wire::AbstractType& AgentStep(double reward, wire::AbstractTypeView observation);
  void AgentEnd(double reward);

  // Ends the session the way the reference experiment codecs do: by closing the socket (the
  // core then sends kRLTerm to agent and environment).
  void Close();
  bool connected() const { return connection_.is_open(); }

 private:
  // Sends `frame` (already encoded by encoder_) and returns the reply if it is a `Reply`.
  template <class Reply>
  const Reply& Call(std::span<const std::uint8_t> frame);
  void EnsureConnected();

  ConnectionOptions options_;
  Transport connection_;
  wire::Encoder encoder_;
  wire::Decoder<wire::ExperimentReply> replies_;
};

}  // namespace rlbridge::client
