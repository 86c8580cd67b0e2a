#include "proxies/rlglue_environment.h"

#include <stdexcept>
#include <variant>

#include <spdlog/spdlog.h>

#include "codec/taskspec/taskspec.h"
#include "core/registry.h"
#include "proxies/control_messages.h"
#include "proxies/description_taskspec.h"
#include "proxies/wire_values.h"

namespace rlbridge::proxies {

namespace {

constexpr const char* kEnvironmentProxyName = "rlglue environment proxy";

bool Lists(const std::optional<std::vector<ControlVerb>>& capabilities, ControlVerb verb) {
  if (!capabilities) return false;
  for (ControlVerb honoured : *capabilities)
    if (honoured == verb) return true;
  return false;
}

}  // namespace

template <class S, class A>
RLGlueEnvironment<S, A>::RLGlueEnvironment() : peer_(wire::Role::kEnvironment, kEnvironmentProxyName) {}

template <class S, class A>
std::uint16_t RLGlueEnvironment<S, A>::Listen() {
  peer_.Listen(listen_.Options());
  return peer_.port();
}

template <class S, class A>
const std::string& RLGlueEnvironment<S, A>::ExchangeMessage(const std::string& text) const {
  peer_.Send(encoder_.EncodeString(wire::Code::kEnvMessage, text), wire::Code::kEnvMessage);
  peer_.ReceiveReply(wire::Code::kEnvMessage, other_reply_);
  return std::get<wire::EnvMessageReply>(other_reply_).text;
}

template <class S, class A>
void RLGlueEnvironment<S, A>::Connect() const {
  if (peer_.connected() && description_) return;
  peer_.Listen(listen_.Options());
  peer_.Accept();
  chars_noted_ = false;
  description_.reset();

  if (listen_.SeedRemote()) {
    const std::string hello_reply = ExchangeMessage(FormatControlCommand({.verb = ControlVerb::kHello}));
    const auto capabilities = ParseHelloReply(hello_reply);
    spdlog::info("{}: connected; it answered '{}' to hello: {}", peer_.who(), hello_reply,
                 capabilities ? "an rlbridge peer" : "a stock RL-Glue environment (no seeding)");
    // Before kEnvInit, so whatever the remote draws while it initialises is reproducible too.
    if (Lists(capabilities, ControlVerb::kSeed) && this->BoundRng() != nullptr) {
      const std::string command =
          FormatControlCommand({.verb = ControlVerb::kSeed, .seed = DrawSeed(*this->BoundRng())});
      const std::string& reply = ExchangeMessage(command);
      if (!IsControlOkReply(reply))
        peer_.Fail("answered '" + reply + "' to '" + command + "' although its hello reply '" + hello_reply +
                   "' lists seed");
    }
  } else {
    spdlog::info("{}: connected", peer_.who());
  }

  peer_.Send(encoder_.EncodeEmpty(wire::Code::kEnvInit), wire::Code::kEnvInit);
  peer_.ReceiveReply(wire::Code::kEnvInit, other_reply_);
  task_spec_text_ = std::get<wire::EnvInitTaskSpec>(other_reply_).task_spec;

  const taskspec::ParseResult parsed = taskspec::Parse(task_spec_text_);
  if (const auto* other = std::get_if<taskspec::NotTaskSpec3>(&parsed)) {
    peer_.Fail("answered kEnvInit with " + QuoteTaskSpec(task_spec_text_) + ", which is not a Task Spec 3.0 (" +
                   (other->version ? "VERSION " + *other->version : std::string("no VERSION word")) +
                   "); rlbridge reads the spaces from 'VERSION RL-Glue-3.0 ...'",
               "make the remote environment answer env_init with a Task Spec 3.0");
  }
  if (const auto* error = std::get_if<taskspec::ParseError>(&parsed)) {
    peer_.Fail("its task spec " + QuoteTaskSpec(task_spec_text_) + " does not parse: " + error->Message(),
               "fix the remote environment's task spec");
  }
  const auto& spec = std::get<taskspec::TaskSpec>(parsed);
  const ProblemType needed = ProblemTypeOf<S, A>();
  if (!FitsProblemType(spec, needed)) {
    peer_.Fail("its task spec declares " + DescribeShape(spec) + ", which is not the " + needed.Name() +
                   " problem this run was built for",
               "pick an agent of the remote environment's problem type (int states need "
               "OBSERVATIONS INTS only, double states DOUBLES only; likewise ACTIONS)");
  }
  try {
    description_ = DescriptionFromTaskSpec<S, A>(spec, kEnvironmentProxyName);
  } catch (const TaskSpecMismatch& mismatch) {
    peer_.Fail(std::string("its task spec cannot be used: ") + mismatch.what(),
               "fix the remote environment's task spec");
  }
}

template <class S, class A>
EnvironmentDescription<S, A> RLGlueEnvironment<S, A>::Description() const {
  Connect();
  return *description_;
}

template <class S, class A>
void RLGlueEnvironment<S, A>::TakeObservation(wire::Code code, const wire::AbstractType& observation, bool terminal) {
  if (!observation.chars.empty() && !chars_noted_) {
    spdlog::debug("{}: observations carry {} chars, which a native state cannot hold; they are ignored", peer_.who(),
                  observation.chars.size());
    chars_noted_ = true;
  }
  const std::size_t dimensionality = description_->state.Dimensionality();
  const bool empty = observation.ints.empty() && observation.doubles.empty();
  if (!(terminal && empty) && !CopyObservation<S>(observation, dimensionality, this->current_state_)) {
    peer_.Fail("answered " + wire::DescribeCode(wire::ToInt(code)) + " with an observation of " +
               DescribeContents(observation) + ", but its task spec declares " + DescribeNeed<S>(dimensionality) +
               " (chars are ignored)",
               "make the remote environment send observations of the declared types and count");
  }
  this->current_state_.SetTerminal(terminal);
}

template <class S, class A>
void RLGlueEnvironment<S, A>::StartEpisode() {
  Connect();
  peer_.Send(encoder_.EncodeEmpty(wire::Code::kEnvStart), wire::Code::kEnvStart);
  peer_.ReceiveReply(wire::Code::kEnvStart, start_reply_);
  TakeObservation(wire::Code::kEnvStart, std::get<wire::EnvStartObservation>(start_reply_).observation, false);
}

template <class S, class A>
double RLGlueEnvironment<S, A>::PerformAction(const Action<A>& action) {
  peer_.Send(encoder_.EncodeAbstractType(wire::Code::kEnvStep, ViewOfValues<A>(action.Values())),
             wire::Code::kEnvStep);
  peer_.ReceiveReply(wire::Code::kEnvStep, step_reply_);
  const auto& result = std::get<wire::EnvStepResult>(step_reply_);
  // Only 1 ends the episode: the reference core tests `terminal == 1` (PROTOCOL.md §7).
  TakeObservation(wire::Code::kEnvStep, result.observation, result.terminal == 1);
  return result.reward;
}

template <class S, class A>
void RLGlueEnvironment<S, A>::ExperimentEnded() {
  description_.reset();  // the next run connects (and initialises) again
  if (!peer_.connected()) return;  // never connected, or already closed by an error
  peer_.Send(encoder_.EncodeEmpty(wire::Code::kEnvCleanup), wire::Code::kEnvCleanup);
  peer_.ReceiveReply(wire::Code::kEnvCleanup, other_reply_);
  peer_.Terminate();
}

template <class S, class A>
std::unique_ptr<Environment<S, A>> RLGlueEnvironment<S, A>::Clone() const {
  throw std::runtime_error(std::string(kEnvironmentProxyName) + ": policy presentation needs a copy of the environment, but a "
                           "remote environment cannot be copied (its state lives in the remote program, and "
                           "sharing it would move the learning episode); run without presentation "
                           "(experiment.presentation_steps=0) or present with a native environment");
}

template class RLGlueEnvironment<int, int>;
template class RLGlueEnvironment<double, int>;
template class RLGlueEnvironment<double, double>;

}  // namespace rlbridge::proxies

RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::proxies::RLGlueEnvironmentII, "rlglue",
                              "a remote RL-Glue environment (any language) that connects to this port");
RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::proxies::RLGlueEnvironmentDI, "rlglue",
                              "a remote RL-Glue environment (any language) that connects to this port");
RLBRIDGE_REGISTER_ENVIRONMENT(rlbridge::proxies::RLGlueEnvironmentDD, "rlglue",
                              "a remote RL-Glue environment (any language) that connects to this port");
