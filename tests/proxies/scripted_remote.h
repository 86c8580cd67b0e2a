// A remote RL-Glue agent or environment played by a test: on its own thread it connects to a
// proxy's port, sends a handshake, then follows a script that reads requests and writes replies as
// bytes made by the wire codec. Every request is logged (one line of wire::Format-like text), and a
// script step that sees something else than it expects records a failure instead of crashing.
//
//   ScriptedRemote<wire::AgentRequest> remote(port, wire::Role::kAgent, [](auto& r) {
//     r.template Expect<wire::AgentMessage>();
//     r.Reply(r.encoder().EncodeString(wire::Code::kAgentMessage, ""));
//     ...
//   });
//   ... run the experiment ...
//   remote.Join();
//   EXPECT_EQ(remote.failure(), "");
#pragma once

#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>
#include <vector>

#include "codec/client/transport.h"
#include "codec/wire/codes.h"
#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"

namespace rlbridge::proxies::testing {

template <class Request>
class ScriptedRemote {
 public:
  using Script = std::function<void(ScriptedRemote&)>;

  // `announce`: the role in the handshake (a test of a wrong role announces another one).
  ScriptedRemote(std::uint16_t port, wire::Role announce, Script script)
      : thread_([this, port, announce, script = std::move(script)] {
          try {
            client::ConnectionOptions options;
            options.port = port;
            // Bounds on a broken test only: a correct run never comes near them.
            options.max_connect_wait = std::chrono::seconds(20);
            options.reply_timeout = std::chrono::seconds(20);
            connection_ = client::Transport::Connect(options, announce);
            script(*this);
          } catch (const std::exception& error) {
            failure_ = error.what();
          }
          connection_.Close();
        }) {}
  ~ScriptedRemote() { Join(); }
  ScriptedRemote(const ScriptedRemote&) = delete;
  ScriptedRemote& operator=(const ScriptedRemote&) = delete;

  void Join() {
    if (thread_.joinable()) thread_.join();
  }
  // After Join: "" when the script ran to its end.
  const std::string& failure() const { return failure_; }
  // After Join: the code of every request received, in order.
  const std::vector<wire::Code>& received() const { return received_; }

  // ---- For the script.
  const Request& Next() {
    const Request& request = connection_.Receive(requests_, "the next request from the proxy");
    received_.push_back(std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kCode; }, request));
    return request;
  }
  template <class M>
  const M& Expect() {
    const Request& request = Next();
    if (const M* message = std::get_if<M>(&request)) return *message;
    throw std::runtime_error("script expected " + wire::DescribeCode(wire::ToInt(M::kCode)) + " but got " +
                             wire::DescribeCode(wire::ToInt(received_.back())));
  }
  void Reply(std::span<const std::uint8_t> frame) { connection_.Send(frame); }
  wire::Encoder& encoder() { return encoder_; }
  // Ends the connection abruptly, as a crashed remote would.
  void Disconnect() { connection_.Close(); }

 private:
  client::Transport connection_;
  wire::Decoder<Request> requests_;
  wire::Encoder encoder_;
  std::vector<wire::Code> received_;
  std::string failure_;
  std::thread thread_;  // last: starts after every other member exists
};

using ScriptedAgent = ScriptedRemote<wire::AgentRequest>;
using ScriptedEnvironment = ScriptedRemote<wire::EnvRequest>;

}  // namespace rlbridge::proxies::testing
