// What `rlbridge run` is asked to do, from a JSON config file, from command-line flags, or both
// (flags win). The config file's schema:
//
//   {
//     "env":   {"name": "grid", "grid_type": "cichosz-phd"},   // or just "env": "grid"
//     "agent": {"name": "q-learning", "epsilon": 0.05},      // or just "agent": "q-learning"
//     "experiment": {"episodes": 100, "steps_per_episode": 500, "seed": 7, "runs": 4},
//     "reports": ["file=returns.csv,every=episode,columns=episode;episode_return"]
//   }
//
// Every key but "name" in "env" and "agent", and every key but "seed" and "runs" in "experiment",
// is a parameter of that component (`rlbridge list` shows them): numbers, booleans and strings
// are accepted, and a nested object names nested parameters ({"policy": {"temperature": 1}} is
// agent.policy.temperature). "reports" holds report specs (core/reporting/report_spec.h).
// All keys are optional in the file; unknown keys are errors.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rlbridge {

struct RunSettings {
  std::string agent;
  std::string environment;
  // ("agent.epsilon", "0.05") in the order given; roots "agent", "env", "experiment".
  std::vector<std::pair<std::string, std::string>> parameters;
  std::optional<std::uint64_t> seed;
  std::optional<int> runs;
  std::vector<std::string> reports;

  // Sets a parameter, replacing an earlier value of the same path ("environment.x" is "env.x").
  void SetParameter(std::string path, std::string value);
};

// A file or value the schema rejects; what() starts with the file name and names the key.
class RunSettingsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// `origin` names the text in errors (the file path).
RunSettings ParseRunSettings(std::string_view json_text, std::string_view origin);
RunSettings ReadRunSettingsFile(const std::filesystem::path& path);

// `overrides` on top of `base`: names, seed and runs when set; parameters one by one (same path
// replaced, new ones appended); reports as a whole when any are given.
RunSettings Overlay(RunSettings base, const RunSettings& overrides);

}  // namespace rlbridge
