#include "core/runs/run_manifest.h"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace rlbridge {
namespace {
using json = nlohmann::ordered_json;  // keeps the parameters in the order they apply
}

void WriteManifest(const std::filesystem::path& folder, const RunManifest& m) {
  json parameters = json::object();
  for (const auto& [path, value] : m.parameters) parameters[path] = value;
  const json document = {{"status", m.status},
                         {"exit_status", m.exit_status},
                         {"agent", m.agent},
                         {"env", m.environment},
                         {"setting", m.setting},
                         {"parameters", parameters},
                         {"replicate", m.replicate},
                         {"seed", m.seed},
                         {"version", m.version},
                         {"commit", m.commit},
                         {"host", m.host},
                         {"start", m.start},
                         {"end", m.end},
                         {"error", m.error},
                         {"log", m.log},
                         {"rerun", m.rerun}};
  json document_with_changes = document;
  if (!m.changes.empty()) {
    json changes = json::array();
    for (const RunChange& c : m.changes)
      changes.push_back({{"step", c.step}, {"episode", c.episode}, {"path", c.path}, {"value", c.value}, {"time", c.time}});
    document_with_changes["changes"] = std::move(changes);
  }
  const std::filesystem::path final_path = folder / kManifestFile;
  const std::filesystem::path temporary = folder / (std::string(kManifestFile) + ".tmp");
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << document_with_changes.dump(2) << "\n";
    file.flush();
    if (!file) throw std::runtime_error(temporary.string() + ": cannot write the run's manifest");
  }
  std::error_code error;
  std::filesystem::rename(temporary, final_path, error);  // atomic on POSIX: old or new, never half
  if (error)
    throw std::runtime_error(final_path.string() + ": cannot rename the manifest into place: " + error.message());
}

std::string ShellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-=/,:+") ==
                           std::string::npos)
    return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::optional<RunManifest> ReadManifest(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / kManifestFile;
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  std::stringstream text;
  text << file.rdbuf();
  try {
    const json d = json::parse(text.str());
    RunManifest m;
    m.status = d.at("status").get<std::string>();
    m.exit_status = d.at("exit_status").get<int>();
    m.agent = d.value("agent", "");
    m.environment = d.value("env", "");
    m.setting = d.value("setting", "");
    for (const auto& [key, value] : d.at("parameters").items())
      m.parameters.emplace_back(key, value.get<std::string>());
    m.replicate = d.value("replicate", 0);
    m.seed = d.at("seed").get<std::uint64_t>();
    m.version = d.value("version", "");
    m.commit = d.value("commit", "");
    m.host = d.value("host", "");
    m.start = d.value("start", "");
    m.end = d.value("end", "");
    m.error = d.value("error", "");
    m.log = d.value("log", "");
    m.rerun = d.value("rerun", "");
    if (d.contains("changes"))
      for (const auto& c : d.at("changes"))
        m.changes.push_back({c.at("step").get<std::int64_t>(), c.at("episode").get<std::int64_t>(),
                             c.at("path").get<std::string>(), c.at("value").get<std::string>(), c.value("time", "")});
    return m;
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not a run manifest (" + e.what() + "); delete it to redo the run");
  }
}

bool RunIsComplete(const std::filesystem::path& folder) {
  try {
    const auto manifest = ReadManifest(folder);
    return manifest && manifest->status == "complete";
  } catch (const std::runtime_error&) {
    return false;
  }
}

std::string UtcTimestamp() {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  const std::time_t time = std::chrono::system_clock::to_time_t(now);
  std::tm utc{};
  gmtime_r(&time, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace rlbridge
