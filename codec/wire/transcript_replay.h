// Re-decoding a recorded transcript with this codec: each connection and direction is a byte
// stream of its own, fed frame by frame into a FrameDecoder and parsed for the stream it is on,
// so errors carry the same stream offsets a live decoder would report.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "codec/wire/frame_decoder.h"
#include "codec/wire/stream.h"
#include "codec/wire/transcript.h"

namespace rlbridge::wire {

struct ReplayOutcome {
  int conn = 0;
  int msg = 0;  // 0 for an outcome of an event (INCOMPLETE note) or of the end of the stream
  Direction direction = Direction::kClientToCore;
  std::string role;
  std::optional<Stream> stream = {};  // nullopt: no stream could be chosen (unknown role and code)
  std::optional<AnyMessage> message = {};  // set when parsed (and for an unknown connection type)
  std::optional<Error> error = {};
};

// "core->agent", "environment->core", "unknown->core": who sent the frame to whom.
std::string FlowLabel(Direction direction, std::string_view role);

class TranscriptReplayer {
 public:
  explicit TranscriptReplayer(Limits limits = {}) : limits_(limits) {}

  // A frame: what it decodes to. An INCOMPLETE note: the partial frame is fed and that stream
  // finished, giving its kTruncatedStream error. Other events (SYN, FIN, RST): nullopt.
  std::optional<ReplayOutcome> Replay(const TranscriptRecord& record);

  // Finishes every stream not finished yet; returns the ones that ended inside a frame.
  std::vector<ReplayOutcome> Finish();

 private:
  using StreamKey = std::pair<int, Direction>;
  struct Flow {
    FrameDecoder frames;
    std::string role;
    bool finished = false;
  };
  Flow& FlowOf(const TranscriptRecord& record);

  Limits limits_;
  std::map<StreamKey, Flow> flows_;
  StreamClassifier classifier_;
};

}  // namespace rlbridge::wire
