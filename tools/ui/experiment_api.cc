#include "tools/ui/experiment_api.h"

#include <unistd.h>

#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/plot/plot.h"
#include "tools/ui/components_json.h"

namespace rlbridge::ui {
namespace {

using nlohmann::json;

constexpr std::uintmax_t kMaxReportBytes = 256u << 20;

unsigned StatusOf(const ManagerError& e) {
  switch (e.kind()) {
    case ManagerError::Kind::kBadRequest: return 400;
    case ManagerError::Kind::kNotFound: return 404;
    case ManagerError::Kind::kConflict: return 409;
  }
  return 400;
}

HttpAnswer JsonAnswer(const json& value, unsigned status = 200) { return {status, "application/json", value.dump()}; }

// The body as a JSON object with only `known` fields, or ApiError 400 saying what is wrong.
json ParseObject(const std::string& body, std::initializer_list<std::string_view> known, std::string_view what) {
  const json value = json::parse(body.empty() ? "{}" : body, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) throw ApiError(400, std::string(what) + ": the body is not valid JSON");
  if (!value.is_object()) throw ApiError(400, std::string(what) + ": the body must be a JSON object");
  for (const auto& [key, field] : value.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string names;
    for (std::string_view name : known) names += (names.empty() ? "" : ", ") + std::string(name);
    throw ApiError(400, std::string(what) + ": unknown field '" + key + "' (known: " + names + ")");
  }
  return value;
}

std::string RequiredString(const json& object, const std::string& field, std::string_view what) {
  if (!object.contains(field)) throw ApiError(400, std::string(what) + ": field '" + field + "' is required");
  if (!object[field].is_string()) throw ApiError(400, std::string(what) + ": field '" + field + "' must be a string");
  return object[field];
}

// Parameter values travel as text; a number or boolean is accepted as the text it prints as.
std::string ParameterText(const json& value, const std::string& path) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
  if (value.is_number()) {
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text.precision(17);
    text << value.get<double>();
    return text.str();
  }
  throw ApiError(400, "parameter '" + path + "': the value must be a string, number or boolean");
}

json ViewJson(const ExperimentView& view) {
  json value = {{"id", view.id},
                {"agent", view.agent},
                {"environment", view.environment},
                {"problem_type", view.problem_type},
                {"status", StatusName(view.status)},
                {"episode", view.episode},
                {"total_steps", view.total_steps},
                {"presenting", view.presenting},
                {"seed", std::to_string(view.seed)},
                {"rerun", view.rerun}};
  if (!view.error.empty()) value["error"] = view.error;
  return value;
}

// The whole binned curve: a message replaces the one before (latest wins in a client's queue), so
// a page that misses some, or connects late, still draws every episode.
std::string CurveMessage(const std::string& id, const CurveBins& curve) {
  json bins = json::array();
  for (const CurveBin& bin : curve.bins())
    bins.push_back({static_cast<std::int64_t>(bin.first_x), static_cast<std::int64_t>(bin.last_x), bin.mean_y(), bin.min_y,
                    bin.max_y});
  return json{{"type", "curve"},
              {"id", id},
              {"episodes", curve.points()},
              {"episodes_per_bin", curve.points_per_bin()},
              {"bins", std::move(bins)}}
      .dump();
}

std::string ReadWhole(const std::filesystem::path& path, bool whole_rows = true) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw ApiError(404, "no report yet at " + path.string());
  if (size > kMaxReportBytes) throw ApiError(413, path.string() + " is over 256 MiB; read it from disk");
  std::ifstream file(path, std::ios::binary);
  std::string text(size, '\0');
  file.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(file.gcount()));
  // Only whole rows: the loop may be writing the next one right now.
  if (!whole_rows) return text;
  if (const std::size_t last_newline = text.rfind('\n'); last_newline != std::string::npos) text.resize(last_newline + 1);
  return text;
}

// The learning curve of the report's whole rows so far, drawn by `rlbridge plot`'s Plot in the bins
// the card draws (a million-episode run's SVG stays small). The rows are copied first, so gnuplot never reads a row the loop is still writing.
HttpAnswer PlotAnswer(const ExperimentManager& manager, const std::string& id) {
  const ExperimentView view = manager.View(id);
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("rlbridge-ui-" + std::to_string(::getpid()) + "-" + id);
  std::filesystem::create_directories(scratch);
  const std::filesystem::path rows = scratch / "episodes.csv", svg = scratch / "episodes.svg";
  {
    std::ofstream copy(rows, std::ios::binary);
    copy << ReadWhole(manager.ReportPath(id));
  }
  plot::PlotRequest request;
  request.series = {{rows, view.agent + " on " + view.environment + " (" + id + ")"}};
  request.output = svg;
  request.max_points = manager.limits().max_curve_bins;  // the card's bins
  request.overwrite = true;  // our own scratch folder
  try {
    plot::Plot(request);
  } catch (const plot::PlotError& e) {
    std::filesystem::remove_all(scratch);
    throw ApiError(409, std::string("cannot plot ") + id + " yet: " + e.what());
  }
  HttpAnswer answer{200, "image/svg+xml", ReadWhole(svg, /*whole_rows=*/false)};
  std::filesystem::remove_all(scratch);
  return answer;
}

}  // namespace

ExperimentApi::ExperimentApi(ExperimentManager& manager, bool (*has_presenter)(std::string_view))
    : manager_(manager), components_(ComponentsJson(has_presenter).dump()) {}

std::optional<HttpAnswer> ExperimentApi::HandleApi(const ApiRequest& request) {
  const bool get = request.method == "GET" || request.method == "HEAD";
  const auto wrong_method = [&](std::string_view allowed) {
    return HttpAnswer{405, "application/json",
                      json{{"error", request.method + " " + request.path + ": use " + std::string(allowed)}}.dump()};
  };
  try {
    if (request.path == "/api/components") return get ? HttpAnswer{200, "application/json", components_} : wrong_method("GET");
    if (request.path == "/api/fits") {
      if (!get) return wrong_method("GET");
      const auto environment = request.query.find("environment");
      if (environment == request.query.end()) throw ApiError(400, "GET /api/fits needs ?environment=NAME");
      try {
        return JsonAnswer(FitsJson(environment->second));
      } catch (const std::invalid_argument& e) {
        throw ApiError(404, e.what());
      }
    }
    if (request.path == "/api/experiments") {
      if (get) {
        json list = json::array();
        for (const ExperimentView& view : manager_.List()) list.push_back(ViewJson(view));
        return JsonAnswer(list);
      }
      return request.method == "POST" ? StartExperiment(request.body) : wrong_method("GET or POST");
    }
    constexpr std::string_view kPrefix = "/api/experiments/";
    if (request.path.starts_with(kPrefix)) {
      const std::string rest = request.path.substr(kPrefix.size());
      const std::size_t slash = rest.find('/');
      if (slash == std::string::npos || slash == 0) return std::nullopt;
      return ExperimentAction(rest.substr(0, slash), rest.substr(slash + 1), request);
    }
    return std::nullopt;
  } catch (const ManagerError& e) {
    throw ApiError(StatusOf(e), e.what());
  }
}

HttpAnswer ExperimentApi::StartExperiment(const std::string& body) {
  constexpr std::string_view kWhat = "POST /api/experiments";
  const json object = ParseObject(body, {"agent", "environment", "problem_type", "seed", "parameters"}, kWhat);
  StartRequest start;
  start.agent = RequiredString(object, "agent", kWhat);
  start.environment = RequiredString(object, "environment", kWhat);
  if (object.contains("problem_type")) {
    try {
      start.problem_type = ParseProblemType(RequiredString(object, "problem_type", kWhat));
    } catch (const std::invalid_argument& e) {
      throw ApiError(400, e.what());
    }
  }
  if (object.contains("seed")) {
    const json& seed = object["seed"];
    if (!seed.is_number_integer() || (seed.is_number_unsigned() ? seed.get<std::uint64_t>() >
                                                                       std::uint64_t(std::numeric_limits<std::int64_t>::max())
                                                                 : seed.get<std::int64_t>() < 0))
      throw ApiError(400, std::string(kWhat) + ": field 'seed' must be an integer in [0, 9223372036854775807]");
    start.seed = seed.get<std::uint64_t>();
  }
  if (object.contains("parameters")) {
    const json& parameters = object["parameters"];
    if (!parameters.is_object())
      throw ApiError(400, std::string(kWhat) + ": field 'parameters' must be an object {\"agent.alpha\": \"0.1\"}");
    if (parameters.size() > kMaxParameters)
      throw ApiError(400, std::string(kWhat) + ": " + std::to_string(parameters.size()) + " parameters, at most " +
                              std::to_string(kMaxParameters));
    for (const auto& [path, value] : parameters.items()) start.parameters.emplace_back(path, ParameterText(value, path));
  }
  return JsonAnswer(json{{"id", manager_.Start(start)}}, 201);
}

HttpAnswer ExperimentApi::ExperimentAction(const std::string& id, const std::string& action, const ApiRequest& request) {
  const bool get = request.method == "GET" || request.method == "HEAD";
  const std::string what = request.method + " " + request.path;
  manager_.View(id);  // 404 for an unknown id before anything else
  if (action == "report.csv" && get) return {200, "text/csv; charset=utf-8", ReadWhole(manager_.ReportPath(id))};
  if (action == "plot.svg" && get) return PlotAnswer(manager_, id);
  if (get) throw ApiError(405, what + ": use POST (or GET report.csv / plot.svg)");
  if (action == "parameters") {
    const json object = ParseObject(request.body, {"path", "value"}, what);
    const std::string path = RequiredString(object, "path", what);
    if (!object.contains("value")) throw ApiError(400, what + ": field 'value' is required");
    manager_.ChangeParameter(id, path, ParameterText(object["value"], path));
    return JsonAnswer(json::object());
  }
  if (action == "present") {
    const json object = ParseObject(request.body, {"on"}, what);
    if (!object.contains("on") || !object["on"].is_boolean())
      throw ApiError(400, what + ": field 'on' must be true or false");
    manager_.Present(id, object["on"].get<bool>());
    return JsonAnswer(json::object());
  }
  if (action == "close") {
    ParseObject(request.body, {}, what);
    manager_.Close(id);
    progress_.erase(id);
    return JsonAnswer(json::object());
  }
  if (action == "stop") {
    ParseObject(request.body, {}, what);
    const bool ended = manager_.Stop(id);
    return JsonAnswer(json{{"ended", ended}});
  }
  throw ApiError(404, "no API path " + request.path + " (actions: parameters, present, stop, close, report.csv, plot.svg)");
}

std::string ExperimentApi::ExperimentsMessage() const {
  json list = json::array();
  for (const ExperimentView& view : manager_.List()) list.push_back(ViewJson(view));
  return json{{"type", "experiments"}, {"experiments", std::move(list)}}.dump();
}

void ExperimentApi::Tick(Publisher& out) {
  const auto now = std::chrono::steady_clock::now();
  const std::vector<ExperimentView> views = manager_.List();
  std::string signature;
  for (const ExperimentView& view : views) signature += view.id + ":" + std::string(StatusName(view.status)) + ";";
  if (signature != last_list_signature_) {
    last_list_signature_ = signature;
    out.Broadcast(ExperimentsMessage(), "experiments");
  }
  for (const ExperimentView& view : views) {
    Progress& progress = progress_[view.id];
    if (auto frame = manager_.FrameNewerThan(view.id, progress.frame_seen))
      out.SendFrame(view.id, json{{"type", "frame"}, {"id", view.id}, {"svg", std::move(*frame)}}.dump());
    const bool running = view.status == ExperimentStatus::kRunning;
    if (!running && progress.final_stats_sent) continue;
    if (running && now - progress.stats_time < kStatsInterval) continue;
    const double seconds = std::chrono::duration<double>(now - progress.stats_time).count();
    const double steps_per_second =
        progress.stats_time == std::chrono::steady_clock::time_point{} || !running
            ? 0.0
            : static_cast<double>(view.total_steps - progress.total_steps) / seconds;
    progress.stats_time = now;
    progress.total_steps = view.total_steps;
    progress.final_stats_sent = !running;
    out.Broadcast(json{{"type", "stats"},
                       {"id", view.id},
                       {"episode", view.episode},
                       {"total_steps", view.total_steps},
                       {"steps_per_second", steps_per_second},
                       {"status", StatusName(view.status)}}
                      .dump(),
                  "stats:" + view.id);
    if (manager_.CurveEpisodes(view.id) == progress.curve_episodes) continue;
    const CurveBins curve = manager_.Curve(view.id);
    progress.curve_episodes = curve.points();
    out.Broadcast(CurveMessage(view.id, curve), "curve:" + view.id);
  }
}

std::vector<std::string> ExperimentApi::Greeting() {
  std::vector<std::string> messages{ExperimentsMessage()};
  // Each curve whole: a page that reconnects draws every episode so far.
  for (const ExperimentView& view : manager_.List()) {
    const CurveBins curve = manager_.Curve(view.id);
    if (curve.points() > 0) messages.push_back(CurveMessage(view.id, curve));
  }
  return messages;
}

std::vector<std::string> ExperimentApi::Subscribed(const std::string& id) {
  try {
    manager_.View(id);
  } catch (const ManagerError& e) {
    throw ApiError(404, e.what());
  }
  // The latest frame at once: a finished run's last one, or a running one's until the next.
  std::uint64_t seen = 0;
  if (auto frame = manager_.FrameNewerThan(id, seen)) return {json{{"type", "frame"}, {"id", id}, {"svg", std::move(*frame)}}.dump()};
  return {};
}

void ExperimentApi::SetWatched(const std::string& id, bool watched) {
  try {
    manager_.SetWatched(id, watched);
  } catch (const ManagerError&) {  // unknown ids never get subscribers
  }
}

}  // namespace rlbridge::ui
