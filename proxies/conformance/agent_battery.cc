// The agent battery. Every observation sent agrees with the task spec of the agent_init before
// it. The nominal checks, the extreme values included (the spec's own bounds), use the spec the
// user gave (--task-spec), so a close or a silence there fails. The probes (600 KB and empty
// observations, and the extremes under --widen-extremes) come with their own agent_init whose
// spec declares them; an agent may refuse a spec it cannot serve by closing (REFUSED, battery.h).
#include <stdexcept>
#include <variant>

#include "codec/taskspec/taskspec.h"
#include "proxies/conformance/battery.h"
#include "proxies/conformance/probe_session.h"

namespace rlbridge::conformance {

namespace {

using wire::AbstractType;

constexpr int kSteps = 5;

// One observation the battery shows the agent, and the reward that comes with it (agent_step).
struct Stimulus {
  double reward = 0;
  AbstractType observation;
};

class AgentProbe {
 public:
  AgentProbe(ProbeSession& session, std::string text, taskspec::TaskSpec spec)
      : session_(session), text_(std::move(text)), spec_(std::move(spec)) {}

  const taskspec::TaskSpec& spec() const { return spec_; }
  // The task spec as the user gave it (the default or --task-spec), sent verbatim.
  const std::string& SpecText() const { return text_; }
  // The same spec with other observations declared (same actions, so actions are checked alike).
  std::string SpecWith(taskspec::Space observations) const {
    taskspec::TaskSpec changed = spec_;
    changed.observations = std::move(observations);
    return taskspec::Emit(changed);
  }

  std::optional<std::string> Init(const std::string& spec_text) {
    return session_.Ask(wire::AgentInit{.task_spec = spec_text}, reply_);
  }
  std::optional<std::string> Start(const AbstractType& observation) {
    if (auto failure = session_.Ask(wire::AgentStart{.observation = observation}, reply_)) return failure;
    return CheckAction(std::get<wire::AgentStartAction>(reply_).action, "kAgentStart (5)");
  }
  std::optional<std::string> Step(double reward, const AbstractType& observation) {
    if (auto failure = session_.Ask(wire::AgentStep{.reward = reward, .observation = observation}, reply_))
      return failure;
    return CheckAction(std::get<wire::AgentStepAction>(reply_).action,
                       "kAgentStep (6) with reward " + DoubleText(reward));
  }
  std::optional<std::string> End(double reward) { return session_.Ask(wire::AgentEnd{.reward = reward}, reply_); }
  std::optional<std::string> Cleanup() { return session_.Ask(wire::AgentCleanup{}, reply_); }
  std::optional<std::string> Message(std::string text, std::string& answer) {
    if (auto failure = session_.Ask(wire::AgentMessage{.text = std::move(text)}, reply_)) return failure;
    answer = std::get<wire::AgentMessageReply>(reply_).text;
    return std::nullopt;
  }

  // agent_init(spec_text), agent_start(first), agent_step for the rest, agent_end, agent_cleanup.
  std::optional<std::string> Episode(const std::string& spec_text, const std::vector<Stimulus>& stimuli,
                                     double end_reward) {
    if (auto failure = Init(spec_text)) return failure;
    if (auto failure = Start(stimuli.front().observation)) return failure;
    for (std::size_t i = 1; i < stimuli.size(); ++i)
      if (auto failure = Step(stimuli[i].reward, stimuli[i].observation)) return failure;
    if (auto failure = End(end_reward)) return failure;
    return Cleanup();
  }

  const AbstractType& last_action() const { return last_action_; }
  bool closed() const { return session_.last_received().kind == Received::Kind::kClosed; }

 private:
  std::optional<std::string> CheckAction(const AbstractType& action, const std::string& request) {
    last_action_ = action;
    if (auto outside = OutsideOf(spec_.actions, action))
      return "answered " + request + " with an action not allowed by the task spec's ACTIONS: " + *outside;
    return std::nullopt;
  }

  ProbeSession& session_;
  std::string text_;
  taskspec::TaskSpec spec_;
  wire::AgentReply reply_;
  AbstractType last_action_;
};

taskspec::TaskSpec ParseOrThrow(std::string_view text) {
  const taskspec::ParseResult parsed = taskspec::Parse(text);
  if (const auto* spec = std::get_if<taskspec::TaskSpec>(&parsed)) return *spec;
  if (const auto* error = std::get_if<taskspec::ParseError>(&parsed))
    throw std::invalid_argument("--task-spec does not parse: " + error->Message());
  throw std::invalid_argument("--task-spec is not a Task Spec 3.0 (it must start with VERSION RL-Glue-3.0), so the "
                              "battery cannot know which observations and actions it allows");
}

// Observations inside the spec, one per step, each with reward -1.
std::vector<Stimulus> NominalStimuli(const taskspec::Space& observations, int count) {
  std::vector<Stimulus> stimuli;
  for (int i = 0; i < count; ++i) stimuli.push_back({-1.0, ValueInside(observations, static_cast<std::uint32_t>(i))});
  return stimuli;
}

// "0, 49": the int (or double) elements of extreme observations, as a why lists them.
std::string ElementsText(const std::vector<AbstractType>& values, bool ints) {
  std::string text;
  for (const AbstractType& value : values) {
    std::string one;
    if (ints)
      for (std::size_t i = 0; i < value.ints.size() && i < 4; ++i) one += (i ? " " : "") + std::to_string(value.ints[i]);
    else
      for (std::size_t i = 0; i < value.doubles.size() && i < 4; ++i) one += (i ? " " : "") + DoubleText(value.doubles[i]);
    text += (text.empty() ? "[" : ", [") + one + "]";
  }
  return text;
}

std::string DoublesText(const std::vector<double>& values) {
  std::string text;
  for (const double value : values) text += (text.empty() ? "" : ", ") + DoubleText(value);
  return text;
}

// The extreme values inside the user's task spec: its own bounds. Nominal checks (a close fails).
std::vector<Check> ExtremeChecks(AgentProbe& probe) {
  const taskspec::Space& observations = probe.spec().observations;
  std::vector<Check> checks;
  checks.push_back({"extreme ints in observations", [&probe, &observations] {
    if (observations.NumIntDimensions() == 0)
      return Skip("the task spec declares no int observations; give a --task-spec with INTS to test them");
    const std::vector<AbstractType> extremes = ExtremeIntsInside(observations);
    std::vector<Stimulus> stimuli = NominalStimuli(observations, 1);
    for (const AbstractType& observation : extremes) stimuli.push_back({0.0, observation});
    if (auto failure = probe.Episode(probe.SpecText(), stimuli, 0.0)) return Fail(*failure);
    return Pass("the task spec as given, then kAgentStep with the int observations at the spec's bounds, " +
                ElementsText(extremes, /*ints=*/true) +
                ": every action decoded and inside ACTIONS (--widen-extremes sends the int32 limits)");
  }});
  checks.push_back({"extreme doubles in observations", [&probe, &observations] {
    if (observations.NumDoubleDimensions() == 0)
      return Skip("the task spec declares no double observations; give a --task-spec with DOUBLES to test them");
    const std::vector<AbstractType> extremes = ExtremeDoublesInside(observations);
    std::vector<Stimulus> stimuli = NominalStimuli(observations, 1);
    for (const AbstractType& observation : extremes) stimuli.push_back({0.0, observation});
    if (auto failure = probe.Episode(probe.SpecText(), stimuli, 0.0)) return Fail(*failure);
    return Pass("the task spec as given, then kAgentStep with the double observations at the spec's bounds and at "
                "-0 and the smallest denormal where the range holds them, " +
                ElementsText(extremes, /*ints=*/false) +
                ": every action decoded and inside ACTIONS (--widen-extremes sends infinities and nan)");
  }});
  checks.push_back({"extreme rewards", [&probe, &observations] {
    const std::vector<double> rewards = ExtremeRewardsInside(probe.spec().reward);
    std::vector<Stimulus> stimuli = NominalStimuli(observations, 1);
    for (const double reward : rewards) stimuli.push_back({reward, ValueInside(observations, 1)});
    if (auto failure = probe.Episode(probe.SpecText(), stimuli, rewards.back())) return Fail(*failure);
    return Pass("kAgentStep with the rewards at the bounds of REWARDS and, where it holds them, -0 and the smallest "
                "denormal: " + DoublesText(rewards) + ", and kAgentEnd with " + DoubleText(rewards.back()) +
                ": all answered, actions inside ACTIONS");
  }});
  return checks;
}

// --widen-extremes: the int32 limits, infinities and NaN, each with an agent_init whose spec is
// widened to hold them (NaN is in no range). Probes: a close is a refusal.
std::vector<Check> WidenedExtremeChecks(AgentProbe& probe, ProbeSession& session) {
  const taskspec::Space& observations = probe.spec().observations;
  std::vector<Check> checks;
  checks.push_back({"extreme ints in observations", [&probe, &session, &observations] {
    if (observations.NumIntDimensions() == 0)
      return Skip("the task spec declares no int observations; give a --task-spec with INTS to test them");
    const taskspec::Space wide = Widened(observations);
    std::vector<Stimulus> stimuli = NominalStimuli(wide, 1);
    for (const std::int32_t value : ExtremeInts()) {
      AbstractType observation = ValueInside(wide, 0);
      for (auto& element : observation.ints) element = value;
      stimuli.push_back({0.0, observation});
    }
    return ScoreProbe(session, probe.Episode(probe.SpecWith(wide), stimuli, 0.0),
                      "agent_init with int ranges widened to (-2147483648 2147483647) (--widen-extremes), then "
                      "kAgentStep with every int observation set to -2147483648, 2147483647, -1, 0: every action "
                      "decoded and inside ACTIONS");
  }});
  checks.push_back({"extreme doubles in observations", [&probe, &session, &observations] {
    if (observations.NumDoubleDimensions() == 0)
      return Skip("the task spec declares no double observations; give a --task-spec with DOUBLES to test them");
    const taskspec::Space wide = Widened(observations);
    std::vector<Stimulus> stimuli = NominalStimuli(wide, 1);
    for (const double value : ExtremeDoubles()) {
      AbstractType observation = ValueInside(wide, 0);
      for (auto& element : observation.doubles) element = value;
      stimuli.push_back({0.0, observation});
    }
    return ScoreProbe(session, probe.Episode(probe.SpecWith(wide), stimuli, 0.0),
                      "agent_init with double ranges widened to (NEGINF POSINF) (--widen-extremes), then kAgentStep "
                      "with every double observation set to " + DoublesText(ExtremeDoubles()) +
                          ": every action decoded and inside ACTIONS");
  }});
  checks.push_back({"extreme rewards", [&probe, &session, &observations] {
    std::vector<Stimulus> stimuli = NominalStimuli(observations, 1);
    for (const double value : ExtremeDoubles()) stimuli.push_back({value, ValueInside(observations, 1)});
    return ScoreProbe(session, probe.Episode(probe.SpecText(), stimuli, ExtremeDoubles().back()),
                      "kAgentStep with rewards " + DoublesText(ExtremeDoubles()) +
                          " (beyond REWARDS: --widen-extremes) and kAgentEnd with reward nan: all answered, actions "
                          "inside ACTIONS");
  }});
  return checks;
}

std::vector<Check> AgentChecks(AgentProbe& probe, ProbeSession& session, bool widen_extremes) {
  const taskspec::Space& observations = probe.spec().observations;
  std::vector<Check> checks;
  checks.push_back({"agent_init", [&probe] {
    const std::string text = probe.SpecText();
    if (auto failure = probe.Init(text))
      return Fail(*failure + (probe.closed() ? "; an agent that cannot serve this task spec's types closes here, so "
                                                "try a --task-spec with the types it supports"
                                              : ""));
    return Pass("sent kAgentInit (4) with the task spec " + QuoteText(text, 60) + "; answered 4 with an empty payload");
  }});
  checks.push_back({"agent_start", [&probe, &observations] {
    const AbstractType observation = ValueInside(observations, 0);
    if (auto failure = probe.Start(observation)) return Fail(*failure);
    return Pass("sent kAgentStart (5) with " + Summary(observation) + "; answered 5 with action " +
                Summary(probe.last_action()) + ", inside the task spec's ACTIONS");
  }});
  checks.push_back({"agent_step x" + std::to_string(kSteps), [&probe, &observations] {
    for (int i = 1; i <= kSteps; ++i)
      if (auto failure = probe.Step(-1.0, ValueInside(observations, static_cast<std::uint32_t>(i))))
        return Fail("step " + std::to_string(i) + ": " + *failure);
    return Pass("sent " + std::to_string(kSteps) + " kAgentStep (6) with reward -1 and observations inside the spec; "
                "every action decoded, code 6, inside the task spec's ACTIONS");
  }});
  checks.push_back({"agent_end", [&probe] {
    if (auto failure = probe.End(1.0)) return Fail(*failure);
    return Pass("sent kAgentEnd (7) with reward 1; answered 7 with an empty payload");
  }});
  checks.push_back({"agent_cleanup", [&probe] {
    if (auto failure = probe.Cleanup()) return Fail(*failure);
    return Pass("sent kAgentCleanup (8); answered 8 with an empty payload");
  }});
  checks.push_back({"init/cleanup x" + std::to_string(kInitCleanupCycles), [&probe, &observations] {
    const std::string text = probe.SpecText();
    for (int cycle = 1; cycle <= kInitCleanupCycles; ++cycle) {
      if (auto failure = probe.Init(text)) return Fail("cycle " + std::to_string(cycle) + ": " + *failure);
      if (auto failure = probe.Cleanup()) return Fail("cycle " + std::to_string(cycle) + ": " + *failure);
    }
    if (auto failure = probe.Episode(text, NominalStimuli(observations, 2), 0.0))
      return Fail("the episode after the cycles: " + *failure);
    return Pass(std::to_string(kInitCleanupCycles) + " x (agent_init, agent_cleanup), then init, start, step, end, "
                "cleanup: all answered with their own codes");
  }});
  for (Check& check : MessageChecks(session, "agent_message", "kAgentMessage (10)",
                                    [&probe](std::string text, std::string& answer) {
                                      return probe.Message(std::move(text), answer);
                                    }))
    checks.push_back(std::move(check));
  if (widen_extremes) {
    for (Check& check : WidenedExtremeChecks(probe, session)) checks.push_back(std::move(check));
  } else {
    for (Check& check : ExtremeChecks(probe)) checks.push_back(std::move(check));
  }
  checks.push_back({"600 KB observation", [&probe, &session] {
    const taskspec::Space large = LargeSpaceLike(probe.spec().observations);
    const std::vector<Stimulus> stimuli{{0.0, ValueInside(large, 0)}, {-1.0, ValueInside(large, 1)}};
    return ScoreProbe(session, probe.Episode(probe.SpecWith(large), stimuli, 0.0),
                      "agent_init declaring them, then kAgentStart and kAgentStep with " +
                          Summary(stimuli.front().observation) + " (" +
                          std::to_string(stimuli.front().observation.WireSize()) +
                          " bytes each): answered with actions inside ACTIONS");
  }});
  checks.push_back({"empty observation", [&probe, &session] {
    const std::vector<Stimulus> stimuli{{0.0, AbstractType{}}, {-1.0, AbstractType{}}};
    return ScoreProbe(session, probe.Episode(probe.SpecWith(taskspec::Space{}), stimuli, 0.0),
                      "agent_init with no OBSERVATIONS, then kAgentStart and kAgentStep with an empty observation "
                      "(0/0/0): answered with actions inside ACTIONS");
  }});
  for (Check& check : TermChecks(session)) checks.push_back(std::move(check));
  return checks;
}

}  // namespace

void ValidateAgentTaskSpec(std::string_view text) { (void)ParseOrThrow(text); }

Report RunAgentBattery(ProbeLink& link, const BatteryOptions& options) {
  Report report("agent");
  ProbeSession session(link, options.reply_timeout);
  AgentProbe probe(session, options.agent_task_spec, ParseOrThrow(options.agent_task_spec));
  const std::vector<Check> checks = AgentChecks(probe, session, options.widen_extremes);
  session.set_current_check("handshake");
  if (!CheckHandshake(link, wire::Role::kAgent, options.accept_timeout, report)) session.Break("no agent session");
  RunChecks(session, checks, report);
  return report;
}

}  // namespace rlbridge::conformance
