#include "codec/client/environment_client.h"

#include <type_traits>
#include <variant>

#include <spdlog/spdlog.h>

#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"

namespace rlbridge::client {

Transport ConnectEnvironment(const ConnectionOptions& options) {
  return Transport::Connect(options, wire::Role::kEnvironment);
}

void RunEnvironment(Transport& connection, EnvironmentHandler& handler, const wire::Limits& limits) {
  wire::Decoder<wire::EnvRequest> requests{limits};
  wire::Encoder encoder;
  for (;;) {
    const wire::EnvRequest& request = connection.Receive(requests, "the next environment request");
    if (std::holds_alternative<wire::Term>(request)) {
      AnswerTerm(connection, encoder);
      spdlog::debug("{}: kRLTerm received and answered; environment done", connection.description());
      return;
    }
    connection.Send(std::visit(
        [&](const auto& message) -> std::span<const std::uint8_t> {
          using M = std::decay_t<decltype(message)>;
          if constexpr (std::is_same_v<M, wire::EnvInit>) {
            return encoder.EncodeString(wire::Code::kEnvInit, handler.EnvInit());
          } else if constexpr (std::is_same_v<M, wire::EnvStart>) {
            return encoder.EncodeAbstractType(wire::Code::kEnvStart, handler.EnvStart());
          } else if constexpr (std::is_same_v<M, wire::EnvStep>) {
            const EnvStepOutcome outcome = handler.EnvStep(message.action);
            return encoder.EncodeStepResult(wire::Code::kEnvStep, outcome.terminal, outcome.reward, outcome.observation);
          } else if constexpr (std::is_same_v<M, wire::EnvCleanup>) {
            handler.EnvCleanup();
            return encoder.EncodeEmpty(wire::Code::kEnvCleanup);
          } else if constexpr (std::is_same_v<M, wire::EnvMessage>) {
            return encoder.EncodeString(wire::Code::kEnvMessage, handler.EnvMessage(message.text));
          } else {
            static_assert(std::is_same_v<M, wire::Term>, "kRLTerm is answered before the visit");
            return {};
          }
        },
        request));
  }
}

void RunEnvironment(EnvironmentHandler& handler, const ConnectionOptions& options) {
  Transport connection = ConnectEnvironment(options);
  RunEnvironment(connection, handler, options.limits);
}

}  // namespace rlbridge::client
