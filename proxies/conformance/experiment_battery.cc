// The experiment battery: the checker is the whole core toward an experiment program, with a
// built-in 5-step chain environment and an agent that always moves right behind codec/relay's
// glue logic, so every reply (counters, RL_episode's step limit, the terminal RL_step's action)
// is what the reference core would send. It records what the program asked for; requests that
// make no sense in order (RL_step before RL_start) are warnings, since the reference allows them.
#include <map>
#include <stdexcept>
#include <variant>

#include "codec/relay/relay.h"
#include "codec/wire/codes.h"
#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "proxies/conformance/battery.h"
#include "proxies/conformance/probe_session.h"

namespace rlbridge::conformance {

namespace {

using wire::AbstractType;

// Cells 0..5; every action moves one cell right, reward -1 per step, terminal on reaching 5: an
// episode is 5 env steps, so RL_num_steps is 5 after a natural end (PROTOCOL.md §6).
class BuiltInChain {
 public:
  static constexpr std::int32_t kLastCell = 5;
  static constexpr std::string_view kTaskSpec =
      "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS INTS (0 5) ACTIONS INTS (0 1) "
      "REWARDS (-1 -1) EXTRA rlbridge check built-in chain";

  wire::EnvReply Answer(const wire::EnvRequest& request) {
    return std::visit(
        [this](const auto& message) -> wire::EnvReply {
          using M = std::decay_t<decltype(message)>;
          if constexpr (std::is_same_v<M, wire::EnvInit>) {
            return wire::EnvInitTaskSpec{.task_spec = std::string(kTaskSpec)};
          } else if constexpr (std::is_same_v<M, wire::EnvStart>) {
            cell_ = 0;
            return wire::EnvStartObservation{.observation = Observation()};
          } else if constexpr (std::is_same_v<M, wire::EnvStep>) {
            cell_ = std::min(cell_ + 1, kLastCell);
            return wire::EnvStepResult{.terminal = cell_ == kLastCell ? 1 : 0, .reward = -1, .observation = Observation()};
          } else if constexpr (std::is_same_v<M, wire::EnvMessage>) {
            return wire::EnvMessageReply{.text = "rlbridge check chain: " + message.text};
          } else if constexpr (std::is_same_v<M, wire::EnvCleanup>) {
            return wire::EnvCleanupDone{};
          } else {
            return wire::TermDone{};
          }
        },
        request);
  }

 private:
  AbstractType Observation() const { return AbstractType{.ints = {cell_}, .doubles = {}, .chars = {}}; }
  std::int32_t cell_ = 0;
};

class BuiltInAgent {
 public:
  wire::AgentReply Answer(const wire::AgentRequest& request) {
    return std::visit(
        [](const auto& message) -> wire::AgentReply {
          using M = std::decay_t<decltype(message)>;
          const AbstractType right{.ints = {1}, .doubles = {}, .chars = {}};
          if constexpr (std::is_same_v<M, wire::AgentInit>) return wire::AgentInitDone{};
          else if constexpr (std::is_same_v<M, wire::AgentStart>) return wire::AgentStartAction{.action = right};
          else if constexpr (std::is_same_v<M, wire::AgentStep>) return wire::AgentStepAction{.action = right};
          else if constexpr (std::is_same_v<M, wire::AgentEnd>) return wire::AgentEndDone{};
          else if constexpr (std::is_same_v<M, wire::AgentCleanup>) return wire::AgentCleanupDone{};
          else if constexpr (std::is_same_v<M, wire::AgentMessage>)
            return wire::AgentMessageReply{.text = "rlbridge check agent: " + message.text};
          else return wire::TermDone{};
        },
        request);
  }
};

// Which requests make no sense where they come, counted per kind. The reference core forwards
// them all (it has no state machine, PROTOCOL.md §5), so these are warnings.
class OrderWatch {
 public:
  void See(wire::Code code) {
    using wire::Code;
    const bool needs_init = code == Code::kRLStart || code == Code::kRLStep || code == Code::kRLEpisode ||
                            code == Code::kRLEnvStart || code == Code::kRLEnvStep || code == Code::kRLAgentStart ||
                            code == Code::kRLAgentStep || code == Code::kRLAgentEnd;
    if (needs_init && !initialized_) Warn(std::string(wire::CodeName(wire::ToInt(code)).value_or("?")) +
                                          " before RL_init (the components were never initialised)");
    if (code == Code::kRLStep && !episode_open_)
      Warn("RL_step with no episode in progress (before RL_start or after a terminal step): the reference core "
           "then steps the environment with an empty or stale action (PROTOCOL.md §5)");
    if (code == Code::kRLInit && initialized_) Warn("RL_init twice without RL_cleanup in between");
    if (code == Code::kRLCleanup && !initialized_) Warn("RL_cleanup without an RL_init before it");
    if (code == Code::kRLInit) initialized_ = true;
    if (code == Code::kRLCleanup) initialized_ = false;
    if (code == Code::kRLStart || code == Code::kRLEnvStart) episode_open_ = true;
    if (code == Code::kRLEpisode) episode_open_ = false;  // it ends (or cuts) the episode it ran
  }
  void Stepped(std::int32_t terminal) {
    if (terminal == 1) episode_open_ = false;
  }
  bool initialized() const { return initialized_; }
  const std::map<std::string, int>& warnings() const { return warnings_; }

 private:
  void Warn(const std::string& what) { ++warnings_[what]; }
  bool initialized_ = false;
  bool episode_open_ = false;
  std::map<std::string, int> warnings_;
};

constexpr wire::Code kExperimentCodes[] = {
    wire::Code::kRLInit,       wire::Code::kRLStart,      wire::Code::kRLStep,       wire::Code::kRLCleanup,
    wire::Code::kRLReturn,     wire::Code::kRLNumSteps,   wire::Code::kRLNumEpisodes, wire::Code::kRLEpisode,
    wire::Code::kRLAgentMessage, wire::Code::kRLEnvMessage, wire::Code::kRLTerm,     wire::Code::kRLEnvStart,
    wire::Code::kRLEnvStep,    wire::Code::kRLAgentStart, wire::Code::kRLAgentStep,  wire::Code::kRLAgentEnd,
};

std::string Name(std::int32_t code) {
  const std::optional<std::string_view> name = wire::CodeName(code);
  return name ? std::string(*name) : "code " + std::to_string(code);
}

// How the session went, filled by the loop and turned into rows afterwards.
struct Transcript {
  int requests = 0;
  std::map<std::int32_t, int> seen;
  std::optional<std::string> undecodable;  // the first request that did not decode
  std::optional<std::string> undefined;    // the first code that is no experiment request
  std::string end;                         // how it ended
  Verdict end_verdict = Verdict::kPass;
};

// Answers one decoded request through the relay and the built-in components; returns the reply
// frame's terminal flag for RL_step / RL_env_step (else 0), and sets `end_session` for kRLTerm.
std::span<const std::uint8_t> Serve(relay::Relay& relay, BuiltInChain& env, BuiltInAgent& agent,
                                    wire::Encoder& encoder, const wire::ExperimentRequest& request,
                                    std::int32_t& terminal, bool& end_session) {
  relay::Action action = relay.OnExperimentRequest(request);
  for (;;) {
    if (const auto* to_env = std::get_if<relay::SendToEnv>(&action)) {
      action = relay.OnEnvReply(env.Answer(*to_env->request));
    } else if (const auto* to_agent = std::get_if<relay::SendToAgent>(&action)) {
      action = relay.OnAgentReply(agent.Answer(*to_agent->request));
    } else if (const auto* reply = std::get_if<relay::ReplyToExperiment>(&action)) {
      end_session = reply->end_session;
      if (const auto* step = std::get_if<wire::RLStepReply>(reply->reply)) terminal = step->terminal;
      if (const auto* step = std::get_if<wire::RLEnvStepReply>(reply->reply)) terminal = step->terminal;
      return encoder.Encode(*reply->reply);
    } else {
      // Our own components cannot fault; if the relay says so, it is the checker's bug.
      throw std::logic_error("rlbridge check: the built-in components broke the relay: " +
                             std::get<relay::Fault>(action).reason);
    }
  }
}

void RunSession(ProbeLink& link, const BatteryOptions& options, Transcript& transcript, OrderWatch& order) {
  relay::Relay relay;
  BuiltInChain env;
  BuiltInAgent agent;
  wire::Encoder encoder;
  wire::ExperimentRequest request;
  for (;;) {
    const Received got = link.Receive(options.reply_timeout);
    switch (got.kind) {
      case Received::Kind::kClosed:
        transcript.end = "the program closed the connection after " + std::to_string(transcript.requests) +
                         " requests, as the reference experiment codecs do";
        return;
      case Received::Kind::kTimedOut:
        transcript.end_verdict = Verdict::kFail;
        transcript.end = "the program went silent without closing: " + got.detail +
                         " after request " + std::to_string(transcript.requests) + " (--reply-timeout)";
        return;
      case Received::Kind::kUndecodable:
      case Received::Kind::kSocketError:
        transcript.end_verdict = Verdict::kFail;
        transcript.end = "the connection broke: " + got.detail;
        if (got.kind == Received::Kind::kUndecodable) transcript.undecodable = "a frame does not frame: " + got.detail;
        return;
      case Received::Kind::kFrame: break;
    }
    ++transcript.requests;
    const std::string which = "request " + std::to_string(transcript.requests) + " (" + wire::DescribeCode(got.code) +
                              ", " + std::to_string(got.payload.size()) + " payload bytes)";
    if (auto error = wire::Parse(got.AsFrame(), wire::Limits{}, request)) {
      const bool code_problem = error->kind == wire::ErrorKind::kUnknownCode || error->kind == wire::ErrorKind::kUnexpectedCode;
      (code_problem ? transcript.undefined : transcript.undecodable) = which + ": " + error->Describe();
      transcript.end_verdict = Verdict::kSkip;
      transcript.end = "the checker closed the connection after " + which +
                       ", which has no defined answer (the reference core crashes on unknown codes)";
      link.Close();
      return;
    }
    ++transcript.seen[got.code];
    order.See(static_cast<wire::Code>(got.code));
    std::int32_t terminal = 0;
    bool end_session = false;
    const auto reply = Serve(relay, env, agent, encoder, request, terminal, end_session);
    if (got.code == wire::ToInt(wire::Code::kRLStep) || got.code == wire::ToInt(wire::Code::kRLEnvStep))
      order.Stepped(terminal);
    std::string why;
    if (!link.Send(reply, why)) {
      transcript.end_verdict = Verdict::kFail;
      transcript.end = "the program was gone when its reply to " + which + " was sent: " + why;
      return;
    }
    if (end_session) {
      transcript.end = "the program sent kRLTerm; the checker answered 35, 0 and closed, as the reference core does";
      link.Close();
      return;
    }
  }
}

}  // namespace

Report RunExperimentBattery(ProbeLink& link, const BatteryOptions& options) {
  Report report("experiment");
  if (!CheckHandshake(link, wire::Role::kExperiment, options.accept_timeout, report)) {
    for (const char* name : {"requests decode", "codes defined", "session end", "commands exercised"})
      report.Add(name, Verdict::kSkip, "not run: no experiment session");
    return report;
  }
  Transcript transcript;
  OrderWatch order;
  RunSession(link, options, transcript, order);

  const std::string count = std::to_string(transcript.requests) + " requests";
  report.Add("requests decode", transcript.undecodable ? Verdict::kFail : Verdict::kPass,
             transcript.undecodable ? *transcript.undecodable + "; expected the layout of its code (PROTOCOL.md §5)"
                                    : "all of the " + count + " with a defined code decoded with their code's layout");
  report.Add("codes defined", transcript.undefined ? Verdict::kFail : Verdict::kPass,
             transcript.undefined ? *transcript.undefined + "; expected an experiment code (20-27, 33-40)"
                                  : "every code was an experiment request (20-27, 33-40)");
  report.Add("session end", transcript.end_verdict, transcript.end);

  std::string exercised, missing;
  for (const wire::Code code : kExperimentCodes) {
    const auto found = transcript.seen.find(wire::ToInt(code));
    std::string& into = found == transcript.seen.end() ? missing : exercised;
    into += (into.empty() ? "" : ", ") + Name(wire::ToInt(code)) +
            (found == transcript.seen.end() ? "" : " x" + std::to_string(found->second));
  }
  report.Add("commands exercised", transcript.seen.empty() ? Verdict::kFail : Verdict::kPass,
             transcript.seen.empty() ? "the program sent no request at all; expected at least RL_init"
                                     : exercised + (missing.empty() ? "" : "; not exercised: " + missing));
  for (const auto& [what, times] : order.warnings())
    report.Note("warning: " + what + (times > 1 ? " (" + std::to_string(times) + " times)" : ""));
  if (order.initialized() && transcript.end_verdict == Verdict::kPass)
    report.Note("warning: the session ended after RL_init without RL_cleanup (the reference core then makes no "
                "cleanup calls, PROTOCOL.md §8)");
  return report;
}

}  // namespace rlbridge::conformance
