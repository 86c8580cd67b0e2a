// The tabular actor-critic learns the grid: over 5 seeds, the mean return of its last 50 of 400
// episodes beats a random agent's, with the two 95 % confidence intervals (Student's t, core/runs)
// apart. Episodes are cut at 500 steps, as in dotRL's default experiment.
#include <gtest/gtest.h>

#include <vector>

#include "core/experiment.h"
#include "core/runs/aggregate.h"

namespace rlbridge {
namespace {

constexpr int kEpisodes = 400, kLastEpisodes = 50, kSeeds = 5;

// The mean return of the last kLastEpisodes episodes of one run.
double LateMeanReturn(const char* agent, std::uint64_t seed) {
  auto runner = MakeExperiment(agent, "grid",
                               {.seed = seed, .parameters = {{"experiment.episodes", std::to_string(kEpisodes)}}});
  struct Returns final : ExperimentObserver {
    const ReportedValues* values;
    std::vector<double> returns;
    void EpisodeEnded() override { returns.push_back(*values->Find("episode_return")->read()); }
  } returns;
  returns.values = runner->Source("experiment");
  ExperimentObserver* observers[] = {&returns};
  EXPECT_EQ(runner->Run(observers).outcome, RunResult::Outcome::kCompleted);
  double sum = 0;
  for (int e = kEpisodes - kLastEpisodes; e < kEpisodes; ++e) sum += returns.returns.at(e);
  return sum / kLastEpisodes;
}

Summary Over5Seeds(const char* agent) {
  std::vector<double> means;
  for (int seed = 1; seed <= kSeeds; ++seed) means.push_back(LateMeanReturn(agent, seed));
  return Summarize(means);
}

TEST(ActorCriticLearningTest, TabularActorCriticBeatsARandomAgentOnTheGrid) {
  const Summary learned = Over5Seeds("actor-critic"), random = Over5Seeds("random");
  const double learned_low = *learned.mean - *learned.confidence_half_width;
  const double random_high = *random.mean + *random.confidence_half_width;
  EXPECT_GT(learned_low, random_high) << "actor-critic " << *learned.mean << " ± " << *learned.confidence_half_width
                                      << ", random " << *random.mean << " ± " << *random.confidence_half_width;
  std::cout << "mean return of the last " << kLastEpisodes << " episodes: actor-critic " << *learned.mean << " ± "
            << *learned.confidence_half_width << ", random " << *random.mean << " ± " << *random.confidence_half_width
            << " (95 %, " << kSeeds << " seeds)\n";
}

}  // namespace
}  // namespace rlbridge
