// rlbridge.Agent's native half (NativeAgent on flat arrays) and rlbridge.run's: a RunSeries whose
// runs pair a registered agent with a Python environment (PythonEnvironment), so the loop, the
// report files and the aggregates are the core's, the same as `rlbridge run` writes.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "core/experiment.h"
#include "core/reporting/report_spec.h"
#include "core/runs/run_series.h"
#include "python/native/bindings.h"
#include "python/native/native_agent.h"
#include "python/native/python_environment.h"

namespace nb = nanobind;

namespace rlbridge::python {
namespace {

using AnyArray = nb::ndarray<nb::c_contig, nb::device::cpu>;
using Bounds = std::vector<std::pair<std::optional<double>, std::optional<double>>>;

// The dict of rlbridge.spaces.description_from: problem_type, observation, action, reward, discount.
DescriptionOfSpaces SpacesFrom(const nb::dict& description) {
  auto bounds = [](const Bounds& pairs) {
    std::vector<Bound> out;
    for (const auto& [min, max] : pairs) out.push_back({min, max});
    return out;
  };
  DescriptionOfSpaces spaces{{ParseProblemType(nb::cast<std::string>(description["problem_type"])),
                              bounds(nb::cast<Bounds>(description["observation"])),
                              bounds(nb::cast<Bounds>(description["action"])),
                              {},
                              nb::cast<double>(description["discount"])},
                             {}};
  const auto reward = nb::cast<std::pair<std::optional<double>, std::optional<double>>>(description["reward"]);
  spaces.reward = {reward.first, reward.second};
  spaces.observation_stats = nb::cast<std::vector<std::pair<double, double>>>(description["observation_stats"]);
  if (spaces.observation.empty() || spaces.action.empty())
    throw std::invalid_argument("an observation or action space without elements has no rlbridge description");
  return spaces;
}

void CheckArray(const AnyArray& array, bool int_elements, std::size_t size, const std::string& who, const char* what) {
  const bool dtype_ok = int_elements ? array.dtype() == nb::dtype<std::int64_t>() : array.dtype() == nb::dtype<double>();
  if (!dtype_ok) throw nb::type_error((who + ": " + what + " must be " + (int_elements ? "int64" : "float64")).c_str());
  if (array.size() != size)
    throw std::invalid_argument(who + ": " + what + " has " + std::to_string(array.size()) + " elements; expected " +
                                std::to_string(size));
}

template <class T>
nb::object NewArray(std::size_t size, T** data) {
  *data = new T[size]();
  nb::capsule owner(*data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return nb::cast(nb::ndarray<nb::numpy, T, nb::ndim<1>>(*data, {size}, owner));
}

// A fresh action array of the agent's element type, filled by `fill`.
template <class Fill>
nb::object ActionArray(NativeAgent& agent, Fill&& fill) {
  const std::size_t size = agent.Spaces().action.size();
  if (agent.Spaces().problem_type.action == ElementType::kInt) {
    std::int64_t* data = nullptr;
    nb::object array = NewArray(size, &data);
    fill(static_cast<void*>(data));
    return array;
  }
  double* data = nullptr;
  nb::object array = NewArray(size, &data);
  fill(static_cast<void*>(data));
  return array;
}

struct AgentHandle {
  std::unique_ptr<NativeAgent> agent;

  const void* Observation(const AnyArray& array, const char* what) const {
    const auto& spaces = agent->Spaces();
    CheckArray(array, spaces.problem_type.state == ElementType::kInt, spaces.observation.size(), agent->Name(), what);
    return array.data();
  }
};

struct EpisodeLog {
  std::vector<double> returns;
  std::vector<std::int64_t> lengths;
};

// Records each finished episode's return and length into a log that outlives the run (the series
// drops a run's observers when it ends), for rlbridge.run's result.
class EpisodeRecorder final : public ExperimentObserver {
 public:
  EpisodeRecorder(const ExperimentRunner& experiment, EpisodeLog& log)
      : return_(*experiment.Source("experiment")->Find("episode_return")),
        length_(*experiment.Source("experiment")->Find("episode_length")),
        log_(log) {}
  void EpisodeEnded() override {
    log_.returns.push_back(return_.read().value_or(0));
    log_.lengths.push_back(static_cast<std::int64_t>(length_.read().value_or(0)));
  }

 private:
  const ReportedValue& return_;
  const ReportedValue& length_;
  EpisodeLog& log_;
};

template <class S, class A>
std::unique_ptr<ExperimentRunner> MakePythonExperiment(const std::string& agent_name, const DescriptionOfSpaces& spaces,
                                                       const nb::object& make_env, PythonErrors& errors,
                                                       ExperimentConfig config) {
  nb::gil_scoped_acquire gil;
  nb::object reset, step;
  try {
    nb::tuple callables = nb::cast<nb::tuple>(make_env(config.seed));
    reset = callables[0];
    step = callables[1];
  } catch (nb::python_error& error) {
    throw std::runtime_error("making the Python environment raised " + errors.Keep(error));
  }
  std::unique_ptr<Component> component = MakeAgentFor(agent_name, spaces.problem_type);
  std::unique_ptr<Agent<S, A>> agent(static_cast<Agent<S, A>*>(component.release()));
  auto environment = std::make_unique<PythonEnvironment<S, A>>(std::move(reset), std::move(step), spaces, config.seed,
                                                               errors);
  return std::make_unique<Experiment<S, A>>(std::move(agent), std::move(environment), std::move(config));
}

nb::dict RunWithPythonEnvironment(const std::string& agent, const std::string& environment_name,
                                  const nb::dict& description, nb::object make_env,
                                  const std::vector<std::pair<std::string, std::string>>& parameters, std::uint64_t seed,
                                  int runs, const std::vector<std::string>& reports, const std::string& out) {
  const DescriptionOfSpaces spaces = SpacesFrom(description);
  PythonErrors errors;
  SeriesPlan plan;
  plan.agent = agent;
  plan.environment = environment_name;
  plan.parameters = parameters;
  plan.seed = seed;
  plan.runs = runs;
  plan.threads = 1;  // one Python interpreter steps every environment; on the caller's thread for Ctrl-C
  plan.problem_type = spaces.problem_type;
  for (const std::string& text : reports) {
    try {
      plan.reports.push_back(ParseReportSpec(text));
    } catch (const ReportSpecError& error) {
      throw ReportSpecError("report \"" + text + "\": " + error.what());
    }
  }
  if (plan.reports.empty()) plan.reports.push_back(DefaultReportSpec());
  for (ReportSpec& report : plan.reports)
    if (!out.empty() && std::filesystem::path(report.file).is_relative())
      report.file = (std::filesystem::path(out) / report.file).string();
  const ProblemType type = spaces.problem_type;
  plan.make_experiment = [&](ExperimentConfig config) -> std::unique_ptr<ExperimentRunner> {
    if (type == ProblemTypeOf<int, int>()) return MakePythonExperiment<int, int>(agent, spaces, make_env, errors, config);
    if (type == ProblemTypeOf<double, int>())
      return MakePythonExperiment<double, int>(agent, spaces, make_env, errors, config);
    return MakePythonExperiment<double, double>(agent, spaces, make_env, errors, config);
  };
  std::vector<EpisodeLog> logs(static_cast<std::size_t>(std::max(runs, 1)));
  std::optional<RunSeries> series;
  try {
    series.emplace(std::move(plan), [&](int run, const ExperimentRunner& experiment) {
      return std::make_unique<EpisodeRecorder>(experiment, logs[static_cast<std::size_t>(run - 1)]);
    });
  } catch (const std::exception&) {
    if (errors.first) throw nb::python_error(std::move(*errors.first));
    throw;
  }
  SeriesOutcome outcome;
  nb::list rows;
  {
    nb::gil_scoped_release release;
    outcome = series->Run([&errors] { return errors.first != nullptr; });
  }
  nb::list files;
  for (const auto& file : outcome.files) files.append(file.string());
  for (const RunRecord& record : outcome.runs) {
    nb::dict row;
    row["run"] = record.run;
    row["seed"] = record.seed;
    row["outcome"] = record.result.outcome == RunResult::Outcome::kCompleted ? "completed"
                     : record.result.outcome == RunResult::Outcome::kStopped ? "stopped"
                                                                             : "failed";
    row["error"] = record.result.error;
    row["episodes"] = record.result.episodes_completed;
    row["total_steps"] = record.result.total_steps;
    const EpisodeLog& log = logs[static_cast<std::size_t>(record.run - 1)];
    row["returns"] = log.returns;
    row["lengths"] = log.lengths;
    rows.append(row);
  }
  nb::dict result;
  result["runs"] = rows;
  result["files"] = files;
  result["stopped"] = outcome.stopped;
  if (errors.first) {
    nb::python_error error = std::move(*errors.first);
    const std::string where = outcome.FirstError();
    std::string note = errors.interrupted ? "rlbridge.run: stopped" + (where.empty() ? "" : " in " + where) +
                                                "; the reports hold the rows complete so far"
                                          : "rlbridge.run: " + where;
    if (nb::hasattr(error.value(), "add_note")) error.value().attr("add_note")(note);
    throw error;
  }
  return result;
}

}  // namespace

void BindAgents(nb::module_& module) {
  nb::class_<AgentHandle>(module, "Agent", "One registered agent called on flat int64 or float64 arrays.")
      .def("__init__",
           [](AgentHandle* self, const std::string& name, const nb::dict& description,
              const std::map<std::string, std::string>& parameters, std::uint64_t seed) {
             new (self) AgentHandle{NativeAgent::Make(name, SpacesFrom(description), parameters, seed)};
           },
           nb::arg("name"), nb::arg("description"), nb::arg("parameters"), nb::arg("seed"))
      .def_prop_ro("name", [](AgentHandle& self) { return self.agent->Name(); })
      .def("parameters", [](AgentHandle& self) { return ParameterValues(self.agent->Agent()); })
      .def("reported", [](AgentHandle& self) { return self.agent->Reported(); })
      .def("episode_started",
           [](AgentHandle& self, AnyArray observation) {
             self.agent->EpisodeStarted(self.Observation(observation, "observation"));
           })
      .def("get_action_when_learning",
           [](AgentHandle& self, AnyArray observation) {
             const void* in = self.Observation(observation, "observation");
             return ActionArray(*self.agent, [&](void* out) { self.agent->GetActionWhenLearning(in, out); });
           })
      .def("get_action_when_not_learning",
           [](AgentHandle& self, AnyArray observation) {
             const void* in = self.Observation(observation, "observation");
             return ActionArray(*self.agent, [&](void* out) { self.agent->GetActionWhenNotLearning(in, out); });
           })
      .def("learn",
           [](AgentHandle& self, AnyArray observation, AnyArray action, double reward, AnyArray next_observation,
              bool terminated) {
             const auto& spaces = self.agent->Spaces();
             CheckArray(action, spaces.problem_type.action == ElementType::kInt, spaces.action.size(),
                        self.agent->Name(), "action");
             self.agent->Learn(self.Observation(observation, "observation"), action.data(), reward,
                               self.Observation(next_observation, "next_observation"), terminated);
           })
      .def("episode_ended", [](AgentHandle& self) { self.agent->EpisodeEnded(); })
      .def("experiment_ended", [](AgentHandle& self) { self.agent->ExperimentEnded(); });
  module.def("run_with_python_environment", &RunWithPythonEnvironment, nb::arg("agent"), nb::arg("environment_name"),
             nb::arg("description"), nb::arg("make_env"), nb::arg("parameters"), nb::arg("seed"), nb::arg("runs"),
             nb::arg("reports"), nb::arg("out"),
             "Runs a registered agent on a Python environment (rlbridge.run): make_env(seed) -> (reset, step).");
}

}  // namespace rlbridge::python
