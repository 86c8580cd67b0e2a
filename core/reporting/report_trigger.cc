#include "core/reporting/report_trigger.h"

namespace rlbridge {

std::string TriggerSpec::Spelling() const {
  switch (unit) {
    case Unit::kEpisodes: return interval == 1 ? "episode" : std::to_string(interval) + "-episodes";
    case Unit::kSteps: return interval == 1 ? "step" : std::to_string(interval) + "-steps";
    case Unit::kExperiment: return "experiment";
  }
  return {};
}

bool ReportTrigger::StepDone() {
  ++steps_;
  ++steps_since_row_;
  return spec_.unit == TriggerSpec::Unit::kSteps && steps_ % spec_.interval == 0;
}

bool ReportTrigger::EpisodeEnded() {
  ++episodes_;
  ++episodes_since_row_;
  return spec_.unit == TriggerSpec::Unit::kEpisodes && episodes_ % spec_.interval == 0;
}

bool ReportTrigger::ExperimentEnded() const {
  switch (spec_.unit) {
    case TriggerSpec::Unit::kEpisodes: return episodes_since_row_ > 0;
    case TriggerSpec::Unit::kSteps: return steps_since_row_ > 0;
    case TriggerSpec::Unit::kExperiment: return true;
  }
  return false;
}

void ReportTrigger::RowWritten() {
  steps_since_row_ = 0;
  episodes_since_row_ = 0;
}

}  // namespace rlbridge
