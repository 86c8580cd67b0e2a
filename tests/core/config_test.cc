// The JSON config file of `rlbridge run`: its schema, its errors, and flags overriding it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "core/config/run_settings.h"

namespace rlbridge {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;

TEST(RunSettings, ReadsTheWholeSchema) {
  const RunSettings settings = ParseRunSettings(R"({
    "env": {"name": "grid", "map": "cichosz-phd", "discount": 0.9},
    "agent": {"name": "q-learning", "epsilon": 0.05, "policy": {"temperature": 2}},
    "experiment": {"episodes": 100, "steps_per_episode": 500, "lazy_episode_end": false, "seed": 7, "runs": 4},
    "reports": ["file=returns.csv,every=episode", "file=td.csv,every=100-steps,columns=agent.td:mean"]
  })",
                                                "test.json");
  EXPECT_EQ(settings.environment, "grid");
  EXPECT_EQ(settings.agent, "q-learning");
  EXPECT_EQ(settings.seed, 7u);
  EXPECT_EQ(settings.runs, 4);
  // Keys are read in sorted order; each value as the text the parameter parses.
  EXPECT_THAT(settings.parameters,
              ElementsAre(Pair("agent.epsilon", "0.05"), Pair("agent.policy.temperature", "2"),
                          Pair("env.discount", "0.9"), Pair("env.map", "cichosz-phd"),
                          Pair("experiment.episodes", "100"), Pair("experiment.lazy_episode_end", "false"),
                          Pair("experiment.steps_per_episode", "500")));
  EXPECT_THAT(settings.reports, ElementsAre("file=returns.csv,every=episode",
                                            "file=td.csv,every=100-steps,columns=agent.td:mean"));
}

TEST(RunSettings, ComponentsMayBeGivenByNameAlone) {
  const RunSettings settings = ParseRunSettings(R"({"env": "grid", "agent": "random"})", "test.json");
  EXPECT_EQ(settings.environment, "grid");
  EXPECT_EQ(settings.agent, "random");
  EXPECT_TRUE(settings.parameters.empty());
  EXPECT_EQ(settings.seed, std::nullopt);
  EXPECT_EQ(settings.runs, std::nullopt);
}

TEST(RunSettings, NumbersKeepTheirShortestSpelling) {
  const RunSettings settings =
      ParseRunSettings(R"({"agent": {"name": "q", "a": 0.1, "b": -3, "c": 1e-7, "d": 18446744073709551615}})", "t");
  EXPECT_THAT(settings.parameters, ElementsAre(Pair("agent.a", "0.1"), Pair("agent.b", "-3"), Pair("agent.c", "1e-07"),
                                               Pair("agent.d", "18446744073709551615")));
}

void ExpectRejected(const std::string& json, const std::string& message_part) {
  try {
    ParseRunSettings(json, "my.json");
    ADD_FAILURE() << json << " was accepted";
  } catch (const RunSettingsError& e) {
    EXPECT_THAT(e.what(), HasSubstr(message_part)) << json;
    EXPECT_THAT(e.what(), ::testing::StartsWith("my.json: ")) << "errors name the file";
  }
}

TEST(RunSettings, ErrorsNameTheFileAndTheKey) {
  ExpectRejected(R"({"env": "grid", "agnet": "q-learning"})", "agnet: unknown key; valid: env, agent, experiment, reports");
  ExpectRejected(R"({"env": {"map": "simple"}})", "env: the object needs \"name\"");
  ExpectRejected(R"({"agent": 3})", "agent: expected a name");
  ExpectRejected(R"({"experiment": {"seed": -1}})", "experiment.seed: expected a whole number in [0, 2^64)");
  ExpectRejected(R"({"experiment": {"seed": 1.5}})", "experiment.seed");
  ExpectRejected(R"({"experiment": {"runs": 0}})", "experiment.runs: expected a whole number >= 1");
  ExpectRejected(R"({"agent": {"name": "q", "epsilon": [0.1]}})", "agent.epsilon: a parameter value must be");
  ExpectRejected(R"({"reports": "file=a.csv"})", "reports: expected an array");
  ExpectRejected(R"({"reports": [1]})", "reports: each report is a spec string");
  ExpectRejected(R"({"env": "grid",})", "not valid JSON");
  ExpectRejected(R"(["grid"])", "top level: expected an object");
}

TEST(RunSettings, MissingFileNamesThePath) {
  EXPECT_THAT([] { ReadRunSettingsFile("/nonexistent/rlbridge.json"); },
              ::testing::ThrowsMessage<RunSettingsError>(HasSubstr("/nonexistent/rlbridge.json: cannot open config file")));
}

TEST(RunSettings, ReadsAFile) {
  const auto path = std::filesystem::temp_directory_path() / "rlbridge-config-test.json";
  std::ofstream(path) << R"({"env": "grid", "experiment": {"seed": 3}})";
  const RunSettings settings = ReadRunSettingsFile(path);
  std::filesystem::remove(path);
  EXPECT_EQ(settings.environment, "grid");
  EXPECT_EQ(settings.seed, 3u);
}

TEST(RunSettings, FlagsOverrideTheFileValueByValue) {
  const RunSettings file = ParseRunSettings(R"({
    "env": {"name": "grid", "discount": 0.9}, "agent": {"name": "q-learning", "epsilon": 0.05, "beta": 0.2},
    "experiment": {"episodes": 100, "seed": 7, "runs": 4}, "reports": ["file=a.csv", "file=b.csv"]})",
                                            "file.json");
  RunSettings flags;
  flags.agent = "random";
  flags.seed = 9;
  flags.SetParameter("agent.epsilon", "0.2");
  flags.SetParameter("environment.discount", "0.5");  // the long root names the same parameter
  flags.SetParameter("experiment.total_steps", "1000");
  flags.reports = {"file=c.csv"};

  const RunSettings merged = Overlay(file, flags);
  EXPECT_EQ(merged.agent, "random");
  EXPECT_EQ(merged.environment, "grid") << "not given on the command line: the file's";
  EXPECT_EQ(merged.seed, 9u);
  EXPECT_EQ(merged.runs, 4);
  EXPECT_THAT(merged.parameters,
              ElementsAre(Pair("agent.beta", "0.2"), Pair("agent.epsilon", "0.2"), Pair("env.discount", "0.5"),
                          Pair("experiment.episodes", "100"), Pair("experiment.total_steps", "1000")));
  EXPECT_THAT(merged.reports, ElementsAre("file=c.csv")) << "reports on the command line replace the file's";
}

TEST(RunSettings, WithoutFlagsTheFileStands) {
  const RunSettings file = ParseRunSettings(R"({"env": "grid", "reports": ["file=a.csv"]})", "file.json");
  const RunSettings merged = Overlay(file, RunSettings{});
  EXPECT_EQ(merged.environment, "grid");
  EXPECT_THAT(merged.reports, ElementsAre("file=a.csv"));
}

}  // namespace
}  // namespace rlbridge
