// `rlbridge ui`'s backend: the JSON API of API.md over an ExperimentManager, and the live
// messages (experiments list, stats, curve points, frames) it sends on each tick.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tools/ui/experiment_manager.h"
#include "tools/ui/ui_backend.h"

namespace rlbridge::ui {

class ExperimentApi final : public Backend {
 public:
  static constexpr std::chrono::milliseconds kStatsInterval{250};
  static constexpr std::size_t kMaxParameters = 64;

  // `has_presenter` feeds "presenter" in /api/components.
  explicit ExperimentApi(ExperimentManager& manager, bool (*has_presenter)(std::string_view) = nullptr);

  std::optional<HttpAnswer> HandleApi(const ApiRequest& request) override;
  void Tick(Publisher& out) override;
  std::vector<std::string> Greeting() override;
  std::vector<std::string> Subscribed(const std::string& id) override;
  void SetWatched(const std::string& id, bool watched) override;

 private:
  struct Progress {  // what the last tick sent of one experiment
    std::int64_t curve_episodes = 0;  // in the last curve message
    std::uint64_t frame_seen = 0;
    std::int64_t total_steps = 0;
    std::chrono::steady_clock::time_point stats_time{};
    bool final_stats_sent = false;
  };

  HttpAnswer StartExperiment(const std::string& body);
  HttpAnswer ExperimentAction(const std::string& id, const std::string& action, const ApiRequest& request);
  std::string ExperimentsMessage() const;

  ExperimentManager& manager_;
  std::string components_;  // built once: the registry does not change while serving
  std::map<std::string, Progress> progress_;
  std::string last_list_signature_;
};

}  // namespace rlbridge::ui
