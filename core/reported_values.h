// Named values a component or the experiment publishes for reports and live views (dotRL's
// [ReportedValue], COMPONENTS.md §2.6), as an explicit declaration instead of reflection.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rlbridge {

// When a value changes, so a report knows whether to sample it at every step or once per episode
// (averaging a per-episode value over steps would weight long episodes more).
enum class ValueCadence { kStep, kEpisode };

// One published value. std::nullopt means "no value yet" (written as an empty CSV cell).
struct ReportedValue {
  std::string name;         // e.g. "td_error", "episode_return"
  std::string description;  // one line, shown by `rlbridge list`
  std::function<std::optional<double>()> read;
  ValueCadence cadence = ValueCadence::kStep;
};

// What one source (experiment, agent or environment) publishes. Reading happens on the
// experiment's thread between steps, so `read` needs no locking.
class ReportedValues {
 public:
  void Publish(std::string name, std::string description, std::function<std::optional<double>()> read,
               ValueCadence cadence = ValueCadence::kStep) {
    values_.push_back({std::move(name), std::move(description), std::move(read), cadence});
  }
  // Convenience for a plain member: Publish("td_error", "last TD error", &td_error_).
  void Publish(std::string name, std::string description, const double* value) {
    Publish(std::move(name), std::move(description), [value]() -> std::optional<double> { return *value; });
  }
  const std::vector<ReportedValue>& All() const { return values_; }
  const ReportedValue* Find(std::string_view name) const {
    for (const auto& v : values_)
      if (v.name == name) return &v;
    return nullptr;
  }

 private:
  std::vector<ReportedValue> values_;
};

}  // namespace rlbridge
