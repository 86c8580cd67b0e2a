// The rlglue proxies' listener as a port scanner or a stranger meets it: connections that close at
// once, send bytes that are no handshake, or come from a source the allow-list does not admit are
// skipped, and the real remote that comes after them runs the experiment.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/experiment.h"
#include "proxies/rlglue_agent.h"
#include "proxies/rlglue_environment.h"
#include "tests/proxies/proxy_test_components.h"
#include "tests/proxies/remote_scripts.h"
#include "tests/proxies/scripted_remote.h"

namespace rlbridge::proxies {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using ::testing::HasSubstr;
using testing::Corridor;
using testing::EnvironmentScriptOptions;
using testing::ScriptedAgent;
using testing::ScriptedEnvironment;
using testing::ServeAsAgent;
using testing::ServeAsEnvironment;

// A client socket connected to the proxy from `source` (a loopback address of this machine).
class RawClient {
 public:
  RawClient(std::uint16_t port, const std::string& source = "127.0.0.1") : socket_(io_) {
    socket_.open(tcp::v4());
    socket_.bind(tcp::endpoint(asio::ip::make_address(source), 0));
    socket_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  }
  void Write(const std::string& bytes) { asio::write(socket_, asio::buffer(bytes)); }
  void WriteAgentHandshake() {
    const std::array<unsigned char, 8> frame{0, 0, 0, 2, 0, 0, 0, 0};  // kAgentConnection, no payload
    asio::write(socket_, asio::buffer(frame));
  }
  // True when the proxy closed this connection without sending a byte.
  bool ClosedByTheProxy() {
    std::array<char, 1> byte{};
    boost::system::error_code error;
    const std::size_t received = socket_.read_some(asio::buffer(byte), error);
    return received == 0 && (error == asio::error::eof || error == asio::error::connection_reset);
  }
  void Close() { socket_.close(); }

 private:
  asio::io_context io_;
  tcp::socket socket_;
};

std::string IntCorridorTaskSpec() {
  return "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (0 3) ACTIONS INTS (0 1) "
         "REWARDS (-1 -1) EXTRA scripted corridor";
}

wire::AbstractType IntPosition(int position) {
  wire::AbstractType observation;
  observation.ints = {position};
  return observation;
}

template <class Proxy>
std::unique_ptr<Proxy> ListeningProxy(std::uint16_t& port, const std::string& allow = "") {
  auto proxy = std::make_unique<Proxy>();
  proxy->Parameters().Find("port")->SetText("0");
  proxy->Parameters().Find("accept_timeout")->SetText("30");
  // A test that let a wrong peer in fails on this instead of hanging.
  proxy->Parameters().Find("reply_timeout")->SetText("10");
  if (!allow.empty()) proxy->Parameters().Find("allow")->SetText(allow);
  port = proxy->Listen();
  return proxy;
}

std::unique_ptr<Experiment<int, int>> AgentExperiment(std::unique_ptr<RLGlueAgentII> proxy) {
  return std::make_unique<Experiment<int, int>>(std::move(proxy), std::make_unique<Corridor<int, int>>(3),
                                                ExperimentConfig{.seed = 7, .parameters = {{"experiment.episodes", "2"}}});
}

TEST(RLGlueListenerTest, AgentProxySkipsAProbeThatClosesAndOneThatSendsGarbageThenRunsTheRealAgent) {
  std::uint16_t port = 0;
  auto experiment = AgentExperiment(ListeningProxy<RLGlueAgentII>(port));
  // Queued before the run accepts, so the proxy meets them first.
  RawClient(port).Close();
  RawClient garbage(port);
  garbage.Write("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  std::vector<std::string> lines;
  std::string task_spec;
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) { ServeAsAgent<int>(r, lines, task_spec); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  EXPECT_TRUE(garbage.ClosedByTheProxy());
  EXPECT_THAT(lines, ::testing::Contains("cleanup"));
}

TEST(RLGlueListenerTest, EnvironmentProxySkipsASilentConnectionAndRunsTheRealEnvironment) {
  std::uint16_t port = 0;
  auto proxy = ListeningProxy<RLGlueEnvironmentII>(port);
  Experiment<int, int> experiment(std::make_unique<testing::RightWalker<int, int>>(), std::move(proxy),
                                  ExperimentConfig{.seed = 7, .parameters = {{"experiment.episodes", "1"}}});
  RawClient silent(port);  // connects and says nothing, for the whole run
  RawClient(port).Close();
  std::vector<std::string> lines;
  const EnvironmentScriptOptions script{.task_spec = IntCorridorTaskSpec(), .length = 3, .observe = &IntPosition};
  ScriptedEnvironment remote(port, wire::Role::kEnvironment,
                             [&](ScriptedEnvironment& r) { ServeAsEnvironment(r, lines, script); });

  const RunResult result = experiment.Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  EXPECT_TRUE(silent.ClosedByTheProxy());
}

TEST(RLGlueListenerTest, ASourceOutsideTheAllowListIsRefusedAndNeverBecomesThePeer) {
  std::uint16_t port = 0;
  auto experiment = AgentExperiment(ListeningProxy<RLGlueAgentII>(port, "127.0.0.1/32"));
  RawClient stranger(port, "127.0.0.2");
  stranger.WriteAgentHandshake();  // a valid agent, from the wrong source
  std::vector<std::string> lines;
  std::string task_spec;
  ScriptedAgent remote(port, wire::Role::kAgent, [&](ScriptedAgent& r) { ServeAsAgent<int>(r, lines, task_spec); });

  const RunResult result = experiment->Run();
  remote.Join();

  ASSERT_EQ(result.outcome, RunResult::Outcome::kCompleted) << result.error;
  EXPECT_EQ(remote.failure(), "");
  EXPECT_TRUE(stranger.ClosedByTheProxy()) << "refused without a byte of the session";
}

TEST(RLGlueListenerTest, ListeningBeyondLoopbackWithoutAllowIsRefusedSayingHowToAllow) {
  RLGlueAgentII proxy;
  proxy.Parameters().Find("host")->SetText("0.0.0.0");
  proxy.Parameters().Find("port")->SetText("0");
  try {
    proxy.Listen();
    FAIL() << "listened on 0.0.0.0 without an allow-list";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("--allow 0.0.0.0/0"));
    EXPECT_THAT(error.what(), HasSubstr("--agent.allow"));
  }
}

TEST(RLGlueListenerTest, AnAllowListAdmitsListeningBeyondLoopback) {
  RLGlueAgentII proxy;
  proxy.Parameters().Find("host")->SetText("0.0.0.0");
  proxy.Parameters().Find("port")->SetText("0");
  proxy.Parameters().Find("allow")->SetText("127.0.0.0/8, 10.0.0.0/8");  // spaces after commas are fine
  EXPECT_NE(proxy.Listen(), 0);
}

}  // namespace
}  // namespace rlbridge::proxies
