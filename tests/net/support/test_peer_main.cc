// rlbridge_test_peer ROLE PORT SESSION: one RL-Glue client in its own process, so a test can
// kill -9 it mid-episode. Built on codec/client with the deterministic components; the
// environment never ends an episode, and the experiment prints "mid-episode" once it is inside
// one (after three steps), then steps until it is killed. Role "experiment-init" sends its
// handshake and RL_init, prints "sent RL_init" and waits for a reply (a test kills it first).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "codec/client/agent_client.h"
#include "codec/client/environment_client.h"
#include "codec/client/experiment.h"
#include "tests/net/support/client_session.h"
#include "tests/net/support/deterministic_components.h"
#include "tests/net/support/raw_connection.h"
#include "tests/net/support/scripted_peer.h"

int main(int argc, char** argv) {
  using namespace rlbridge;
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s agent|environment|experiment|experiment-init PORT SESSION\n", argv[0]);
    return 2;
  }
  const std::string role = argv[1];
  const client::ConnectionOptions options =
      testing::TestConnectionOptions(static_cast<std::uint16_t>(std::atoi(argv[2])), argv[3]);
  try {
    if (role == "environment") {
      testing::CountingEnvironment environment({.observation_ints = 5, .observation_doubles = 5, .episode_length = 0, .salt = 0});
      client::RunEnvironment(environment, options);
    } else if (role == "agent") {
      testing::ParityAgent agent;
      client::RunAgent(agent, options);
    } else if (role == "experiment-init") {
      testing::RawExperiment experiment(static_cast<std::uint16_t>(std::atoi(argv[2])), argv[3]);
      if (!experiment.connection().Send(testing::Frame(wire::ToInt(wire::Code::kRLInit)))) return 3;
      std::printf("sent RL_init\n");
      std::fflush(stdout);
      experiment.connection().ReadFrame();
    } else if (role == "experiment") {
      client::Experiment experiment(options);
      experiment.Init();
      experiment.Start();
      for (int step = 1;; ++step) {
        experiment.Step();
        if (step == 3) {
          std::printf("mid-episode\n");
          std::fflush(stdout);
        }
      }
    } else {
      std::fprintf(stderr, "unknown role '%s'\n", role.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rlbridge_test_peer %s: %s\n", role.c_str(), e.what());
    return 3;
  }
  return 0;
}
