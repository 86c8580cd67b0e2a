// Reads the environment traces of ../shared/golden/golden_traces.txt (COMPONENTS.md §7.4) and
// replays them against a native environment.
//
// A section reads:
//   == CartPoleSwingUp, action 3 (+5 N) always
//     s0 = [0, 0, 1.2246063538223773E-16, -1, 0] terminal=False
//     t=1 a=[3] r=-0.99934532005822574 sum=-0.99934532005822574 terminal=False
//       s=[0.024369597926207492, ...]
// with only some t listed. The file being absent is a skip (the caller says so); the file being
// there without the section, or with a line that does not parse, throws, so the test fails.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace rlbridge::testing {

inline const std::filesystem::path kGoldenTraces =
    std::filesystem::path(RLBRIDGE_SHARED_DIR) / "golden" / "golden_traces.txt";

struct GoldenStep {
  int t = 0;
  std::vector<double> action;
  double reward = 0, sum = 0;
  bool terminal = false;
  std::vector<double> state;
};

struct GoldenTrace {
  std::string title;  // the "== ..." line without "== "
  std::vector<double> s0;
  bool s0_terminal = false;
  std::vector<GoldenStep> steps;
};

inline std::vector<double> ParseGoldenVector(const std::string& text, const std::string& where) {
  std::vector<double> values;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::size_t used = 0;
    try {
      values.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      throw std::runtime_error(kGoldenTraces.string() + ": '" + item + "' is not a number in " + where);
    }
  }
  return values;
}

inline bool ParseGoldenBool(const std::string& text, const std::string& where) {
  if (text == "True") return true;
  if (text == "False") return false;
  throw std::runtime_error(kGoldenTraces.string() + ": terminal=" + text + " is neither True nor False in " + where);
}

// The lines of the section whose title starts with `title_prefix`, the title first; nullopt when
// the file is absent. Throws when the file has no such section.
inline std::optional<std::vector<std::string>> ReadGoldenSection(std::string_view title_prefix) {
  std::ifstream file(kGoldenTraces);
  if (!file) return std::nullopt;
  const std::string start = "== " + std::string(title_prefix);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(file, line)) {
    if (lines.empty()) {
      if (line.rfind(start, 0) == 0) lines.push_back(line.substr(3));
    } else if (line.rfind("==", 0) == 0) {
      break;
    } else {
      lines.push_back(line);
    }
  }
  if (lines.empty())
    throw std::runtime_error(kGoldenTraces.string() + " has no section starting '" + start +
                             "'; the golden file changed, update the test with it");
  return lines;
}

// The whole trace; nullopt when the file is absent, throws when the section is missing or malformed.
inline std::optional<GoldenTrace> ReadGoldenTrace(std::string_view title_prefix) {
  auto lines = ReadGoldenSection(title_prefix);
  if (!lines) return std::nullopt;
  static const std::regex s0_line(R"(^\s*s0 = \[([^\]]*)\] terminal=(\w+)\s*$)");
  static const std::regex step_line(R"(^\s*t=(\d+) a=\[([^\]]*)\] r=(\S+) sum=(\S+) terminal=(\w+)\s*$)");
  static const std::regex state_line(R"(^\s*s=\[([^\]]*)\]\s*$)");
  GoldenTrace trace;
  trace.title = lines->front();
  const std::string where = "section '" + trace.title + "'";
  bool have_s0 = false;
  std::smatch match;
  for (std::size_t i = 1; i < lines->size(); ++i) {
    const std::string& line = (*lines)[i];
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (std::regex_match(line, match, s0_line)) {
      trace.s0 = ParseGoldenVector(match[1], where);
      trace.s0_terminal = ParseGoldenBool(match[2], where);
      have_s0 = true;
    } else if (std::regex_match(line, match, step_line)) {
      GoldenStep step;
      step.t = std::stoi(match[1]);
      step.action = ParseGoldenVector(match[2], where);
      step.reward = ParseGoldenVector(match[3], where).at(0);
      step.sum = ParseGoldenVector(match[4], where).at(0);
      step.terminal = ParseGoldenBool(match[5], where);
      trace.steps.push_back(std::move(step));
    } else if (std::regex_match(line, match, state_line) && !trace.steps.empty() && trace.steps.back().state.empty()) {
      trace.steps.back().state = ParseGoldenVector(match[1], where);
    } else {
      throw std::runtime_error(kGoldenTraces.string() + ": cannot read line '" + line + "' in " + where);
    }
  }
  if (!have_s0 || trace.steps.empty())
    throw std::runtime_error(kGoldenTraces.string() + ": " + where + " lacks its s0 line or its steps");
  for (const GoldenStep& step : trace.steps)
    if (step.state.size() != trace.s0.size())
      throw std::runtime_error(kGoldenTraces.string() + ": " + where + " step t=" + std::to_string(step.t) +
                               " has no state line of the s0's size");
  return trace;
}

// The numbers of a one-line section's title ("... Position=-0.47 Velocity=-0.0066 ..."), by key.
inline double GoldenTitleValue(const std::string& title, const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(title, match, std::regex(pattern)))
    throw std::runtime_error(kGoldenTraces.string() + ": no /" + pattern + "/ in the title '" + title + "'");
  return ParseGoldenVector(match[1], "title '" + title + "'").at(0);
}

inline std::string GoldenSkipMessage() {
  return "golden traces not found at " + kGoldenTraces.string() + " (RLBRIDGE_SHARED_DIR); skipping";
}

// Relative 1e-9 (COMPONENTS.md §7.4: an independent transcription of these smooth models matched
// Mono's traces to every printed digit; the remaining differences are libm's last bits, e.g. Mono's
// sin(π) = 1.2246063538223773e-16 against glibc's 1.2246467991473532e-16), with an absolute floor of
// 1e-15 for such rounding noise around zero.
constexpr double kGoldenRelative = 1e-9;
constexpr double kGoldenAbsoluteFloor = 1e-15;

inline ::testing::AssertionResult GoldenClose(double actual, double expected) {
  if (std::abs(actual - expected) <= kGoldenRelative * std::abs(expected) + kGoldenAbsoluteFloor)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual << " differs from the golden " << expected << " by "
                                       << std::abs(actual - expected);
}

template <class T>
void ExpectGoldenState(const State<T>& state, const std::vector<double>& expected, bool terminal,
                       const std::string& where) {
  ASSERT_EQ(state.Dimensionality(), expected.size()) << where;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(GoldenClose(state[i], expected[i])) << where << ", state[" << i << "]";
  EXPECT_EQ(state.IsTerminal(), terminal) << where;
}

// Replays `trace` against `environment`, whose current state must be the trace's s0: performs
// action_at(t) for t = 1 up to the last listed step, checking every listed step's action, reward,
// running sum, terminal flag and state.
template <class Env, class ActionAt>
void ExpectGoldenTrace(Env& environment, const GoldenTrace& trace, ActionAt action_at) {
  ExpectGoldenState(environment.CurrentState(), trace.s0, trace.s0_terminal, trace.title + ", s0");
  double sum = 0;
  auto listed = trace.steps.begin();
  for (int t = 1; listed != trace.steps.end(); ++t) {
    const auto action = action_at(t);
    const double reward = environment.PerformAction(action);
    sum += reward;
    if (listed->t != t) continue;
    const std::string where = trace.title + ", t=" + std::to_string(t);
    ASSERT_EQ(action.Dimensionality(), listed->action.size()) << where;
    for (std::size_t i = 0; i < listed->action.size(); ++i)
      ASSERT_EQ(static_cast<double>(action[i]), listed->action[i]) << where << ": the test's action differs";
    EXPECT_TRUE(GoldenClose(reward, listed->reward)) << where << ", reward";
    EXPECT_TRUE(GoldenClose(sum, listed->sum)) << where << ", return so far";
    ExpectGoldenState(environment.CurrentState(), listed->state, listed->terminal, where);
    ++listed;
  }
}

}  // namespace rlbridge::testing
