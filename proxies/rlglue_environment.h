// RLGlueEnvironment<S, A>: a native environment backed by one remote RL-Glue environment in any
// language. The proxy listens (default 127.0.0.1:4096), accepts that environment's connection and
// plays the core's side to it directly (dotRL's RLGlue proxy, COMPONENTS.md §6.3, for every problem
// type). Registered as environment "rlglue" for all three types:
//
//   rlbridge run --env rlglue --env.port 0 --agent q-learning
//
// Calls and the messages they cause:
//   Description(), first use  accept the remote; with seed_remote, kEnvMessage "rlbridge/1 hello"
//                             and, if it answers with the seed capability, "rlbridge/1 seed N" (N
//                             from this component's stream); kEnvInit -> its Task Spec 3.0, mapped into the
//                             description (a spec of another problem type, or not 3.0, is an error)
//   StartEpisode              kEnvStart -> observation
//   PerformAction(a)          kEnvStep(a) -> terminal, reward, observation (terminal when the flag
//                             is 1, as the reference core tests it, PROTOCOL.md §7)
//   ExperimentEnded           kEnvCleanup, then kRLTerm (its answer read and ignored), close; the
//                             next run's Description() connects again
//
// Observations: ints fill an int state, doubles a double state, and their count must be the
// state's dimensionality. Chars have no place in a native state: they are ignored (one debug log
// per connection). A terminal step may carry an empty observation (dotRL's served environments send
// one); the terminal state then keeps the last observation's values.
//
// Clone() (the experiment's copy for policy presentation) throws: the environment's state lives in
// the remote program, which cannot be copied, and sharing it would let the presentation move the
// learning episode (dotRL's Clone returned the same object, §8 #32). Present with a native
// environment instead.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "codec/wire/encoder.h"
#include "codec/wire/messages.h"
#include "core/component.h"
#include "proxies/remote_peer.h"

namespace rlbridge::proxies {

template <class S, class A>
class RLGlueEnvironment final : public Environment<S, A> {
 public:
  RLGlueEnvironment();

  // Connects on first use (Environment::Description is const; the connection is the proxy's
  // mutable state, as dotRL's GetEnvironmentDescription opened it).
  EnvironmentDescription<S, A> Description() const override;
  void StartEpisode() override;
  double PerformAction(const Action<A>& action) override;
  void ExperimentEnded() override;
  std::unique_ptr<Environment<S, A>> Clone() const override;

  // Binds the listening socket now instead of at the first Description(), and returns the port.
  std::uint16_t Listen();
  std::uint16_t Port() const { return peer_.port(); }
  bool Connected() const { return peer_.connected(); }
  // The remote's kEnvInit answer, verbatim ("" before connecting).
  const std::string& TaskSpecText() const { return task_spec_text_; }

 private:
  void Connect() const;
  const std::string& ExchangeMessage(const std::string& text) const;
  void TakeObservation(wire::Code code, const wire::AbstractType& observation, bool terminal);

  ListenParameters listen_{this};
  mutable RemotePeer peer_;
  mutable wire::Encoder encoder_;
  // One reply slot per request kind, so each parse reuses its vectors: no allocation per step.
  mutable wire::EnvReply start_reply_, step_reply_, other_reply_;
  mutable std::optional<EnvironmentDescription<S, A>> description_;
  mutable std::string task_spec_text_;
  mutable bool chars_noted_ = false;
};

using RLGlueEnvironmentII = RLGlueEnvironment<int, int>;
using RLGlueEnvironmentDI = RLGlueEnvironment<double, int>;
using RLGlueEnvironmentDD = RLGlueEnvironment<double, double>;

extern template class RLGlueEnvironment<int, int>;
extern template class RLGlueEnvironment<double, int>;
extern template class RLGlueEnvironment<double, double>;

}  // namespace rlbridge::proxies
