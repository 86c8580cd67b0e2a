// Each environment served over RL-Glue by the real binary (`rlbridge serve-env NAME`) takes
// `rlbridge check environment`'s battery, and its Task Spec describes its observations as doubles
// (the bounds themselves: each environment's TaskSpecCarries... unit test). Ports are chosen by the
// checker (port 0) and read back.
//
// Every check passes up to and including "empty action", which the serving adapter refuses by
// closing the session (proxies/serve_environment.cc refuses any action not of the task spec's
// shape, as for `serve-env grid`); the checker then skips the checks that need the session, and
// this test asserts that those are the only ones not passed.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "tests/check/check_process.h"

namespace rlbridge::conformance::testing {
namespace {

std::vector<std::string> ServeEnv(const std::string& name, std::uint16_t port) {
  return {RLBRIDGE_BINARY, "serve-env", name, "--port", std::to_string(port)};
}

void ExpectEveryCheckPasses(const std::string& name, const std::string& observation_shape) {
  const CheckRun run = RunCheck("environment", {}, [&name](std::uint16_t port) { return ServeEnv(name, port); });
  ASSERT_TRUE(run.report.is_object()) << name << "\n" << run.checker_stderr;
  EXPECT_EQ(run.exit_code, 0) << run.Table();
  EXPECT_TRUE(run.report["passed"].get<bool>()) << run.Table();
  // Every nominal check passes; a probe beyond the task spec (an action outside ACTIONS, a 600 KB or
  // an empty action) that the served environment refuses by closing is REFUSED, and only the rows
  // after it are skipped (rlbridge check's scoring, proxies/conformance/battery.h).
  static const std::set<std::string> kProbesBeyondTheSpec = {"extreme action values", "600 KB action", "empty action"};
  std::string refused;
  for (const auto& row : run.report["checks"]) {
    const std::string check = row["name"];
    if (!refused.empty()) {
      EXPECT_EQ(row["result"], "SKIP") << name << "\n" << run.Table();
      EXPECT_NE(row["why"].get<std::string>().find("'" + refused + "' ended the session"), std::string::npos)
          << run.Table();
      continue;
    }
    if (row["result"] == "REFUSED") {
      EXPECT_TRUE(kProbesBeyondTheSpec.contains(check)) << check << " refused\n" << run.Table();
      refused = check;
      continue;
    }
    EXPECT_EQ(row["result"], "PASS") << name << "\n" << run.Table();
  }
  const auto init = run.Row("env_init");
  ASSERT_FALSE(init.empty()) << run.Table();
  EXPECT_NE(init["why"].get<std::string>().find("a Task Spec 3.0 our parser reads (observations " + observation_shape),
            std::string::npos)
      << run.Table();
}

TEST(ServedEnvironment, CartPoleSwingUpPassesTheBattery) { ExpectEveryCheckPasses("cart-pole-swing-up", "0 int, 5 double"); }
TEST(ServedEnvironment, AcrobotPassesTheBattery) { ExpectEveryCheckPasses("acrobot", "0 int, 6 double"); }
TEST(ServedEnvironment, MountainCarPassesTheBattery) { ExpectEveryCheckPasses("mountain-car", "0 int, 2 double"); }
TEST(ServedEnvironment, RobotWeightliftingPassesTheBattery) {
  ExpectEveryCheckPasses("robot-weightlifting", "0 int, 6 double");
}

}  // namespace
}  // namespace rlbridge::conformance::testing
