// RLGlueAgent<S, A>: a native agent backed by one remote RL-Glue agent in any language. The proxy
// listens (default 127.0.0.1:4096), accepts that agent's connection and plays the core's side to it
// directly: one network hop per step (dotRL's RLGlueAgent, COMPONENTS.md §6.3, but for every
// problem type and with every error caught). Registered as agent "rlglue" for all three types:
//
//   rlbridge run --env grid --agent rlglue --agent.port 0
//
// Calls and the messages they cause:
//   ExperimentStarted(d)      accept the remote if not connected; with seed_remote, kAgentMessage
//                             "rlbridge/1 hello" and, if it answers with the seed capability,
//                             "rlbridge/1 seed N" (N from this component's stream); then kAgentInit
//                             with d as a Task Spec 3.0. A stock remote gets no control message it
//                             did not ask for.
//   first action of episode   kAgentStart(observation) -> action
//   later actions             kAgentStep(reward of the previous step, observation) -> action
//   Learn(terminal sample)    kAgentEnd(reward); a non-terminal sample only stores its reward
//   EpisodeEnded, cut off     nothing: RL-Glue has no message for an episode cut by a step limit;
//                             like the reference core's RL_episode (PROTOCOL.md §6), the next
//                             episode simply begins with kAgentStart
//   ExperimentEnded           kAgentCleanup, then kRLTerm (its answer read and ignored), close
//
// Policy presentation (GetActionWhenNotLearning) sends hello at its first request (if not sent yet)
// and needs a remote that answered it with
// freeze-learning and unfreeze-learning (an rlbridge-served agent): the proxy sends
// freeze-learning, then asks each presentation state with kAgentStart (while frozen the remote
// records nothing, so no reward is made up for it), and unfreeze-learning before the next learning
// message; the learning episode then resumes where it stopped. A stock remote cannot be asked
// without disturbing its learning, so presentation throws, naming the remote and its hello answer.
//
// Actions from the wire are checked against the description: an int action must arrive as exactly
// that many ints and nothing else, a double action as doubles. Anything else ends the run with an
// error naming the remote and the message.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "codec/wire/encoder.h"
#include "codec/wire/messages.h"
#include "core/component.h"
#include "proxies/control_messages.h"
#include "proxies/remote_peer.h"

namespace rlbridge::proxies {

template <class S, class A>
class RLGlueAgent final : public Agent<S, A> {
 public:
  RLGlueAgent();

  void ExperimentStarted(const EnvironmentDescription<S, A>& description) override;
  void EpisodeStarted(const State<S>& state) override;
  const Action<A>& GetActionWhenLearning(const State<S>& state) override;
  void Learn(const Sample<S, A>& sample) override;
  void EpisodeEnded() override;
  void ExperimentEnded() override;
  const Action<A>& GetActionWhenNotLearning(const State<S>& state) override;

  // Binds the listening socket now instead of at ExperimentStarted, and returns the port: how a
  // caller that starts the remote itself (a test, the bench) learns an ephemeral port.
  std::uint16_t Listen();
  // The bound port; 0 before Listen or ExperimentStarted.
  std::uint16_t Port() const { return peer_.port(); }
  bool Connected() const { return peer_.connected(); }
  // What the remote answered to hello ("" before connecting); capabilities parsed from it.
  const std::string& HelloReply() const { return hello_reply_; }
  bool SupportsPresentation() const;

 private:
  // Where the remote is in RL-Glue's episode protocol.
  enum class Phase { kAwaitingStart, kInEpisode };

  void Connect();
  // Sends `rlbridge/1 hello` once per connection, when a feature needs the answer.
  void Hello();
  const std::string& ExchangeMessage(const std::string& text);
  bool Honours(ControlVerb verb) const;
  void SendControl(ControlVerb verb, std::uint64_t seed = 0);
  void ResumeLearning();
  // Sends kAgentStart(state), or kAgentStep(reward, state), and returns the checked action.
  const Action<A>& RequestAction(wire::Code code, double reward, const State<S>& state, wire::AgentReply& slot);
  wire::AbstractTypeView ViewOf(const State<S>& state) const;
  const Action<A>& TakeAction(wire::Code code, const wire::AbstractType& action);

  ListenParameters listen_{this};
  RemotePeer peer_;
  wire::Encoder encoder_;
  // One reply slot per request kind, so each parse reuses the same alternative's vectors and a warm
  // episode allocates nothing.
  wire::AgentReply start_reply_, step_reply_, other_reply_;
  Action<A> action_;
  std::size_t action_dimensionality_ = 0;
  Phase phase_ = Phase::kAwaitingStart;
  double pending_reward_ = 0;
  bool frozen_ = false;
  bool hello_sent_ = false;
  std::string hello_reply_;
  std::optional<std::vector<ControlVerb>> capabilities_;
};

using RLGlueAgentII = RLGlueAgent<int, int>;
using RLGlueAgentDI = RLGlueAgent<double, int>;
using RLGlueAgentDD = RLGlueAgent<double, double>;

extern template class RLGlueAgent<int, int>;
extern template class RLGlueAgent<double, int>;
extern template class RLGlueAgent<double, double>;

}  // namespace rlbridge::proxies
