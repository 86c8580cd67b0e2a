#include "core/reporting/report_spec.h"

#include <algorithm>
#include <charconv>
#include <set>

namespace rlbridge {
namespace {

constexpr std::string_view kTriggerChoices = "episode, N-episodes, step, N-steps, experiment (N >= 1)";
constexpr std::string_view kSourceChoices = "experiment, agent, env";

std::vector<std::string_view> Split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::string AccumulatorChoices() {
  std::string choices;
  for (auto name : AccumulatorNames()) choices += (choices.empty() ? "" : ", ") + std::string(name);
  return choices;
}

bool IsValueName(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

TriggerSpec ParseTrigger(std::string_view text) {
  if (text == "episode") return {TriggerSpec::Unit::kEpisodes, 1};
  if (text == "step") return {TriggerSpec::Unit::kSteps, 1};
  if (text == "experiment") return {TriggerSpec::Unit::kExperiment, 1};
  const std::size_t dash = text.find('-');
  if (dash != std::string_view::npos) {
    const std::string_view unit = text.substr(dash + 1);
    std::int64_t interval = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + dash, interval);
    const bool whole_number = error == std::errc{} && end == text.data() + dash && dash > 0;
    if (whole_number && interval >= 1 && unit == "episodes") return {TriggerSpec::Unit::kEpisodes, interval};
    if (whole_number && interval >= 1 && unit == "steps") return {TriggerSpec::Unit::kSteps, interval};
  }
  throw ReportSpecError("every=" + std::string(text) + ": not a trigger; valid: " + std::string(kTriggerChoices));
}

}  // namespace

std::string_view ReportSourceName(ReportSource source) {
  switch (source) {
    case ReportSource::kExperiment: return "experiment";
    case ReportSource::kAgent: return "agent";
    case ReportSource::kEnvironment: return "env";
  }
  return {};
}

std::string ColumnSpec::Header() const {
  std::string header;
  if (source != ReportSource::kExperiment) header = std::string(ReportSourceName(source)) + ".";
  header += value;
  if (accumulator != Accumulator::kCurrent) header += ":" + std::string(AccumulatorName(accumulator));
  return header;
}

std::string ReportSpec::Spelling() const {
  std::string text = "file=" + file + ",every=" + trigger.Spelling() + ",columns=";
  for (std::size_t i = 0; i < columns.size(); ++i) text += (i ? ";" : "") + columns[i].Header();
  return text;
}

ColumnSpec ParseColumnSpec(std::string_view text) {
  ColumnSpec column;
  std::string_view rest = text;
  if (const std::size_t colon = rest.find(':'); colon != std::string_view::npos) {
    const std::string_view name = rest.substr(colon + 1);
    const auto accumulator = ParseAccumulator(name);
    if (!accumulator)
      throw ReportSpecError("column '" + std::string(text) + "': no accumulator '" + std::string(name) +
                            "'; valid: " + AccumulatorChoices());
    column.accumulator = *accumulator;
    rest = rest.substr(0, colon);
  }
  if (const std::size_t dot = rest.find('.'); dot != std::string_view::npos) {
    const std::string_view source = rest.substr(0, dot);
    if (source == "experiment") column.source = ReportSource::kExperiment;
    else if (source == "agent") column.source = ReportSource::kAgent;
    else if (source == "env" || source == "environment") column.source = ReportSource::kEnvironment;
    else
      throw ReportSpecError("column '" + std::string(text) + "': no source '" + std::string(source) +
                            "'; valid: " + std::string(kSourceChoices));
    rest = rest.substr(dot + 1);
  }
  if (!IsValueName(rest))
    throw ReportSpecError("column '" + std::string(text) +
                          "': expected [source.]value[:accumulator] with a value name of letters, digits "
                          "and '_' (e.g. agent.td_error:mean)");
  column.value = std::string(rest);
  return column;
}

ReportSpec ParseReportSpec(std::string_view text) {
  ReportSpec spec = DefaultReportSpec("");
  std::set<std::string_view> seen;
  for (std::string_view item : Split(text, ',')) {
    const std::size_t equals = item.find('=');
    const std::string_view key = item.substr(0, equals);
    if (equals == std::string_view::npos || (key != "file" && key != "every" && key != "columns"))
      throw ReportSpecError("'" + std::string(item) + "': expected file=PATH, every=TRIGGER or columns=LIST");
    if (!seen.insert(key).second) throw ReportSpecError("'" + std::string(key) + "=' given twice");
    const std::string_view value = item.substr(equals + 1);
    if (key == "file") {
      spec.file = std::string(value);
    } else if (key == "every") {
      spec.trigger = ParseTrigger(value);
    } else {
      spec.columns.clear();
      std::set<std::string> headers;
      for (std::string_view column_text : Split(value, ';')) {
        ColumnSpec column = ParseColumnSpec(column_text);
        if (!headers.insert(column.Header()).second)
          throw ReportSpecError("column '" + column.Header() + "' listed twice");
        spec.columns.push_back(std::move(column));
      }
    }
  }
  if (spec.file.empty()) throw ReportSpecError("no file=PATH (e.g. file=returns.csv)");
  return spec;
}

ReportSpec DefaultReportSpec(std::string file) {
  return {std::move(file),
          {TriggerSpec::Unit::kEpisodes, 1},
          {{ReportSource::kExperiment, "episode", Accumulator::kCurrent},
           {ReportSource::kExperiment, "episode_length", Accumulator::kCurrent},
           {ReportSource::kExperiment, "episode_return", Accumulator::kCurrent}}};
}

}  // namespace rlbridge
