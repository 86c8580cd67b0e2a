#include "tests/net/support/scripted_peer.h"

#include "codec/wire/byte_order.h"
#include "codec/wire/encoder.h"
#include "codec/wire/messages.h"
#include "codec/wire/parse.h"

namespace rlbridge::testing {

namespace {

// How long a peer waits for the core's next request: longer than any pause a test makes while
// this peer's session is idle (a paused healthy session waits for a whole fault scenario).
constexpr auto kIdleDeadline = std::chrono::milliseconds(3 * kEventDeadline);

std::string EndName(PeerOutcome::End end) {
  switch (end) {
    case PeerOutcome::End::kTermThenClose: return "kRLTerm then close";
    case PeerOutcome::End::kClosedWithoutTerm: return "closed without kRLTerm";
    case PeerOutcome::End::kTermButStillOpen: return "kRLTerm but not closed";
    case PeerOutcome::End::kStillOpen: return "still open, no kRLTerm";
    case PeerOutcome::End::kBadFrame: return "undecodable frame";
    case PeerOutcome::End::kClosedByUs: return "closed by the peer itself";
  }
  return "?";
}

bool IsStepRequest(wire::Role role, std::int32_t code) {
  return code == wire::ToInt(role == wire::Role::kAgent ? wire::Code::kAgentStep : wire::Code::kEnvStep);
}

}  // namespace

std::string Describe(const PeerOutcome& outcome) {
  return EndName(outcome.end) + " after " + std::to_string(outcome.step_requests) + " step requests" +
         (outcome.misbehaved ? " (misbehaved)" : "") + (outcome.detail.empty() ? "" : ": " + outcome.detail);
}

ScriptedPeer::ScriptedPeer(std::uint16_t port, PeerScript script) : script_(std::move(script)), connection_(port) {
  wire::Encoder encoder;
  const std::string payload = script_.session.empty() ? "" : "session=" + script_.session;
  connection_.Send(encoder.Encode(wire::Connect{wire::ToInt(wire::ConnectionCode(script_.role)), payload}));
  thread_ = std::thread([this] { Serve(); });
}

ScriptedPeer::~ScriptedPeer() {
  if (thread_.joinable()) thread_.join();
}

PeerOutcome ScriptedPeer::Finish() {
  if (thread_.joinable()) thread_.join();
  return outcome_;
}

void ScriptedPeer::Serve() {
  for (;;) {
    ReadResult next = connection_.ReadFrame(kIdleDeadline);
    if (next.kind != ReadResult::Kind::kFrame) {
      outcome_.end = next.kind == ReadResult::Kind::kDeadline ? PeerOutcome::End::kStillOpen
                                                               : PeerOutcome::End::kClosedWithoutTerm;
      outcome_.detail = next.Describe();
      return;
    }
    const std::int32_t code = next.code();
    if (code == wire::ToInt(wire::Code::kRLTerm)) {
      connection_.Send(Frame(code));  // as the C codec answers; the core may have closed already
      ReadResult after = connection_.ReadFrame(kEventDeadline);
      const bool closed = after.kind == ReadResult::Kind::kEof || after.kind == ReadResult::Kind::kReset;
      outcome_.end = closed ? PeerOutcome::End::kTermThenClose : PeerOutcome::End::kTermButStillOpen;
      outcome_.detail = "after kRLTerm: " + after.Describe();
      return;
    }
    if (IsStepRequest(script_.role, code)) ++outcome_.step_requests;
    if (script_.misbehaviour != Misbehaviour::kNone && IsStepRequest(script_.role, code) &&
        outcome_.step_requests == script_.misbehave_at_step) {
      outcome_.misbehaved = true;
      Misbehave(code);
      return;
    }
    Bytes reply = Reply(next.frame);
    if (reply.empty()) {
      outcome_.end = PeerOutcome::End::kBadFrame;
      outcome_.detail = "cannot answer " + next.Describe();
      return;
    }
    if (!connection_.Send(reply)) {
      outcome_.end = PeerOutcome::End::kClosedWithoutTerm;
      outcome_.detail = "send failed: " + connection_.last_error();
      return;
    }
  }
}

Bytes ScriptedPeer::Reply(const Bytes& request) {
  wire::Encoder encoder;
  wire::Frame frame{.code = static_cast<std::int32_t>(wire::detail::LoadBe32(request.data())),
                    .payload = std::span<const std::uint8_t>(request).subspan(8),
                    .offset = 0};
  std::span<const std::uint8_t> reply;
  if (script_.role == wire::Role::kEnvironment) {
    wire::EnvRequest message;
    if (wire::Parse(frame, wire::Limits{}, message)) return {};
    if (std::holds_alternative<wire::EnvInit>(message)) {
      reply = encoder.EncodeString(wire::Code::kEnvInit, "VERSION RL-Glue-3.0 PROBLEMTYPE episodic");
    } else if (std::holds_alternative<wire::EnvStart>(message)) {
      t_ = 0;
      const std::int32_t observation[] = {0};
      reply = encoder.EncodeAbstractType(wire::Code::kEnvStart, {observation, {}, {}});
    } else if (const auto* step = std::get_if<wire::EnvStep>(&message)) {
      ++t_;
      const std::int32_t observation[] = {t_};
      const bool terminal = script_.episode_length > 0 && t_ >= script_.episode_length;
      const double reward = step->action.ints.empty() ? 0.0 : step->action.ints[0];
      reply = encoder.EncodeStepResult(wire::Code::kEnvStep, terminal ? 1 : 0, reward, {observation, {}, {}});
    } else if (std::holds_alternative<wire::EnvCleanup>(message)) {
      reply = encoder.EncodeEmpty(wire::Code::kEnvCleanup);
    } else if (const auto* text = std::get_if<wire::EnvMessage>(&message)) {
      reply = encoder.EncodeString(wire::Code::kEnvMessage, "env: " + text->text);
    }
  } else {
    wire::AgentRequest message;
    if (wire::Parse(frame, wire::Limits{}, message)) return {};
    if (std::holds_alternative<wire::AgentInit>(message)) {
      reply = encoder.EncodeEmpty(wire::Code::kAgentInit);
    } else if (std::holds_alternative<wire::AgentStart>(message) || std::holds_alternative<wire::AgentStep>(message)) {
      last_action_ = (last_action_ + 1) % 3;
      const std::int32_t action[] = {last_action_};
      reply = encoder.EncodeAbstractType(static_cast<wire::Code>(frame.code), {action, {}, {}});
    } else if (std::holds_alternative<wire::AgentEnd>(message)) {
      reply = encoder.EncodeEmpty(wire::Code::kAgentEnd);
    } else if (std::holds_alternative<wire::AgentCleanup>(message)) {
      reply = encoder.EncodeEmpty(wire::Code::kAgentCleanup);
    } else if (const auto* text = std::get_if<wire::AgentMessage>(&message)) {
      reply = encoder.EncodeString(wire::Code::kAgentMessage, "agent: " + text->text);
    }
  }
  return Bytes(reply.begin(), reply.end());
}

void ScriptedPeer::Misbehave(std::int32_t request_code) {
  switch (script_.misbehaviour) {
    case Misbehaviour::kNone: return;
    case Misbehaviour::kReplyWithUnknownCode: {
      const std::uint8_t payload[] = {1, 2, 3, 4, 5};
      connection_.Send(Frame(99, payload));
      break;
    }
    case Misbehaviour::kReplyWithCountOverLimit: {
      // The bytes of err-env-count-over-1e6: terminal 0, reward 0, numInts 1000001, then nothing.
      const std::uint8_t payload[] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x0f, 0x42, 0x41, 0, 0, 0, 0, 0, 0, 0, 0};
      connection_.Send(Frame(request_code, payload));
      break;
    }
    case Misbehaviour::kCloseInsteadOfReply:
      connection_.Close();
      outcome_.end = PeerOutcome::End::kClosedByUs;
      return;
    case Misbehaviour::kShutdownWriteInsteadOfReply: connection_.ShutdownWrite(); break;
    case Misbehaviour::kHeaderThenClose:
      connection_.Send(HeaderOnly(request_code, 28));
      connection_.Close();
      outcome_.end = PeerOutcome::End::kClosedByUs;
      return;
    case Misbehaviour::kOversizedLength: connection_.Send(HeaderOnly(request_code, 0xFFFFFFFFu)); break;
    case Misbehaviour::kStall: break;
  }
  ObserveEnding();
}

RawExperiment::RawExperiment(std::uint16_t port, const std::string& session) : connection_(port) {
  wire::Encoder encoder;
  connection_.Send(encoder.Encode(wire::Connect{wire::ToInt(wire::Code::kExperimentConnection),
                                                session.empty() ? "" : "session=" + session}));
}

ReadResult RawExperiment::Call(wire::Code code, std::span<const std::uint8_t> payload) {
  if (!connection_.Send(Frame(wire::ToInt(code), payload))) {
    return {.kind = ReadResult::Kind::kError, .frame = {}, .detail = "send failed: " + connection_.last_error()};
  }
  return connection_.ReadFrame();
}

void ScriptedPeer::ObserveEnding() {
  // After a fault of our own the core owes us nothing but a close; a kRLTerm first is allowed.
  std::vector<Bytes> frames;
  const bool closed = connection_.WaitForClose(&frames, kEventDeadline);
  const bool term_first = !frames.empty() && frames.front().size() == 8 &&
                          wire::detail::LoadBe32(frames.front().data()) == 35u;
  outcome_.end = closed ? (term_first ? PeerOutcome::End::kTermThenClose : PeerOutcome::End::kClosedWithoutTerm)
                        : PeerOutcome::End::kStillOpen;
  outcome_.detail = std::to_string(frames.size()) + " frames before " + (closed ? "the close" : "the deadline");
}

}  // namespace rlbridge::testing
