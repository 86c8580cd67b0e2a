// Trace conformance: every normal reference session, replayed byte for byte into a fresh
// `rlbridge core`, must draw byte-identical frames from it (PROTOCOL.md §11: a drop-in core).
//
// Which scenarios: index.json's core_exit_status 0, plus four err-* ones whose reference
// behaviour is benign and is what RL-Glue programs rely on:
//   err-start-before-init, err-step-before-start: no state machine, requests are forwarded;
//   err-exp-closes-mid-episode: kRLTerm to agent and env, no cleanup calls;
//   err-exp-sends-kRLTerm: `35, 0` back, then kRLTerm to agent and env.
// err-duplicate-agent-connection also exited 0, but is left to the fault suite: in a core that
// serves many sessions, a second unnamed agent is the first member of the next session (grouping
// by arrival order), so the reference's "replace the first agent" cannot be byte-identical there.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "tests/net/support/core_process.h"
#include "tests/net/support/trace_replay.h"
#include "tests/support/shared_data.h"

namespace rlbridge::testing {
namespace {

const std::set<std::string>& BenignErrorScenarios() {
  static const std::set<std::string> names{"err-start-before-init", "err-step-before-start",
                                           "err-exp-closes-mid-episode", "err-exp-sends-kRLTerm"};
  return names;
}

std::vector<std::string> NormalScenarios() {
  std::vector<std::string> names;
  const TracesLocation traces = Traces();
  if (!traces.present) return names;
  for (const ScenarioEntry& entry : LoadScenarioIndex(traces.path)) {
    const bool is_error = entry.name.rfind("err-", 0) == 0;
    if (entry.core_exit_status == 0 && (!is_error || BenignErrorScenarios().contains(entry.name))) {
      names.push_back(entry.name);
    }
  }
  return names;
}

class TraceConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(TraceConformance, CoreSendsTheRecordedBytesForTheRecordedClientFrames) {
  const TracesLocation traces = Traces();
  if (!traces.present) RLBRIDGE_SHARED_DATA_MISSING("reference traces not found at " + traces.path);
  const wire::Transcript session = LoadSessionTranscript(traces.path, GetParam());
  ASSERT_TRUE(session.ok()) << session.error;

  CoreProcess core;
  const ReplayResult result = ReplaySession(core.port(), session);
  EXPECT_TRUE(result.ok) << GetParam() << ": " << result.failure;
  EXPECT_GT(result.core_frames_matched, 0);
  EXPECT_TRUE(core.Running()) << "the core exited during a normal session";
}

INSTANTIATE_TEST_SUITE_P(Traces, TraceConformance, ::testing::ValuesIn(NormalScenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(TraceConformance);

// The list above is read from the shared folder; this keeps its absence visible as a skip and
// guards against an index that silently selects nothing.
TEST(TraceConformanceSelection, SelectsTheNormalAndBenignScenarios) {
  const TracesLocation traces = Traces();
  if (!traces.present) RLBRIDGE_SHARED_DATA_MISSING("reference traces not found at " + traces.path);
  const std::vector<std::string> names = NormalScenarios();
  EXPECT_GE(names.size(), 13u + BenignErrorScenarios().size());
  for (const std::string& benign : BenignErrorScenarios()) {
    EXPECT_NE(std::find(names.begin(), names.end(), benign), names.end()) << benign;
  }
  EXPECT_EQ(std::find(names.begin(), names.end(), "err-duplicate-agent-connection"), names.end());
}

// All normal sessions one after another through one core: it serves many sessions, and what one
// left behind must not show in the next.
TEST(TraceConformanceSequence, OneCoreServesEveryNormalSessionInTurn) {
  const TracesLocation traces = Traces();
  if (!traces.present) RLBRIDGE_SHARED_DATA_MISSING("reference traces not found at " + traces.path);
  CoreProcess core;
  for (const std::string& name : NormalScenarios()) {
    const wire::Transcript session = LoadSessionTranscript(traces.path, name);
    ASSERT_TRUE(session.ok()) << session.error;
    const ReplayResult result = ReplaySession(core.port(), session);
    ASSERT_TRUE(result.ok) << name << ": " << result.failure;
  }
  EXPECT_TRUE(core.Running());
}

}  // namespace
}  // namespace rlbridge::testing
