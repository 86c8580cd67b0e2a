// A native EnvironmentDescription as an RL-Glue Task Spec 3.0 and back, losslessly: this is what a
// served environment answers to env_init, and what a served agent turns agent_init's text into.
//
// Mapping (native -> spec; the reverse is the same table read backwards):
//   state dimensions      OBSERVATIONS INTS (for int states) or DOUBLES (for double states), one
//                         range per dimension, consecutive equal ranges written as (k min max)
//   action dimensions     ACTIONS INTS or DOUBLES, likewise
//   reward min/max        REWARDS (min max)
//   discount              DISCOUNTFACTOR
//   problem type          PROBLEMTYPE episodic (every native environment is episodic)
//   min / max unknown     UNSPEC. Our std::nullopt means "not known", which is what UNSPEC says;
//   (std::nullopt)        NEGINF/POSINF would claim "known to be unbounded". So unlike dotRL
//                         (COMPONENTS.md §6.5), environments without bounds can be served.
//   double min = -inf     NEGINF, and max = +inf -> POSINF (known unbounded); back to +-inf.
//   int NEGINF / POSINF   std::nullopt: an int cannot hold an infinity, and "no finite bound" is
//                         what a component that needs bounds must hear (it then refuses).
//   average / std dev     in EXTRA, as one word (below); the word is absent when no average and no
//                         standard deviation is known, so such specs read like any stock one.
//   chars                 none are written; a CHARCOUNT read is ignored (natives have no chars).
//   mixed observations    (spec -> native only) OBSERVATIONS with both INTS and DOUBLES describe a
//                         double state: the int dimensions first, then the double ones, as the
//                         abstract type carries them; int NEGINF/POSINF become -inf/+inf there.
//                         Mixed ACTIONS fit no native agent (its action could not be split back).
//
// The EXTRA word (one token, no spaces, first in EXTRA; other EXTRA text follows it, kept verbatim):
//   rlbridge:stats=OBSERVATIONS|ACTIONS|REWARD
//   OBSERVATIONS, ACTIONS := entry (";" entry)*  one per dimension, in order; empty for none
//   REWARD                := entry
//   entry                 := number-or-? "," number-or-?     average, standard deviation
// where a number is in shortest round-trip form and "?" means unknown. Example (two double state
// dimensions, one int action, reward): `rlbridge:stats=-0.3,0.5;0,0.04|?,?|-1,0.1`.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "codec/taskspec/taskspec.h"
#include "core/types.h"

namespace rlbridge::proxies {

inline constexpr std::string_view kStatsExtraKey = "rlbridge:stats=";

// A task spec that does not fit the component it was given to, or is not readable at all; the
// message says what the spec has and what the component needs.
class TaskSpecMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `other_extra`: text to put in EXTRA after the stats word (e.g. the environment's name).
// Throws std::invalid_argument for a description no task spec can hold (a NaN bound, a minimum of
// +inf, a discount outside [0, 1]).
template <class S, class A>
taskspec::TaskSpec TaskSpecFromDescription(const EnvironmentDescription<S, A>& description,
                                           std::optional<std::string> other_extra = std::nullopt);

template <class S, class A>
std::string EmitTaskSpec(const EnvironmentDescription<S, A>& description,
                         std::optional<std::string> other_extra = std::nullopt) {
  return taskspec::Emit(TaskSpecFromDescription(description, std::move(other_extra)));
}

// "1 int observation and 2 double actions": what a spec holds, for messages.
std::string DescribeShape(const taskspec::TaskSpec& spec);

// Whether the spec's element types fit (state, action): a space with dimensions of one type fits
// that type, an empty space fits both, a space mixing ints and doubles fits neither.
bool FitsProblemType(const taskspec::TaskSpec& spec, ProblemType problem_type);

// The description a spec gives for (S, A). `who` names the component in errors. Throws
// TaskSpecMismatch when the element types do not fit, or when the stats word is malformed or does
// not match the dimensions. `other_extra` (optional) receives the EXTRA text without the stats word.
template <class S, class A>
EnvironmentDescription<S, A> DescriptionFromTaskSpec(const taskspec::TaskSpec& spec, std::string_view who,
                                                     std::optional<std::string>* other_extra = nullptr);

// agent_init's text, as an agent sees it.
template <class S, class A>
struct AgentTaskDescription {
  EnvironmentDescription<S, A> description;
  // False for a string that is not a Task Spec 3.0 (another VERSION, "", "sample task spec"): the
  // description is then empty (no dimensions, nothing known) and `note` says what was received.
  bool from_task_spec = true;
  std::string note;
};

// Parses and maps; throws TaskSpecMismatch for a spec that declares RL-Glue-3.0 but does not
// parse, or whose types do not fit.
template <class S, class A>
AgentTaskDescription<S, A> DescribeTaskForAgent(std::string_view task_spec_text, std::string_view who);

// The text quoted for an error message, shortened past `limit` characters.
std::string QuoteTaskSpec(std::string_view text, std::size_t limit = 160);

}  // namespace rlbridge::proxies
