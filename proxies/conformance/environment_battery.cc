// The environment battery. The task spec comes from the environment; when it parses as Task Spec
// 3.0 the nominal actions are drawn inside its ACTIONS and the replies are checked against its
// OBSERVATIONS and REWARDS. The probes (extreme, 600 KB and empty actions) are outside its
// ACTIONS and run last, the empty action (which ends every reference skeleton environment) last
// of all; an environment may refuse them by closing the connection (REFUSED, battery.h), while
// answering with anything but code 13, or hanging, fails.
#include <random>
#include <variant>

#include "codec/taskspec/taskspec.h"
#include "proxies/conformance/battery.h"
#include "proxies/conformance/probe_session.h"

namespace rlbridge::conformance {

namespace {

using wire::AbstractType;


// What the battery acts with when the spec does not say: one int, 0 or 1 (what the reference
// codecs' test agents send to "sample task spec" environments).
taskspec::Space FallbackActions() {
  taskspec::Space space;
  space.ints.push_back({1, {0, 1}});
  return space;
}

std::string Shape(const taskspec::Space& space) {
  return std::to_string(space.NumIntDimensions()) + " int, " + std::to_string(space.NumDoubleDimensions()) +
         " double, " + std::to_string(space.char_count) + " char";
}

bool InsideReward(const taskspec::DoubleRange& range, double reward) {
  if (reward != reward) return false;  // NaN
  return !(range.min.is_value() && reward < range.min.value()) && !(range.max.is_value() && reward > range.max.value());
}

class EnvProbe {
 public:
  explicit EnvProbe(ProbeSession& session) : session_(session), actions_(FallbackActions()) {}

  const std::optional<taskspec::TaskSpec>& spec() const { return spec_; }
  const taskspec::Space& actions() const { return actions_; }
  std::mt19937& rng() { return rng_; }

  // env_init; `text` receives the task spec. Remembers the spec when it parses.
  std::optional<std::string> Init(std::string& text) {
    if (auto failure = session_.Ask(wire::EnvInit{}, reply_)) return failure;
    text = std::get<wire::EnvInitTaskSpec>(reply_).task_spec;
    if (const auto* parsed = std::get_if<taskspec::TaskSpec>(&(parse_ = taskspec::Parse(text)))) {
      spec_ = *parsed;
      actions_ = parsed->actions;
    }
    return std::nullopt;
  }
  std::optional<std::string> Init() {
    std::string ignored;
    return Init(ignored);
  }
  const taskspec::ParseResult& parse() const { return parse_; }

  std::optional<std::string> Start(AbstractType* observation = nullptr) {
    if (auto failure = session_.Ask(wire::EnvStart{}, reply_)) return failure;
    const AbstractType& got = std::get<wire::EnvStartObservation>(reply_).observation;
    if (observation) *observation = got;
    if (spec_)
      if (auto outside = OutsideOf(spec_->observations, got))
        return "sent kEnvStart (12); answered with an observation the task spec's OBSERVATIONS do not allow: " +
               *outside;
    return std::nullopt;
  }

  // env_step(action); the reply must have terminal 0 or 1, and when the spec parses a reward in
  // REWARDS and (unless terminal) an observation in OBSERVATIONS.
  std::optional<std::string> Step(const AbstractType& action, wire::EnvStepResult& result, bool check_spec = true) {
    if (auto failure = session_.Ask(wire::EnvStep{.action = action}, reply_)) return failure;
    result = std::get<wire::EnvStepResult>(reply_);
    const std::string sent = "sent kEnvStep (13) with " + Summary(action) + "; ";
    if (result.terminal != 0 && result.terminal != 1)
      return sent + "answered with terminal = " + std::to_string(result.terminal) +
             "; expected 0 or 1 (the reference core ends an episode only on 1, PROTOCOL.md §7)";
    if (!spec_ || !check_spec) return std::nullopt;
    if (!InsideReward(spec_->reward, result.reward))
      return sent + "answered with reward " + DoubleText(result.reward) + " outside the task spec's REWARDS";
    if (result.terminal == 0)
      if (auto outside = OutsideOf(spec_->observations, result.observation))
        return sent + "answered with an observation the task spec's OBSERVATIONS do not allow: " + *outside;
    return std::nullopt;
  }
  std::optional<std::string> Cleanup() { return session_.Ask(wire::EnvCleanup{}, reply_); }
  std::optional<std::string> Message(std::string text, std::string& answer) {
    if (auto failure = session_.Ask(wire::EnvMessage{.text = std::move(text)}, reply_)) return failure;
    answer = std::get<wire::EnvMessageReply>(reply_).text;
    return std::nullopt;
  }

  // Actions outside the spec: env_init, env_start, then each action (env_start again after a
  // terminal), env_cleanup. A close in answer to an action is a refusal (REFUSED, the session
  // ends); anything else that is not an answer with code 13 fails, as does a close elsewhere.
  Outcome OffSpec(const std::vector<AbstractType>& actions, const std::string& what) {
    if (auto failure = Init()) return Fail(*failure);
    if (auto failure = Start()) return Fail(*failure);
    std::string answers;
    for (const AbstractType& action : actions) {
      wire::EnvStepResult result;
      if (auto failure = Step(action, result, /*check_spec=*/false))
        return ScoreProbe(session_, "the probe, " + what + ": " + *failure, "");
      if (answers.size() < 120)
        answers += std::string(answers.empty() ? "" : "; ") + "terminal " + std::to_string(result.terminal) +
                   ", reward " + DoubleText(result.reward);
      if (result.terminal == 1)
        if (auto failure = Start()) return Fail(*failure);
    }
    if (auto failure = Cleanup()) return Fail(*failure);
    return Pass("sent kEnvStep (13) with " + what + "; answered 13 each time (" + answers + ")");
  }

 private:
  ProbeSession& session_;
  wire::EnvReply reply_;
  taskspec::ParseResult parse_;
  std::optional<taskspec::TaskSpec> spec_;
  taskspec::Space actions_;
  std::mt19937 rng_{20090};  // fixed: two runs against the same environment send the same actions
};

Outcome CheckEnvInit(EnvProbe& probe) {
  std::string text;
  if (auto failure = probe.Init(text)) return Fail(*failure);
  const std::string answered = "sent kEnvInit (11); answered 11 with " + QuoteText(text, 50);
  if (const auto* spec = std::get_if<taskspec::TaskSpec>(&probe.parse()))
    return Pass(answered + ": a Task Spec 3.0 our parser reads (observations " + Shape(spec->observations) +
                "; actions " + Shape(spec->actions) + ")");
  if (const auto* error = std::get_if<taskspec::ParseError>(&probe.parse()))
    return Fail(answered + ": it declares VERSION RL-Glue-3.0 but does not parse (" + error->Message() +
                "); the battery acts with one int 0 or 1");
  return Pass(answered + ": not a Task Spec 3.0, which is legal RL-Glue (the core passes it on unparsed); the "
              "battery acts with one int 0 or 1 and checks no ranges");
}

Outcome CheckStepsToTerminal(EnvProbe& probe, std::uint32_t max_steps) {
  for (std::uint32_t step = 1; step <= max_steps; ++step) {
    wire::EnvStepResult result;
    if (auto failure = probe.Step(RandomInside(probe.actions(), probe.rng()), result))
      return Fail("step " + std::to_string(step) + ": " + *failure);
    if (result.terminal == 1)
      return Pass(std::to_string(step) + " kEnvStep (13) with random actions inside ACTIONS; terminal 1 at step " +
                  std::to_string(step) + "; every reply decoded with terminal 0/1" +
                  (probe.spec() ? ", rewards in REWARDS and observations in OBSERVATIONS" : ""));
  }
  return Pass(std::to_string(max_steps) + " kEnvStep (13) with random actions inside ACTIONS, no terminal state "
              "reached (not required; --max-steps raises the bound); every reply decoded with terminal 0");
}

std::vector<Check> EnvironmentChecks(EnvProbe& probe, ProbeSession& session, const BatteryOptions& options) {
  std::vector<Check> checks;
  checks.push_back({"env_init", [&probe] { return CheckEnvInit(probe); }});
  checks.push_back({"env_start", [&probe] {
    AbstractType observation;
    if (auto failure = probe.Start(&observation)) return Fail(*failure);
    return Pass("sent kEnvStart (12); answered 12 with " + Summary(observation) +
                (probe.spec() ? ", inside the task spec's OBSERVATIONS" : ""));
  }});
  checks.push_back({"env_step to terminal", [&probe, max = options.max_env_steps] {
    return CheckStepsToTerminal(probe, max);
  }});
  checks.push_back({"env_cleanup", [&probe] {
    if (auto failure = probe.Cleanup()) return Fail(*failure);
    return Pass("sent kEnvCleanup (14); answered 14 with an empty payload");
  }});
  checks.push_back({"init/cleanup x" + std::to_string(kInitCleanupCycles), [&probe] {
    std::string first, text;
    for (int cycle = 1; cycle <= kInitCleanupCycles; ++cycle) {
      if (auto failure = probe.Init(text)) return Fail("cycle " + std::to_string(cycle) + ": " + *failure);
      if (cycle == 1) first = text;
      if (auto failure = probe.Cleanup()) return Fail("cycle " + std::to_string(cycle) + ": " + *failure);
    }
    wire::EnvStepResult result;
    if (auto failure = probe.Init()) return Fail("after the cycles: " + *failure);
    if (auto failure = probe.Start()) return Fail("after the cycles: " + *failure);
    if (auto failure = probe.Step(RandomInside(probe.actions(), probe.rng()), result))
      return Fail("after the cycles: " + *failure);
    if (auto failure = probe.Cleanup()) return Fail("after the cycles: " + *failure);
    return Pass(std::to_string(kInitCleanupCycles) + " x (env_init, env_cleanup), then init, start, step, cleanup: "
                "all answered with their own codes" +
                std::string(text == first ? "; the same task spec each time" : "; note: the task spec changed"));
  }});
  for (Check& check : MessageChecks(session, "env_message", "kEnvMessage (19)",
                                    [&probe](std::string text, std::string& answer) {
                                      return probe.Message(std::move(text), answer);
                                    }))
    checks.push_back(std::move(check));
  checks.push_back({"extreme action values", [&probe] {
    std::vector<AbstractType> actions;
    std::string shown;
    const AbstractType nominal = ValueInside(probe.actions(), 0);
    if (!nominal.ints.empty())
      for (const std::int32_t value : ExtremeInts()) {
        AbstractType action = nominal;
        for (auto& element : action.ints) element = value;
        actions.push_back(action);
        shown += (shown.empty() ? "" : ", ") + std::to_string(value);
      }
    if (!nominal.doubles.empty())
      for (const double value : ExtremeDoubles()) {
        AbstractType action = nominal;
        for (auto& element : action.doubles) element = value;
        actions.push_back(action);
        shown += (shown.empty() ? "" : ", ") + DoubleText(value);
      }
    if (actions.empty()) return Skip("the environment's actions have no int or double dimension");
    return probe.OffSpec(actions, "actions of the spec's shape set to " + shown);
  }});
  checks.push_back({"600 KB action", [&probe] {
    const AbstractType action = ValueInside(LargeSpaceLike(probe.actions()), 0);
    return probe.OffSpec({action}, Summary(action) + " (" + std::to_string(action.WireSize()) + " bytes)");
  }});
  checks.push_back({"empty action", [&probe] {
    return probe.OffSpec({AbstractType{}}, "an empty action (0/0/0), as the reference core sends on RL_step before "
                                           "RL_start");
  }});
  for (Check& check : TermChecks(session)) checks.push_back(std::move(check));
  return checks;
}

}  // namespace

Report RunEnvironmentBattery(ProbeLink& link, const BatteryOptions& options) {
  Report report("environment");
  ProbeSession session(link, options.reply_timeout);
  EnvProbe probe(session);
  const std::vector<Check> checks = EnvironmentChecks(probe, session, options);
  session.set_current_check("handshake");
  if (!CheckHandshake(link, wire::Role::kEnvironment, options.accept_timeout, report))
    session.Break("no environment session");
  RunChecks(session, checks, report);
  return report;
}

}  // namespace rlbridge::conformance
