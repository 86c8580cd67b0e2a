#include "codec/client/experiment.h"

#include <utility>
#include <variant>

namespace rlbridge::client {

namespace {

std::int32_t CodeOf(const wire::ExperimentReply& reply) {
  return std::visit([](const auto& message) { return wire::ToInt(message.kCode); }, reply);
}

}  // namespace

Experiment::Experiment(ConnectionOptions options) : options_(std::move(options)), replies_(options_.limits) {}

void Experiment::Connect() { EnsureConnected(); }

void Experiment::EnsureConnected() {
  if (!connection_.is_open()) connection_ = Transport::Connect(options_, wire::Role::kExperiment);
}

template <class Reply>
const Reply& Experiment::Call(std::span<const std::uint8_t> frame) {
  connection_.Send(frame);
  const std::string_view awaiting = "the reply to the experiment request";
  const wire::ExperimentReply& reply = connection_.Receive(replies_, awaiting);
  if (const Reply* expected = std::get_if<Reply>(&reply)) return *expected;
  throw ClientError(ErrorKind::kUnexpectedReply,
                    connection_.description() + ": sent " + wire::DescribeCode(wire::ToInt(Reply::kCode)) +
                        ", the core answered with " + wire::DescribeCode(CodeOf(reply)) +
                        "; the connection is out of step with the core");
}

std::string Experiment::Init() {
  EnsureConnected();
  return Call<wire::RLInitReply>(encoder_.EncodeEmpty(wire::Code::kRLInit)).task_spec;
}

StartResult Experiment::Start() {
  EnsureConnected();
  const auto& reply = Call<wire::RLStartReply>(encoder_.EncodeEmpty(wire::Code::kRLStart));
  return {reply.observation, reply.action};
}

StepResult Experiment::Step() {
  EnsureConnected();
  const auto& reply = Call<wire::RLStepReply>(encoder_.EncodeEmpty(wire::Code::kRLStep));
  return {reply.terminal, reply.reward, reply.observation, reply.action};
}

void Experiment::Cleanup() {
  EnsureConnected();
  Call<wire::RLCleanupReply>(encoder_.EncodeEmpty(wire::Code::kRLCleanup));
}

double Experiment::Return() {
  EnsureConnected();
  return Call<wire::RLReturnReply>(encoder_.EncodeEmpty(wire::Code::kRLReturn)).total_reward;
}

std::int32_t Experiment::NumSteps() {
  EnsureConnected();
  return Call<wire::RLNumStepsReply>(encoder_.EncodeEmpty(wire::Code::kRLNumSteps)).num_steps;
}

std::int32_t Experiment::NumEpisodes() {
  EnsureConnected();
  return Call<wire::RLNumEpisodesReply>(encoder_.EncodeEmpty(wire::Code::kRLNumEpisodes)).num_episodes;
}

std::int32_t Experiment::Episode(std::uint32_t max_steps) {
  EnsureConnected();
  return Call<wire::RLEpisodeReply>(encoder_.Encode(wire::RLEpisode{.max_steps = max_steps})).terminal;
}

std::string Experiment::AgentMessage(std::string_view text) {
  EnsureConnected();
  return Call<wire::RLAgentMessageReply>(encoder_.EncodeString(wire::Code::kRLAgentMessage, text)).text;
}

std::string Experiment::EnvMessage(std::string_view text) {
  EnsureConnected();
  return Call<wire::RLEnvMessageReply>(encoder_.EncodeString(wire::Code::kRLEnvMessage, text)).text;
}

const wire::AbstractType& Experiment::EnvStart() {
  EnsureConnected();
  return Call<wire::RLEnvStartReply>(encoder_.EncodeEmpty(wire::Code::kRLEnvStart)).observation;
}

EnvStepResult Experiment::EnvStep(wire::AbstractTypeView action) {
  EnsureConnected();
  const auto& reply = Call<wire::RLEnvStepReply>(encoder_.EncodeAbstractType(wire::Code::kRLEnvStep, action));
  return {reply.terminal, reply.reward, reply.observation};
}

const wire::AbstractType& Experiment::AgentStart(wire::AbstractTypeView observation) {
  EnsureConnected();
  return Call<wire::RLAgentStartReply>(encoder_.EncodeAbstractType(wire::Code::kRLAgentStart, observation)).action;
}

const wire::AbstractType& Experiment::AgentStep(double reward, wire::AbstractTypeView observation) {
  EnsureConnected();
  return Call<wire::RLAgentStepReply>(
             encoder_.EncodeRewardAbstractType(wire::Code::kRLAgentStep, reward, observation))
      .action;
}

void Experiment::AgentEnd(double reward) {
  EnsureConnected();
  Call<wire::RLAgentEndReply>(encoder_.Encode(wire::RLAgentEnd{.reward = reward}));
}

void Experiment::Close() { connection_.Close(); }

}  // namespace rlbridge::client
