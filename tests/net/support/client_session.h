// One whole RL-Glue session driven through codec/client: environment, agent and experiment on
// their own threads, running a fixed plan and recording everything the experiment saw. Two runs
// of the same plan must give equal SessionResults, whatever else the core is doing meanwhile.
#pragma once

#include <cstdint>
#include <future>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "codec/client/experiment.h"
#include "tests/net/support/deterministic_components.h"

namespace rlbridge::testing {

struct SessionPlan {
  std::string session;  // handshake name; empty = unnamed (grouped by arrival order)
  ComponentShape shape;
  int episodes = 3;
  // Pause point: the experiment stops before step `pause_at_step` of episode 2 (mid-episode)
  // until Resume(); 0 = no pause.
  int pause_at_step = 0;
};

struct SessionResults {
  std::string task_spec, agent_reply, env_reply;
  std::vector<double> returns;              // RL_return after each episode
  std::vector<std::int32_t> num_steps;      // RL_num_steps after each episode
  std::int32_t num_episodes = 0;
  std::int32_t rl_episode_terminal = -1;    // RL_episode(0) after the stepped episodes
  std::int32_t rl_episode_steps = -1;
  std::uint64_t fingerprint = 0;            // every observation, action, reward and flag seen
  bool operator==(const SessionResults&) const = default;
};

std::string Describe(const SessionResults& results);

class ClientSession {
 public:
  // Connects environment, agent and experiment in that order before returning (so unnamed
  // sessions started one after another group deterministically), then runs on threads.
  ClientSession(std::uint16_t port, SessionPlan plan);
  ~ClientSession();
  ClientSession(const ClientSession&) = delete;
  ClientSession& operator=(const ClientSession&) = delete;

  // True once the experiment is at its pause point (false if it failed or the deadline passed).
  bool WaitUntilPaused();
  void Resume();
  // Joins all three threads; the results, or the first error as text (client errors name the
  // role and what it waited for).
  SessionResults Wait();
  const std::string& error() const { return error_; }

 private:
  void RunExperiment(client::Experiment& experiment);

  SessionPlan plan_;
  CountingEnvironment environment_;
  ParityAgent agent_;
  SessionResults results_;
  std::promise<void> paused_, resume_;
  std::shared_future<void> resume_signal_;
  bool resumed_ = false;
  std::thread environment_thread_, agent_thread_, experiment_thread_;
  std::string environment_error_, agent_error_, experiment_error_, error_;
  bool joined_ = false;
};

// A plan run alone, start to end; throws std::runtime_error with the session's error if it fails.
SessionResults RunSession(std::uint16_t port, const SessionPlan& plan);

client::ConnectionOptions TestConnectionOptions(std::uint16_t port, const std::string& session);

}  // namespace rlbridge::testing
