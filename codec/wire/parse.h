// Pure functions from one frame to one typed message of a given stream, and the typed decoder
// that combines them with FrameDecoder. Parsing into an existing message reuses its vectors, so
// a warm decoder that keeps receiving the same kind of message does not allocate.
#pragma once

#include <optional>

#include "codec/wire/error.h"
#include "codec/wire/frame_decoder.h"
#include "codec/wire/limits.h"
#include "codec/wire/messages.h"

namespace rlbridge::wire {

// Each returns std::nullopt on success. Errors carry the frame's stream offset + field offset.
std::optional<Error> Parse(const Frame& frame, const Limits& limits, Connect& out);
std::optional<Error> Parse(const Frame& frame, const Limits& limits, AgentRequest& out);
std::optional<Error> Parse(const Frame& frame, const Limits& limits, AgentReply& out);
std::optional<Error> Parse(const Frame& frame, const Limits& limits, EnvRequest& out);
std::optional<Error> Parse(const Frame& frame, const Limits& limits, EnvReply& out);
std::optional<Error> Parse(const Frame& frame, const Limits& limits, ExperimentRequest& out);
std::optional<Error> Parse(const Frame& frame, const Limits& limits, ExperimentReply& out);

// Frames in, messages of one stream out:
//   Decoder<AgentRequest> dec;
//   dec.Feed(bytes);
//   while (const AgentRequest* msg = dec.Next()) std::visit(handler, *msg);
//   if (dec.failed()) log(dec.error().Describe());
template <class Message>
class Decoder {
 public:
  explicit Decoder(Limits limits = {}) : frames_(limits) {}

  void Feed(std::span<const std::uint8_t> bytes) { frames_.Feed(bytes); }
  std::span<std::uint8_t> Prepare(std::size_t n) { return frames_.Prepare(n); }
  void Commit(std::size_t n) { frames_.Commit(n); }
  void FinishStream() { frames_.FinishStream(); }

  // The next message (valid until the next call), or nullptr: more bytes needed, or failed().
  const Message* Next() {
    if (error_) return nullptr;
    auto frame = frames_.Next();
    if (!frame) return nullptr;
    if (auto e = Parse(*frame, frames_.limits(), current_)) {
      error_ = std::move(e);
      return nullptr;
    }
    return &current_;
  }

  bool failed() const { return error_.has_value() || frames_.failed(); }
  const Error& error() const { return error_ ? *error_ : frames_.error(); }
  FrameDecoder& frames() { return frames_; }

 private:
  FrameDecoder frames_;
  Message current_;
  std::optional<Error> error_;
};

}  // namespace rlbridge::wire
