#include "tests/net/support/client_session.h"

#include <bit>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include "tests/net/support/raw_connection.h"

namespace rlbridge::testing {

namespace {

// FNV-1a over 64-bit words: order-sensitive, so a reply delivered to the wrong step shows too.
void Mix(std::uint64_t& hash, std::uint64_t word) {
  for (int byte = 0; byte < 8; ++byte) {
    hash ^= (word >> (8 * byte)) & 0xff;
    hash *= 0x100000001b3ULL;
  }
}

void Mix(std::uint64_t& hash, const wire::AbstractType& value) {
  Mix(hash, value.ints.size());
  for (std::int32_t i : value.ints) Mix(hash, static_cast<std::uint32_t>(i));
  Mix(hash, value.doubles.size());
  for (double d : value.doubles) Mix(hash, std::bit_cast<std::uint64_t>(d));
  Mix(hash, value.chars.size());
  for (char c : value.chars) Mix(hash, static_cast<unsigned char>(c));
}

// Each role's loop as a thread body: errors are kept as text for Wait() to report.
template <class Body>
std::thread Spawn(std::string& error, Body body) {
  return std::thread([&error, body = std::move(body)]() mutable {
    try {
      body();
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
}

}  // namespace

client::ConnectionOptions TestConnectionOptions(std::uint16_t port, const std::string& session) {
  client::ConnectionOptions options;
  options.port = port;
  options.session = session;
  options.max_connect_wait = std::chrono::seconds(10);
  // A guard against a hung core, not a timing expectation: the tests fail loudly instead.
  options.reply_timeout = std::chrono::seconds(60);
  return options;
}

std::string Describe(const SessionResults& r) {
  std::ostringstream out;
  out << "episodes=" << r.num_episodes << " returns=[";
  for (double v : r.returns) out << v << " ";
  out << "] steps=[";
  for (auto v : r.num_steps) out << v << " ";
  out << "] rl_episode=" << r.rl_episode_terminal << "/" << r.rl_episode_steps << " fingerprint=" << std::hex
      << r.fingerprint << std::dec << " agent='" << r.agent_reply << "' env='" << r.env_reply << "'";
  return out.str();
}

ClientSession::ClientSession(std::uint16_t port, SessionPlan plan)
    : plan_(std::move(plan)), environment_(plan_.shape), resume_signal_(resume_.get_future().share()) {
  const client::ConnectionOptions options = TestConnectionOptions(port, plan_.session);
  client::Transport environment_connection = client::ConnectEnvironment(options);
  client::Transport agent_connection = client::ConnectAgent(options);
  auto experiment = std::make_unique<client::Experiment>(options);
  experiment->Connect();
  environment_thread_ = Spawn(environment_error_, [this, c = std::move(environment_connection)]() mutable {
    client::RunEnvironment(c, environment_);
  });
  agent_thread_ = Spawn(agent_error_, [this, c = std::move(agent_connection)]() mutable { client::RunAgent(c, agent_); });
  experiment_thread_ = Spawn(experiment_error_, [this, e = std::move(experiment)]() mutable {
    try {
      RunExperiment(*e);
    } catch (...) {
      e->Close();  // so the core ends the session and the other two threads return
      throw;
    }
  });
}

ClientSession::~ClientSession() {
  Resume();
  if (!joined_) Wait();
}

void ClientSession::RunExperiment(client::Experiment& experiment) {
  SessionResults& r = results_;
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  r.task_spec = experiment.Init();
  r.agent_reply = experiment.AgentMessage("hello agent");
  r.env_reply = experiment.EnvMessage("hello env");
  for (int episode = 1; episode <= plan_.episodes; ++episode) {
    const client::StartResult start = experiment.Start();
    Mix(hash, start.observation);
    Mix(hash, start.action);
    for (int step = 1;; ++step) {
      if (episode == 2 && step == plan_.pause_at_step) {
        paused_.set_value();
        resume_signal_.wait();
      }
      const client::StepResult result = experiment.Step();
      Mix(hash, static_cast<std::uint32_t>(result.terminal));
      Mix(hash, std::bit_cast<std::uint64_t>(result.reward));
      Mix(hash, result.observation);
      Mix(hash, result.action);
      if (result.terminal == 1) break;
    }
    r.returns.push_back(experiment.Return());
    r.num_steps.push_back(experiment.NumSteps());
  }
  r.rl_episode_terminal = experiment.Episode(0);
  r.rl_episode_steps = experiment.NumSteps();
  r.num_episodes = experiment.NumEpisodes();
  experiment.Cleanup();
  r.fingerprint = hash;
  experiment.Close();
}

bool ClientSession::WaitUntilPaused() {
  return paused_.get_future().wait_for(kEventDeadline) == std::future_status::ready;
}

void ClientSession::Resume() {
  if (resumed_) return;
  resumed_ = true;
  resume_.set_value();
}

SessionResults ClientSession::Wait() {
  Resume();
  experiment_thread_.join();
  agent_thread_.join();
  environment_thread_.join();
  joined_ = true;
  for (const std::string* e : {&experiment_error_, &agent_error_, &environment_error_}) {
    if (!e->empty()) error_ += (error_.empty() ? "" : "; ") + *e;
  }
  return results_;
}

SessionResults RunSession(std::uint16_t port, const SessionPlan& plan) {
  ClientSession session(port, plan);
  SessionResults results = session.Wait();
  if (!session.error().empty()) throw std::runtime_error("session '" + plan.session + "': " + session.error());
  return results;
}

}  // namespace rlbridge::testing
