// What the Experiment loop costs over calling the components by hand: steps/s of Grid + Q-learning
// through Experiment::Run against the same calls written out (state copy, action, perform, learn,
// episode restart on terminal or 500 steps). The difference is the loop's bookkeeping: limit
// checks, counters, the stop token, the parameter-change flag and observer dispatch.
#include <benchmark/benchmark.h>

#include <memory>

#include "agents/q_learning.h"
#include "core/experiment.h"
#include "environments/grid.h"

namespace rlbridge {
namespace {

constexpr int kStepsPerIteration = 100000;
constexpr int kStepLimit = 500;

class CountingObserver final : public ExperimentObserver {
 public:
  void StepDone() override { benchmark::DoNotOptimize(++steps_); }

 private:
  long steps_ = 0;
};

void ExperimentLoop(benchmark::State& state, bool with_observer) {
  auto runner = MakeExperiment("q-learning", "grid",
                               {.seed = 1,
                                .parameters = {{"experiment.episodes", "0"},
                                               {"experiment.steps_per_episode", std::to_string(kStepLimit)},
                                               {"experiment.total_steps", std::to_string(kStepsPerIteration)}}});
  CountingObserver observer;
  ExperimentObserver* observers[] = {&observer};
  std::span<ExperimentObserver* const> chosen = with_observer ? std::span(observers) : std::span<ExperimentObserver* const>();
  for (auto _ : state) {
    RunResult result = runner->Run(chosen);
    benchmark::DoNotOptimize(result.total_steps);
  }
  state.SetItemsProcessed(state.iterations() * kStepsPerIteration);
}

void BareCalls(benchmark::State& state) {
  QLearning agent;
  Grid environment;
  SeededRng agent_rng(1, "agent"), environment_rng(1, "environment");
  agent.BindRng(agent_rng);
  environment.BindRng(environment_rng);
  const auto description = environment.Description();
  Sample<int, int> sample{State<int>(1), Action<int>(1), State<int>(1), 0.0};
  for (auto _ : state) {
    agent.ExperimentStarted(description);
    environment.StartEpisode();
    agent.EpisodeStarted(environment.CurrentState());
    int episode_step = 0;
    for (int step = 0; step < kStepsPerIteration; ++step) {
      sample.previous_state.CopyFrom(environment.CurrentState());
      sample.action.CopyFrom(agent.GetActionWhenLearning(sample.previous_state));
      sample.reward = environment.PerformAction(sample.action);
      sample.current_state.CopyFrom(environment.CurrentState());
      agent.Learn(sample);
      if (sample.IsTerminal() || ++episode_step >= kStepLimit) {
        agent.EpisodeEnded();
        environment.StartEpisode();
        agent.EpisodeStarted(environment.CurrentState());
        episode_step = 0;
      }
    }
    benchmark::DoNotOptimize(agent.Q(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * kStepsPerIteration);
}

BENCHMARK(BareCalls)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ExperimentLoop, no_observer, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ExperimentLoop, one_observer, true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rlbridge
