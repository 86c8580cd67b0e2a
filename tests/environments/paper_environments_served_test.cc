// The double inverted pendulum and the coffee task as real processes: `rlbridge serve-env NAME`
// passes `rlbridge check environment` (no row FAILs; as for every served environment the adapter
// closes on the battery's probes beyond the task spec, and the rows after that SKIP), and env_init's
// Task Spec has the observation shape of the component's description. And `rlbridge list` shows them.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/check/check_process.h"

namespace rlbridge::conformance::testing {
namespace {

std::vector<std::string> ServeEnv(const std::vector<std::string>& name_and_flags, std::uint16_t port) {
  std::vector<std::string> argv = {RLBRIDGE_BINARY, "serve-env"};
  argv.insert(argv.end(), name_and_flags.begin(), name_and_flags.end());
  argv.insert(argv.end(), {"--port", std::to_string(port)});
  return argv;
}

void ExpectPassesTheBattery(const std::vector<std::string>& name_and_flags, const std::string& observation_shape) {
  const CheckRun run =
      RunCheck("environment", {}, [&](std::uint16_t port) { return ServeEnv(name_and_flags, port); });
  ASSERT_TRUE(run.report.is_object()) << run.checker_stderr;
  EXPECT_EQ(run.exit_code, 0) << run.Table();
  EXPECT_TRUE(run.report["passed"].get<bool>()) << run.Table();
  for (const auto& row : run.report["checks"]) EXPECT_NE(row["result"], "FAIL") << run.Table();
  // Every step's reward and observation were checked against the spec's ranges.
  EXPECT_EQ(run.Row("env_start")["result"], "PASS") << run.Table();
  EXPECT_EQ(run.Row("env_step to terminal")["result"], "PASS") << run.Table();
  const auto init = run.Row("env_init");
  ASSERT_EQ(init["result"], "PASS") << run.Table();
  EXPECT_NE(init["why"].get<std::string>().find("(observations " + observation_shape), std::string::npos)
      << run.Table();
}

TEST(ServedPaperEnvironment, DoubleInvertedPendulumBalancePassesTheBattery) {
  ExpectPassesTheBattery({"double-inverted-pendulum"}, "0 int, 6 double");
}
TEST(ServedPaperEnvironment, DoubleInvertedPendulumSwingUpPassesTheBattery) {
  ExpectPassesTheBattery({"double-inverted-pendulum", "--env.task", "swing-up"}, "0 int, 6 double");
}
TEST(ServedPaperEnvironment, CoffeePassesTheBattery) { ExpectPassesTheBattery({"coffee"}, "1 int, 0 double"); }
// Gymnasium's CartPole-v1 (environments/classic_cart_pole.h) through the same battery: its Task Spec
// carries Gymnasium's infinite velocity bounds as NEGINF/POSINF.
TEST(ServedClassicControl, CartPoleV1PassesTheBattery) { ExpectPassesTheBattery({"CartPole-v1"}, "0 int, 4 double"); }

// `rlbridge list` names both, with their parameters and the papers they come from.
TEST(ServedPaperEnvironment, ListShowsBothWithTheirParameters) {
  FILE* list = ::popen((std::string("'") + RLBRIDGE_BINARY + "' list").c_str(), "r");
  ASSERT_NE(list, nullptr);
  std::string out;
  char buffer[4096];
  while (const std::size_t read = std::fread(buffer, 1, sizeof buffer, list)) out.append(buffer, read);
  EXPECT_EQ(::pclose(list), 0);
  for (const char* expected : {"double-inverted-pendulum: balance or swing up two links on a cart with a force (Bogdanov 2004)",
                               "in balance|swing-up", "coffee: fetch the user's coffee without getting wet",
                               "rain_probability", "in task|uniform"})
    EXPECT_NE(out.find(expected), std::string::npos) << expected << "\n" << out;
}

}  // namespace
}  // namespace rlbridge::conformance::testing
