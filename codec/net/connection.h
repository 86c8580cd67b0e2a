// One accepted TCP connection: an asynchronous read loop into the codec's FrameDecoder, one
// async_write per frame encoded by wire::Encoder into a buffer the connection reuses, and a
// deadline timer. It knows nothing about sessions; it reports to a ConnectionListener.
//
// Requests and replies alternate, so a connection has at most one frame in flight; a frame sent
// while another is still being written (kRLTerm at shutdown) waits in a small queue.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "codec/net/transcript.h"
#include "codec/wire/codes.h"
#include "codec/wire/encoder.h"
#include "codec/wire/frame_decoder.h"

namespace rlbridge::net {

namespace asio = boost::asio;

class Connection;

// Callbacks run on the io_context's thread. A listener that goes away first calls
// SetListener(nullptr); late completions are then dropped.
class ConnectionListener {
 public:
  // New bytes arrived: take complete frames with Connection::NextFrame().
  virtual void OnFramesReady(Connection& connection) = 0;
  // The peer closed its side (end of stream). Frames still buffered can be taken first; a frame
  // cut by the close shows up as NextFrame() == nullopt with decode_failed().
  virtual void OnPeerClosed(Connection& connection) = 0;
  // Reading or writing failed (reset, broken pipe, ...); `what` is the system's message.
  virtual void OnConnectionFailed(Connection& connection, const std::string& what) = 0;
  // The deadline set with ArmDeadline passed.
  virtual void OnDeadline(Connection& connection) = 0;

 protected:
  ~ConnectionListener() = default;
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  using Clock = std::chrono::steady_clock;

  Connection(asio::ip::tcp::socket socket, std::uint64_t serial, const wire::Limits& limits,
             std::chrono::milliseconds close_timeout);

  std::uint64_t serial() const { return serial_; }
  const std::string& peer_address() const { return peer_address_; }
  Clock::time_point accepted_at() const { return accepted_at_; }
  bool open() const { return open_; }
  bool peer_closed() const { return peer_closed_; }

  void SetListener(ConnectionListener* listener) { listener_ = listener; }

  // The role it announced, and what its handshake carried (for a transcript opened later).
  void SetHandshake(wire::Role role, std::int32_t code, std::span<const std::uint8_t> payload, Clock::time_point when);
  std::optional<wire::Role> role() const { return role_; }

  // Starts recording into `transcript` as connection `number`, replaying the accept and the
  // handshake.
  void AttachTranscript(std::shared_ptr<SessionTranscript> transcript, int number);

  void StartReading();
  // Stop asking for bytes (back-pressure while a frame waits); ResumeReading asks again.
  void PauseReading();
  void ResumeReading();

  // The next complete frame (its payload valid until the next NextFrame call), recorded.
  std::optional<wire::Frame> NextFrame();
  bool decode_failed() const { return decoder_.failed(); }
  // Bytes received and not yet taken as frames.
  std::size_t buffered_bytes() const { return decoder_.buffered(); }
  const wire::Error& decode_error() const { return decoder_.error(); }
  const wire::Limits& limits() const { return decoder_.limits(); }

  template <class Message>
  void Send(const Message& message) {
    if (!open_ || closing_) return;
    if (!writing_) {
      Write(encoder_.Encode(message), /*from_queue=*/false);
    } else {
      auto frame = spare_encoder_.Encode(message);
      queue_.emplace_back(frame.begin(), frame.end());
    }
  }

  // Sends kRLTerm (`35, 0`), then closes once everything queued is written.
  void SendTermAndClose();
  // Closes once everything queued is written, within the close timeout.
  void CloseAfterWrites();
  // Closes now; pending operations complete with operation_aborted and are ignored.
  void Close();

  // One deadline at a time (handshake, or reply to the outstanding request); zero = none.
  void ArmDeadline(std::chrono::milliseconds timeout);
  void CancelDeadline();

 private:
  void Read();
  void OnRead(const boost::system::error_code& ec, std::size_t bytes);
  void Write(std::span<const std::uint8_t> frame, bool from_queue);
  void OnWritten(const boost::system::error_code& ec);
  void Record(Direction direction, bool handshake, std::int32_t code, std::span<const std::uint8_t> payload);
  void RecordEvent(Direction direction, std::string_view event);

  asio::ip::tcp::socket socket_;
  asio::steady_timer deadline_;
  asio::steady_timer close_timer_;
  std::uint64_t serial_;
  std::string peer_address_;
  Clock::time_point accepted_at_;
  std::chrono::milliseconds close_timeout_;
  ConnectionListener* listener_ = nullptr;

  wire::FrameDecoder decoder_;
  wire::Encoder encoder_;        // frames written straight from its buffer
  wire::Encoder spare_encoder_;  // frames that must wait: encoded here, copied into queue_
  std::deque<std::vector<std::uint8_t>> queue_;

  std::optional<wire::Role> role_;
  std::int32_t handshake_code_ = 0;
  std::vector<std::uint8_t> handshake_payload_;
  Clock::time_point handshake_at_;
  std::shared_ptr<SessionTranscript> transcript_;
  int transcript_number_ = 0;

  std::uint64_t deadline_generation_ = 0;
  bool open_ = true;
  bool reading_ = false;
  bool paused_ = false;
  bool writing_ = false;
  bool writing_from_queue_ = false;
  bool closing_ = false;  // no new frames; close when the queue is empty
  bool peer_closed_ = false;
};

}  // namespace rlbridge::net
