#include "core/config/run_settings.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/reporting/number_format.h"

namespace rlbridge {
namespace {

using nlohmann::json;

std::string CanonicalPath(std::string path) {
  constexpr std::string_view kLongRoot = "environment.";
  if (path.starts_with(kLongRoot)) path = "env." + path.substr(kLongRoot.size());
  return path;
}

class Reader {
 public:
  explicit Reader(std::string_view origin) : origin_(origin) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw RunSettingsError(std::string(origin_) + ": " + where + ": " + what);
  }

  std::string ParameterText(const json& value, const std::string& where) const {
    switch (value.type()) {
      case json::value_t::string: return value.get<std::string>();
      case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
      case json::value_t::number_integer: return std::to_string(value.get<std::int64_t>());
      case json::value_t::number_unsigned: return std::to_string(value.get<std::uint64_t>());
      case json::value_t::number_float: return FormatShortest(value.get<double>());
      default: Fail(where, "a parameter value must be a number, a boolean or a string");
    }
  }

  // {"alpha": 0.1, "policy": {"temperature": 1}} under "agent" -> agent.alpha, agent.policy.temperature
  void AddParameters(const json& object, const std::string& prefix, RunSettings& settings,
                     std::initializer_list<std::string_view> reserved = {}) const {
    for (const auto& [key, value] : object.items()) {
      if (std::find(reserved.begin(), reserved.end(), key) != reserved.end()) continue;
      const std::string path = prefix + "." + key;
      if (value.is_object()) AddParameters(value, path, settings);
      else settings.SetParameter(path, ParameterText(value, path));
    }
  }

  std::string Component(const json& value, const std::string& key, RunSettings& settings) const {
    if (value.is_string()) return value.get<std::string>();
    if (!value.is_object()) Fail(key, "expected a name (\"" + key + "\": \"grid\") or an object with \"name\"");
    const auto name = value.find("name");
    if (name == value.end() || !name->is_string()) Fail(key, "the object needs \"name\": \"<component>\"");
    AddParameters(value, key, settings, {"name"});
    return name->get<std::string>();
  }

  void Experiment(const json& value, RunSettings& settings) const {
    if (!value.is_object()) Fail("experiment", "expected an object, e.g. {\"episodes\": 100, \"seed\": 7}");
    if (const auto seed = value.find("seed"); seed != value.end()) {
      if (!seed->is_number_unsigned()) Fail("experiment.seed", "expected a whole number in [0, 2^64)");
      settings.seed = seed->get<std::uint64_t>();
    }
    if (const auto runs = value.find("runs"); runs != value.end()) {
      if (!runs->is_number_integer() || runs->get<std::int64_t>() < 1 ||
          runs->get<std::int64_t>() > std::numeric_limits<int>::max())
        Fail("experiment.runs", "expected a whole number >= 1");
      settings.runs = runs->get<int>();
    }
    AddParameters(value, "experiment", settings, {"seed", "runs"});
  }

  void Reports(const json& value, RunSettings& settings) const {
    if (!value.is_array()) Fail("reports", "expected an array of report spec strings");
    for (const auto& spec : value) {
      if (!spec.is_string()) Fail("reports", "each report is a spec string such as \"file=returns.csv,every=episode\"");
      settings.reports.push_back(spec.get<std::string>());
    }
  }

 private:
  std::string_view origin_;
};

}  // namespace

void RunSettings::SetParameter(std::string path, std::string value) {
  path = CanonicalPath(std::move(path));
  const auto same = std::find_if(parameters.begin(), parameters.end(), [&](const auto& p) { return p.first == path; });
  if (same != parameters.end()) same->second = std::move(value);
  else parameters.emplace_back(std::move(path), std::move(value));
}

RunSettings ParseRunSettings(std::string_view json_text, std::string_view origin) {
  const Reader reader(origin);
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw RunSettingsError(std::string(origin) + ": not valid JSON: " + e.what());
  }
  if (!document.is_object()) reader.Fail("top level", "expected an object with env, agent, experiment, reports");
  RunSettings settings;
  for (const auto& [key, value] : document.items()) {
    if (key == "env") settings.environment = reader.Component(value, "env", settings);
    else if (key == "agent") settings.agent = reader.Component(value, "agent", settings);
    else if (key == "experiment") reader.Experiment(value, settings);
    else if (key == "reports") reader.Reports(value, settings);
    else reader.Fail(key, "unknown key; valid: env, agent, experiment, reports");
  }
  return settings;
}

RunSettings ReadRunSettingsFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw RunSettingsError(path.string() + ": cannot open config file");
  std::stringstream text;
  text << file.rdbuf();
  return ParseRunSettings(text.str(), path.string());
}

RunSettings Overlay(RunSettings base, const RunSettings& overrides) {
  if (!overrides.agent.empty()) base.agent = overrides.agent;
  if (!overrides.environment.empty()) base.environment = overrides.environment;
  for (const auto& [path, value] : overrides.parameters) base.SetParameter(path, value);
  if (overrides.seed) base.seed = overrides.seed;
  if (overrides.runs) base.runs = overrides.runs;
  if (!overrides.reports.empty()) base.reports = overrides.reports;
  return base;
}

}  // namespace rlbridge
