// One blocking TCP connection to an RL-Glue core: connect with bounded exponential backoff,
// TCP_NODELAY, the role handshake, one write per encoded frame, and reads that feed a
// wire::Decoder until it yields a message (optionally under a per-frame deadline).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "codec/client/connection_options.h"
#include "codec/client/errors.h"
#include "codec/wire/codes.h"
#include "codec/wire/encoder.h"
#include "codec/wire/parse.h"

namespace rlbridge::client {

class Transport {
 public:
  Transport();
  ~Transport();
  Transport(Transport&&) noexcept;
  Transport& operator=(Transport&&) noexcept;

  // Connects as `role` (retrying while the core is not up yet, see ConnectionOptions) and sends
  // the handshake frame. Throws ClientError{kConnectFailed} once the bounded wait is over.
  static Transport Connect(const ConnectionOptions& options, wire::Role role);

  // Writes one whole frame (as returned by wire::Encoder) with a single send where the kernel
  // takes it all, which it does for any frame below the socket buffer size.
  void Send(std::span<const std::uint8_t> frame);

  // The next message of the decoder's stream. `awaiting` names what we wait for, for errors
  // and logs ("reply to kRLStep"). Throws ClientError on EOF, deadline, socket or decode error.
  template <class Message>
  const Message& Receive(wire::Decoder<Message>& decoder, std::string_view awaiting);

  void Close();
  bool is_open() const;
  // "experiment 127.0.0.1:4096 (session 'a')": who we are, in every error message.
  const std::string& description() const { return description_; }

 private:
  struct Socket;

  // Reads what has arrived (waiting up to reply_timeout_, or until stop_requested_ says stop when a
  // signal interrupts the wait) into `into`; 0 means EOF.
  std::size_t ReadSome(std::span<std::uint8_t> into, std::string_view awaiting);
  [[noreturn]] void ThrowDecodeError(const wire::Error& error, std::string_view awaiting) const;
  [[noreturn]] void ThrowPeerClosed(std::string_view awaiting, const wire::Error* truncated) const;

  // Enough for a typical frame per read; large frames take a few reads (no per-frame growth once
  // the decoder's buffer has reached the largest frame seen).
  static constexpr std::size_t kReadChunk = 256 * 1024;

  std::unique_ptr<Socket> socket_;
  std::optional<std::chrono::milliseconds> reply_timeout_;
  std::function<bool()> stop_requested_;
  std::string description_;
};

// Answers kRLTerm with `35, 0` as the C codec does, then closes. The core usually closes right
// after sending kRLTerm, so a send that meets a closed or reset socket is expected, not an error.
void AnswerTerm(Transport& connection, wire::Encoder& encoder);

template <class Message>
const Message& Transport::Receive(wire::Decoder<Message>& decoder, std::string_view awaiting) {
  for (;;) {
    if (const Message* message = decoder.Next()) return *message;
    if (decoder.failed()) ThrowDecodeError(decoder.error(), awaiting);
    std::span<std::uint8_t> space = decoder.Prepare(kReadChunk);
    const std::size_t received = ReadSome(space, awaiting);
    decoder.Commit(received);
    if (received == 0) {
      decoder.FinishStream();
      if (const Message* message = decoder.Next()) return *message;
      ThrowPeerClosed(awaiting, decoder.failed() ? &decoder.error() : nullptr);
    }
  }
}

}  // namespace rlbridge::client
