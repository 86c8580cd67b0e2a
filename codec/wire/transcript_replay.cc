#include "codec/wire/transcript_replay.h"

namespace rlbridge::wire {

std::string FlowLabel(Direction direction, std::string_view role) {
  std::string label;
  if (direction == Direction::kClientToCore) {
    label.append(role).append("->core");
  } else {
    label.append("core->").append(role);
  }
  return label;
}

TranscriptReplayer::Flow& TranscriptReplayer::FlowOf(const TranscriptRecord& record) {
  auto [it, inserted] = flows_.try_emplace(StreamKey{record.conn, record.direction}, Flow{FrameDecoder(limits_), {}, false});
  if (inserted) it->second.role = record.role;
  return it->second;
}

std::optional<ReplayOutcome> TranscriptReplayer::Replay(const TranscriptRecord& record) {
  ReplayOutcome outcome{.conn = record.conn, .msg = record.msg, .direction = record.direction, .role = record.role};
  Flow& flow = FlowOf(record);
  if (record.is_event) {
    auto incomplete = ParseIncompleteFrame(record.event);
    if (!incomplete) return std::nullopt;
    flow.frames.Feed(incomplete->Bytes());
    flow.frames.FinishStream();
    flow.finished = true;
    while (flow.frames.Next()) {
    }
    if (flow.frames.failed()) outcome.error = flow.frames.error();
    return outcome;
  }

  outcome.stream = classifier_.Classify(record);
  flow.frames.Feed(record.FrameBytes());
  auto frame = flow.frames.Next();
  if (!frame) {
    // Only a failed stream holds back a whole frame; the failure is what there is to report.
    if (flow.frames.failed()) outcome.error = flow.frames.error();
    return outcome;
  }
  if (!outcome.stream) return outcome;
  AnyMessage message;
  outcome.error = Parse(*outcome.stream, *frame, limits_, message);
  // A failed parse leaves a partly filled message, not worth showing; the one exception is a
  // handshake with an unknown type, which is filled so the type can be shown.
  if (!outcome.error || outcome.error->kind == ErrorKind::kUnknownConnectionType) outcome.message = std::move(message);
  return outcome;
}

std::vector<ReplayOutcome> TranscriptReplayer::Finish() {
  std::vector<ReplayOutcome> truncated;
  for (auto& [key, flow] : flows_) {
    if (flow.finished) continue;
    flow.finished = true;
    flow.frames.FinishStream();
    while (flow.frames.Next()) {
    }
    if (flow.frames.failed()) {
      truncated.push_back(
          ReplayOutcome{.conn = key.first, .direction = key.second, .role = flow.role, .error = flow.frames.error()});
    }
  }
  return truncated;
}

}  // namespace rlbridge::wire
