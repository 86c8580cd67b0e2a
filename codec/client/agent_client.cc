#include "codec/client/agent_client.h"

#include <type_traits>
#include <variant>

#include <spdlog/spdlog.h>

#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"

namespace rlbridge::client {

Transport ConnectAgent(const ConnectionOptions& options) { return Transport::Connect(options, wire::Role::kAgent); }

void RunAgent(Transport& connection, AgentHandler& handler, const wire::Limits& limits) {
  wire::Decoder<wire::AgentRequest> requests{limits};
  wire::Encoder encoder;
  for (;;) {
    const wire::AgentRequest& request = connection.Receive(requests, "the next agent request");
    if (std::holds_alternative<wire::Term>(request)) {
      AnswerTerm(connection, encoder);
      spdlog::debug("{}: kRLTerm received and answered; agent done", connection.description());
      return;
    }
    connection.Send(std::visit(
        [&](const auto& message) -> std::span<const std::uint8_t> {
          using M = std::decay_t<decltype(message)>;
          if constexpr (std::is_same_v<M, wire::AgentInit>) {
            handler.AgentInit(message.task_spec);
            return encoder.EncodeEmpty(wire::Code::kAgentInit);
          } else if constexpr (std::is_same_v<M, wire::AgentStart>) {
            return encoder.EncodeAbstractType(wire::Code::kAgentStart, handler.AgentStart(message.observation));
          } else if constexpr (std::is_same_v<M, wire::AgentStep>) {
            return encoder.EncodeAbstractType(wire::Code::kAgentStep,
                                              handler.AgentStep(message.reward, message.observation));
          } else if constexpr (std::is_same_v<M, wire::AgentEnd>) {
            handler.AgentEnd(message.reward);
            return encoder.EncodeEmpty(wire::Code::kAgentEnd);
          } else if constexpr (std::is_same_v<M, wire::AgentCleanup>) {
            handler.AgentCleanup();
            return encoder.EncodeEmpty(wire::Code::kAgentCleanup);
          } else if constexpr (std::is_same_v<M, wire::AgentMessage>) {
            return encoder.EncodeString(wire::Code::kAgentMessage, handler.AgentMessage(message.text));
          } else {
            static_assert(std::is_same_v<M, wire::Term>, "kRLTerm is answered before the visit");
            return {};
          }
        },
        request));
  }
}

void RunAgent(AgentHandler& handler, const ConnectionOptions& options) {
  Transport connection = ConnectAgent(options);
  RunAgent(connection, handler, options.limits);
}

}  // namespace rlbridge::client
