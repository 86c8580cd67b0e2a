#include "proxies/rlglue_agent.h"

#include <stdexcept>
#include <variant>

#include <spdlog/spdlog.h>

#include "core/registry.h"
#include "proxies/description_taskspec.h"
#include "proxies/wire_values.h"

namespace rlbridge::proxies {

namespace {

constexpr const char* kAgentProxyName = "rlglue agent proxy";

// A reply quoted in an error: whole if short, else its start.
std::string Quote(const std::string& text) {
  constexpr std::size_t kLimit = 80;
  return "'" + (text.size() <= kLimit ? text : text.substr(0, kLimit) + "...") + "'";
}

}  // namespace

template <class S, class A>
RLGlueAgent<S, A>::RLGlueAgent() : peer_(wire::Role::kAgent, kAgentProxyName) {}

template <class S, class A>
std::uint16_t RLGlueAgent<S, A>::Listen() {
  peer_.Listen(listen_.Options());
  return peer_.port();
}

template <class S, class A>
bool RLGlueAgent<S, A>::Honours(ControlVerb verb) const {
  if (!capabilities_) return false;
  for (ControlVerb honoured : *capabilities_)
    if (honoured == verb) return true;
  return false;
}

template <class S, class A>
bool RLGlueAgent<S, A>::SupportsPresentation() const {
  return Honours(ControlVerb::kFreezeLearning) && Honours(ControlVerb::kUnfreezeLearning);
}

template <class S, class A>
const std::string& RLGlueAgent<S, A>::ExchangeMessage(const std::string& text) {
  peer_.Send(encoder_.EncodeString(wire::Code::kAgentMessage, text), wire::Code::kAgentMessage);
  peer_.ReceiveReply(wire::Code::kAgentMessage, other_reply_);
  return std::get<wire::AgentMessageReply>(other_reply_).text;
}

template <class S, class A>
void RLGlueAgent<S, A>::SendControl(ControlVerb verb, std::uint64_t seed) {
  const std::string command = FormatControlCommand({.verb = verb, .seed = seed});
  const std::string& reply = ExchangeMessage(command);
  if (!IsControlOkReply(reply))
    peer_.Fail("answered " + Quote(reply) + " to '" + command + "' although its hello reply " + Quote(hello_reply_) +
               " lists " + std::string(VerbName(verb)));
}

template <class S, class A>
void RLGlueAgent<S, A>::Connect() {
  if (peer_.connected()) return;
  peer_.Listen(listen_.Options());
  peer_.Accept();
  frozen_ = false;
  hello_sent_ = false;
  hello_reply_.clear();
  capabilities_.reset();
  if (!listen_.SeedRemote()) {
    spdlog::info("{}: connected", peer_.who());
    return;
  }
  Hello();
  // Before kAgentInit, so whatever the remote draws while it initialises is reproducible too.
  if (Honours(ControlVerb::kSeed) && this->BoundRng() != nullptr)
    SendControl(ControlVerb::kSeed, DrawSeed(*this->BoundRng()));
}

template <class S, class A>
void RLGlueAgent<S, A>::Hello() {
  if (hello_sent_) return;
  hello_sent_ = true;
  hello_reply_ = ExchangeMessage(FormatControlCommand({.verb = ControlVerb::kHello}));
  capabilities_ = ParseHelloReply(hello_reply_);
  spdlog::info("{}: connected; it answered '{}' to hello: {}", peer_.who(), hello_reply_,
               capabilities_ ? "an rlbridge peer" : "a stock RL-Glue agent (no presentation, no seeding)");
}

template <class S, class A>
void RLGlueAgent<S, A>::ExperimentStarted(const EnvironmentDescription<S, A>& description) {
  // Written before waiting for the remote, so an unwritable description fails at once.
  std::string task_spec;
  try {
    task_spec = EmitTaskSpec(description);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(std::string(kAgentProxyName) + ": the environment's description cannot be written as the " +
                             "Task Spec 3.0 the remote agent needs (" + error.what() +
                             "); fix the environment's description");
  }
  Connect();
  action_dimensionality_ = description.action.Dimensionality();
  action_.Resize(action_dimensionality_);
  peer_.Send(encoder_.EncodeString(wire::Code::kAgentInit, task_spec), wire::Code::kAgentInit);
  peer_.ReceiveReply(wire::Code::kAgentInit, other_reply_);
  phase_ = Phase::kAwaitingStart;
  pending_reward_ = 0;
}

template <class S, class A>
void RLGlueAgent<S, A>::ResumeLearning() {
  if (!frozen_) return;
  SendControl(ControlVerb::kUnfreezeLearning);
  frozen_ = false;
}

template <class S, class A>
void RLGlueAgent<S, A>::EpisodeStarted(const State<S>& /*state*/) {
  phase_ = Phase::kAwaitingStart;
}

template <class S, class A>
wire::AbstractTypeView RLGlueAgent<S, A>::ViewOf(const State<S>& state) const {
  return ViewOfValues<S>(state.Values());
}

template <class S, class A>
const Action<A>& RLGlueAgent<S, A>::TakeAction(wire::Code code, const wire::AbstractType& action) {
  if (!CopyValues<A>(action, action_dimensionality_, /*chars_allowed=*/false, action_)) {
    peer_.Fail("answered " + wire::DescribeCode(wire::ToInt(code)) + " with an action of " +
               DescribeContents(action) + ", but the task spec it was given declares " +
               DescribeNeed<A>(action_dimensionality_) + " and nothing else",
               "make the remote agent answer with actions of the declared types and count");
  }
  return action_;
}

template <class S, class A>
const Action<A>& RLGlueAgent<S, A>::RequestAction(wire::Code code, double reward, const State<S>& state,
                                                  wire::AgentReply& slot) {
  const wire::AbstractTypeView observation = ViewOf(state);
  peer_.Send(code == wire::Code::kAgentStart ? encoder_.EncodeAbstractType(code, observation)
                                             : encoder_.EncodeRewardAbstractType(code, reward, observation),
             code);
  peer_.ReceiveReply(code, slot);
  // ReceiveReply checked the code, which decides the alternative.
  const wire::AbstractType& action = code == wire::Code::kAgentStart ? std::get<wire::AgentStartAction>(slot).action
                                                                     : std::get<wire::AgentStepAction>(slot).action;
  return TakeAction(code, action);
}

template <class S, class A>
const Action<A>& RLGlueAgent<S, A>::GetActionWhenLearning(const State<S>& state) {
  ResumeLearning();
  if (phase_ == Phase::kAwaitingStart) {
    const Action<A>& action = RequestAction(wire::Code::kAgentStart, 0, state, start_reply_);
    phase_ = Phase::kInEpisode;
    return action;
  }
  return RequestAction(wire::Code::kAgentStep, pending_reward_, state, step_reply_);
}

template <class S, class A>
void RLGlueAgent<S, A>::Learn(const Sample<S, A>& sample) {
  pending_reward_ = sample.reward;
  if (!sample.IsTerminal()) return;
  ResumeLearning();
  peer_.Send(encoder_.Encode(wire::AgentEnd{.reward = sample.reward}), wire::Code::kAgentEnd);
  peer_.ReceiveReply(wire::Code::kAgentEnd, other_reply_);
  phase_ = Phase::kAwaitingStart;
}

template <class S, class A>
void RLGlueAgent<S, A>::EpisodeEnded() {
  if (phase_ == Phase::kInEpisode)
    spdlog::debug("{}: episode cut off without a terminal state; RL-Glue has no message for that, so the next "
                  "episode starts with kAgentStart (as the reference core's RL_episode does)",
                  peer_.who());
  phase_ = Phase::kAwaitingStart;
}

template <class S, class A>
void RLGlueAgent<S, A>::ExperimentEnded() {
  if (!peer_.connected()) return;  // never connected, or already closed by an error
  peer_.Send(encoder_.EncodeEmpty(wire::Code::kAgentCleanup), wire::Code::kAgentCleanup);
  peer_.ReceiveReply(wire::Code::kAgentCleanup, other_reply_);
  peer_.Terminate();
  frozen_ = false;
  phase_ = Phase::kAwaitingStart;
}

template <class S, class A>
const Action<A>& RLGlueAgent<S, A>::GetActionWhenNotLearning(const State<S>& state) {
  if (!peer_.connected())
    throw std::runtime_error(std::string(kAgentProxyName) + ": policy presentation asked for an action, but no remote "
                             "agent is connected (it connects when the experiment starts); start the run first");
  Hello();
  if (!SupportsPresentation())
    throw std::runtime_error("the " + peer_.who() + " does not support policy presentation (it answered " +
                             Quote(hello_reply_) + " to '" + FormatControlCommand({.verb = ControlVerb::kHello}) +
                             "'); run without presentation (experiment.presentation_steps=0)");
  if (!frozen_) {
    SendControl(ControlVerb::kFreezeLearning);
    frozen_ = true;
  }
  return RequestAction(wire::Code::kAgentStart, 0, state, start_reply_);
}

template class RLGlueAgent<int, int>;
template class RLGlueAgent<double, int>;
template class RLGlueAgent<double, double>;

}  // namespace rlbridge::proxies

RLBRIDGE_REGISTER_AGENT(rlbridge::proxies::RLGlueAgentII, "rlglue",
                        "a remote RL-Glue agent (any language) that connects to this port");
RLBRIDGE_REGISTER_AGENT(rlbridge::proxies::RLGlueAgentDI, "rlglue",
                        "a remote RL-Glue agent (any language) that connects to this port");
RLBRIDGE_REGISTER_AGENT(rlbridge::proxies::RLGlueAgentDD, "rlglue",
                        "a remote RL-Glue agent (any language) that connects to this port");
