// The served agent and environment behind codec/client's real socket loops, scripted by a tiny
// in-test acceptor that plays the core: handshake, requests, replies and kRLTerm as bytes.
#include <gtest/gtest.h>

#include <boost/asio.hpp>

#include <future>
#include <string>
#include <thread>
#include <variant>

#include "codec/client/agent_client.h"
#include "codec/client/environment_client.h"
#include "codec/taskspec/taskspec.h"
#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"
#include "proxies/description_taskspec.h"
#include "proxies/serve_agent.h"
#include "proxies/serve_environment.h"

namespace rlbridge::proxies {
namespace {

using boost::asio::ip::tcp;

constexpr const char* kChainSpec =
    "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (0 9) ACTIONS INTS (0 1) "
    "REWARDS (-1 0) EXTRA";

// One accepted client connection, read and written as the core would.
class ScriptedCore {
 public:
  ScriptedCore() : acceptor_(io_, tcp::endpoint(boost::asio::ip::address_v4::loopback(), 0)) {}
  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }

  wire::Connect AcceptAndReadHandshake() {
    socket_ = acceptor_.accept();
    wire::Decoder<wire::Connect> handshake;
    return Read(handshake);
  }

  template <class Request, class Reply>
  Reply Exchange(const Request& request) {
    const std::span<const std::uint8_t> frame = encoder_.Encode(request);
    boost::asio::write(socket_, boost::asio::buffer(frame.data(), frame.size()));
    auto& decoder = DecoderFor<Reply>();
    const auto& reply = Read(decoder);
    return reply;
  }

 private:
  template <class Reply>
  wire::Decoder<Reply>& DecoderFor() {
    if constexpr (std::is_same_v<Reply, wire::AgentReply>) {
      return agent_replies_;
    } else {
      return env_replies_;
    }
  }

  template <class Message>
  const Message& Read(wire::Decoder<Message>& decoder) {
    for (;;) {
      if (const Message* message = decoder.Next()) return *message;
      if (decoder.failed()) throw std::runtime_error("undecodable bytes from the served component");
      const std::span<std::uint8_t> space = decoder.Prepare(4096);
      boost::system::error_code error;
      const std::size_t received = socket_.read_some(boost::asio::buffer(space.data(), space.size()), error);
      if (error) throw std::runtime_error("served component closed the connection: " + error.message());
      decoder.Commit(received);
    }
  }

  boost::asio::io_context io_;
  tcp::acceptor acceptor_;
  tcp::socket socket_{io_};
  wire::Encoder encoder_;
  wire::Decoder<wire::AgentReply> agent_replies_;
  wire::Decoder<wire::EnvReply> env_replies_;
};

client::ConnectionOptions Options(std::uint16_t port, std::string session) {
  client::ConnectionOptions options;
  options.port = port;
  options.session = std::move(session);
  return options;
}

TEST(ServeOverSocket, AgentAnswersAWholeSessionAndEndsOnTerm) {
  ScriptedCore core;
  AgentServer agent({.name = "q-learning", .parameters = {{"epsilon", "0"}}});
  auto served = std::async(std::launch::async, [&] { client::RunAgent(agent, Options(core.port(), "s1")); });

  const wire::Connect handshake = core.AcceptAndReadHandshake();
  EXPECT_EQ(handshake.connection_type, 2);
  EXPECT_EQ(handshake.payload, "session=s1");

  using Reply = wire::AgentReply;
  const auto hello = core.Exchange<wire::AgentRequest, Reply>(wire::AgentMessage{.text = "rlbridge/1 hello"});
  EXPECT_EQ(std::get<wire::AgentMessageReply>(hello).text, "rlbridge/1 ok freeze-learning unfreeze-learning seed");
  EXPECT_TRUE(std::holds_alternative<wire::AgentInitDone>(
      core.Exchange<wire::AgentRequest, Reply>(wire::AgentInit{.task_spec = kChainSpec})));
  // Greedy with Q = 0 everywhere: action 0 (ties go to the lowest).
  const auto start = core.Exchange<wire::AgentRequest, Reply>(wire::AgentStart{.observation = {{4}, {}, {}}});
  EXPECT_EQ(std::get<wire::AgentStartAction>(start).action, (wire::AbstractType{{0}, {}, {}}));
  const auto step =
      core.Exchange<wire::AgentRequest, Reply>(wire::AgentStep{.reward = -1, .observation = {{5}, {}, {}}});
  EXPECT_EQ(std::get<wire::AgentStepAction>(step).action, (wire::AbstractType{{0}, {}, {}}));
  EXPECT_TRUE(std::holds_alternative<wire::AgentEndDone>(
      core.Exchange<wire::AgentRequest, Reply>(wire::AgentEnd{.reward = 0})));
  EXPECT_TRUE(std::holds_alternative<wire::AgentCleanupDone>(
      core.Exchange<wire::AgentRequest, Reply>(wire::AgentCleanup{})));
  EXPECT_TRUE(std::holds_alternative<wire::TermDone>(core.Exchange<wire::AgentRequest, Reply>(wire::Term{})));
  EXPECT_NO_THROW(served.get());
}

TEST(ServeOverSocket, AgentRefusingTheTaskSpecClosesTheConnectionWithTheReason) {
  ScriptedCore core;
  AgentServer agent({.name = "q-learning"});
  auto served = std::async(std::launch::async, [&] { client::RunAgent(agent, Options(core.port(), "")); });
  core.AcceptAndReadHandshake();
  EXPECT_THROW((core.Exchange<wire::AgentRequest, wire::AgentReply>(wire::AgentInit{
                   .task_spec = "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS DOUBLES (0 1) "
                                "ACTIONS INTS (0 1) REWARDS (0 1) EXTRA"})),
               std::runtime_error);
  try {
    served.get();
    FAIL() << "the served agent accepted a (double, int) task spec";
  } catch (const TaskSpecMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("needs (int state, int action)"), std::string::npos) << error.what();
  }
}

TEST(ServeOverSocket, EnvironmentAnswersAWholeSessionAndEndsOnTerm) {
  ScriptedCore core;
  auto grid = MakeServedEnvironment({.name = "grid", .parameters = {{"grid_type", "cichosz-phd"}}});
  auto served = std::async(std::launch::async, [&] { client::RunEnvironment(*grid, Options(core.port(), "")); });

  const wire::Connect handshake = core.AcceptAndReadHandshake();
  EXPECT_EQ(handshake.connection_type, 3);
  EXPECT_EQ(handshake.payload, "");

  using Reply = wire::EnvReply;
  const auto init = core.Exchange<wire::EnvRequest, Reply>(wire::EnvInit{});
  EXPECT_TRUE(std::holds_alternative<taskspec::TaskSpec>(
      taskspec::Parse(std::get<wire::EnvInitTaskSpec>(init).task_spec)));
  const auto start = core.Exchange<wire::EnvRequest, Reply>(wire::EnvStart{});
  EXPECT_EQ(std::get<wire::EnvStartObservation>(start).observation.ints.size(), 1u);
  const auto step = core.Exchange<wire::EnvRequest, Reply>(wire::EnvStep{.action = {{0}, {}, {}}});
  EXPECT_EQ(std::get<wire::EnvStepResult>(step).terminal, 0);
  EXPECT_EQ(std::get<wire::EnvStepResult>(step).reward, -1);
  EXPECT_TRUE(std::holds_alternative<wire::EnvCleanupDone>(core.Exchange<wire::EnvRequest, Reply>(wire::EnvCleanup{})));
  EXPECT_TRUE(std::holds_alternative<wire::TermDone>(core.Exchange<wire::EnvRequest, Reply>(wire::Term{})));
  EXPECT_NO_THROW(served.get());
}

}  // namespace
}  // namespace rlbridge::proxies
