// Kimura's robot, the continuous labyrinth and the triple inverted pendulum as real processes:
// `rlbridge serve-env NAME` passes `rlbridge check environment` (no row FAILs; the serve adapter
// closes on the battery's empty action, as for the grid, so the rows after it SKIP), and the
// Task Spec it answers to env_init carries the description's DOUBLES bounds (dotRL could not expose
// two of them at all: their descriptions had no bounds, golden/taskspec_strings.txt).
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>

#include <boost/asio.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "tests/support/shared_data.h"

#include "codec/taskspec/taskspec.h"
#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "core/registry.h"
#include "proxies/description_taskspec.h"
#include "tests/check/check_process.h"
#include "tests/net/support/child_process.h"

namespace rlbridge {
namespace {

using boost::asio::ip::tcp;

// A bound on waiting for a stuck process, so a failure shows instead of a hang; no outcome
// depends on how long anything takes.
constexpr int kDeadlineMs = 30'000;

// Plays the core for one served environment: accepts it, asks env_init, ends with kRLTerm.
class OneShotCore {
 public:
  OneShotCore() : acceptor_(io_, tcp::endpoint(boost::asio::ip::address_v4::loopback(), 0)) {}
  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }

  // The task spec the environment answers, or "" with `error` set.
  std::string TaskSpec(std::string& error) {
    if (!Readable(acceptor_.native_handle())) {
      error = "the served environment never connected";
      return "";
    }
    socket_ = acceptor_.accept();
    wire::Decoder<wire::Connect> handshake;
    if (!Read(handshake, error)) return "";
    Send(wire::EnvInit{});
    const wire::EnvReply* init = Read(replies_, error);
    if (!init) return "";
    const auto* spec = std::get_if<wire::EnvInitTaskSpec>(init);
    if (!spec) {
      error = "env_init answered with another message";
      return "";
    }
    std::string text = spec->task_spec;
    Send(wire::Term{});
    if (!Read(replies_, error)) return "";
    return text;
  }

 private:
  static bool Readable(int fd) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, kDeadlineMs) == 1;
  }
  template <class M>
  void Send(const M& message) {
    const std::span<const std::uint8_t> frame = encoder_.Encode(message);
    boost::asio::write(socket_, boost::asio::buffer(frame.data(), frame.size()));
  }
  template <class M>
  const M* Read(wire::Decoder<M>& decoder, std::string& error) {
    for (;;) {
      if (const M* message = decoder.Next()) return message;
      if (decoder.failed()) error = "undecodable bytes from the served environment";
      else if (!Readable(socket_.native_handle())) error = "no reply from the served environment";
      if (!error.empty()) return nullptr;
      const std::span<std::uint8_t> space = decoder.Prepare(4096);
      boost::system::error_code failure;
      const std::size_t received = socket_.read_some(boost::asio::buffer(space.data(), space.size()), failure);
      if (failure) {
        error = "the served environment closed: " + failure.message();
        return nullptr;
      }
      decoder.Commit(received);
    }
  }

  boost::asio::io_context io_;
  tcp::acceptor acceptor_;
  tcp::socket socket_{io_};
  wire::Encoder encoder_;
  wire::Decoder<wire::EnvReply> replies_;
};

std::vector<std::string> ServeEnv(const std::string& name, std::uint16_t port) {
  return {RLBRIDGE_BINARY, "serve-env", name, "--port", std::to_string(port)};
}

class ServedEnvironment : public ::testing::TestWithParam<std::string> {};

TEST_P(ServedEnvironment, PassesTheEnvironmentBattery) {
  const std::string name = GetParam();
  const auto run = conformance::testing::RunCheck("environment", {},
                                                  [&](std::uint16_t port) { return ServeEnv(name, port); });
  ASSERT_TRUE(run.report.is_object()) << run.Table();
  EXPECT_EQ(run.exit_code, 0) << run.Table();
  EXPECT_TRUE(run.report["passed"].get<bool>()) << run.Table();
  for (const auto& row : run.report["checks"]) EXPECT_NE(row["result"], "FAIL") << run.Table();
  EXPECT_EQ(run.Row("env_init")["result"], "PASS") << run.Table();
  // Every step's reward and observation were checked against the spec's ranges.
  EXPECT_EQ(run.Row("env_start")["result"], "PASS") << run.Table();
  EXPECT_EQ(run.Row("env_step to terminal")["result"], "PASS") << run.Table();
}

TEST_P(ServedEnvironment, TaskSpecCarriesTheDescribedDoublesBounds) {
  const std::string name = GetParam();
  OneShotCore core;
  testing::ChildProcess served(ServeEnv(name, core.port()));
  std::string error;
  const std::string text = core.TaskSpec(error);
  ASSERT_EQ(error, "");
  const auto status = served.WaitForExit(std::chrono::milliseconds(kDeadlineMs));
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << testing::DescribeWaitStatus(*status);

  const auto parsed = taskspec::Parse(text);
  const auto* spec = std::get_if<taskspec::TaskSpec>(&parsed);
  ASSERT_NE(spec, nullptr) << text;
  ASSERT_GT(spec->NumDoubleObservations(), 0u) << text;
  EXPECT_EQ(spec->NumIntObservations(), 0u) << text;
  for (std::size_t i = 0; i < spec->NumDoubleObservations(); ++i) {
    EXPECT_TRUE(spec->DoubleObservation(i).min.is_value()) << "dimension " << i << ": " << text;
    EXPECT_TRUE(spec->DoubleObservation(i).max.is_value()) << "dimension " << i << ": " << text;
  }
  EXPECT_TRUE(spec->reward.min.is_value() && spec->reward.max.is_value()) << text;

  // Exactly the description of a default instance.
  const auto& registry = Registry::Instance();
  const ProblemType type = registry.Find(ComponentKind::kEnvironment, name).at(0).problem_type;
  taskspec::TaskSpec expected;
  if (type == ProblemTypeOf<double, int>()) {
    expected = proxies::TaskSpecFromDescription(registry.MakeEnvironment<double, int>(name)->Description());
  } else {
    expected = proxies::TaskSpecFromDescription(registry.MakeEnvironment<double, double>(name)->Description());
  }
  EXPECT_EQ(spec->observations, expected.observations) << text;
  EXPECT_EQ(spec->actions, expected.actions) << text;
  EXPECT_EQ(spec->reward, expected.reward) << text;
  EXPECT_EQ(spec->discount_factor, expected.discount_factor) << text;
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EnvironmentsB, ServedEnvironment,
                         ::testing::Values("kimura-robot", "continuous-labyrinth", "triple-inverted-pendulum"), TestName);

// The labyrinth is the one of the three dotRL could serve: ours says the same as its task spec.
TEST(ServedEnvironmentTaskSpec, ContinuousLabyrinthMatchesDotRLsTaskSpec) {
  RLBRIDGE_SKIP_WITHOUT_SHARED(rlbridge::testing::SharedPath("golden"));
  std::ifstream file(std::filesystem::path(RLBRIDGE_SHARED_DIR) / "golden" / "taskspec_strings.txt");
  ASSERT_TRUE(file) << "golden/taskspec_strings.txt missing";
  std::string line;
  while (std::getline(file, line) && !line.starts_with("ContinuousLabyrinth: ")) {
  }
  ASSERT_TRUE(file) << "no ContinuousLabyrinth line in golden/taskspec_strings.txt";
  std::string dotrl_text = line.substr(line.find(' ') + 1);
  dotrl_text = dotrl_text.substr(0, dotrl_text.find("|END"));
  const auto dotrl = taskspec::Parse(dotrl_text);
  ASSERT_TRUE(std::holds_alternative<taskspec::TaskSpec>(dotrl)) << dotrl_text;
  const auto ours = proxies::TaskSpecFromDescription(
      Registry::Instance().MakeEnvironment<double, int>("continuous-labyrinth")->Description());
  const auto& theirs = std::get<taskspec::TaskSpec>(dotrl);
  ASSERT_EQ(ours.NumDoubleObservations(), theirs.NumDoubleObservations());
  for (std::size_t i = 0; i < ours.NumDoubleObservations(); ++i)
    EXPECT_EQ(ours.DoubleObservation(i), theirs.DoubleObservation(i)) << "dimension " << i;
  EXPECT_EQ(ours.IntAction(0), theirs.IntAction(0));
  EXPECT_EQ(ours.reward, theirs.reward);
  EXPECT_EQ(ours.discount_factor, theirs.discount_factor);
}

}  // namespace
}  // namespace rlbridge
