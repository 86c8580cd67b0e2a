#include "codec/net/connection.h"

#include <boost/asio/write.hpp>

namespace rlbridge::net {
namespace {

// Bytes asked for per read: a few typical frames; a larger frame takes several reads, and the
// decoder grows only as far as Limits::max_frame_bytes allows.
constexpr std::size_t kReadChunkBytes = 16 * 1024;

std::string AddressOf(const asio::ip::tcp::socket& socket) {
  boost::system::error_code ec;
  const auto endpoint = socket.remote_endpoint(ec);
  if (ec) return "(unknown address)";
  return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

std::int32_t CodeOfFrame(std::span<const std::uint8_t> frame) {
  return static_cast<std::int32_t>((std::uint32_t{frame[0]} << 24) | (std::uint32_t{frame[1]} << 16) |
                                   (std::uint32_t{frame[2]} << 8) | std::uint32_t{frame[3]});
}

}  // namespace

Connection::Connection(asio::ip::tcp::socket socket, std::uint64_t serial, const wire::Limits& limits,
                       std::chrono::milliseconds close_timeout)
    : socket_(std::move(socket)),
      deadline_(socket_.get_executor()),
      close_timer_(socket_.get_executor()),
      serial_(serial),
      peer_address_(AddressOf(socket_)),
      accepted_at_(Clock::now()),
      close_timeout_(close_timeout),
      decoder_(limits) {
  // Linux copies TCP_NODELAY from the listener, but say it here so it holds everywhere: every
  // frame is one write and must leave at once (PROTOCOL.md §9).
  boost::system::error_code ignored;
  socket_.set_option(asio::ip::tcp::no_delay(true), ignored);
}

void Connection::SetHandshake(wire::Role role, std::int32_t code, std::span<const std::uint8_t> payload,
                              Clock::time_point when) {
  role_ = role;
  handshake_code_ = code;
  handshake_payload_.assign(payload.begin(), payload.end());
  handshake_at_ = when;
}

void Connection::AttachTranscript(std::shared_ptr<SessionTranscript> transcript, int number) {
  transcript_ = std::move(transcript);
  transcript_number_ = number;
  transcript_->RecordEvent(number, Direction::kClientToCore, "SYN", accepted_at_);
  transcript_->RecordFrame(number, Direction::kClientToCore, /*handshake=*/true, handshake_code_, handshake_payload_,
                           handshake_at_);
}

void Connection::StartReading() {
  paused_ = false;
  Read();
}

void Connection::PauseReading() { paused_ = true; }

void Connection::ResumeReading() {
  if (!paused_) return;
  paused_ = false;
  Read();
}

void Connection::Read() {
  if (!open_ || reading_ || paused_ || peer_closed_) return;
  reading_ = true;
  auto room = decoder_.Prepare(kReadChunkBytes);
  socket_.async_read_some(asio::buffer(room.data(), room.size()),
                          [self = shared_from_this()](const boost::system::error_code& ec, std::size_t bytes) {
                            self->OnRead(ec, bytes);
                          });
}

void Connection::OnRead(const boost::system::error_code& ec, std::size_t bytes) {
  reading_ = false;
  if (!open_ || ec == asio::error::operation_aborted) return;
  if (ec == asio::error::eof) {
    peer_closed_ = true;
    decoder_.FinishStream();
    RecordEvent(Direction::kClientToCore, "FIN");
    if (listener_) listener_->OnPeerClosed(*this);
    return;
  }
  if (ec) {
    RecordEvent(Direction::kClientToCore, "RST");
    if (listener_) listener_->OnConnectionFailed(*this, "reading failed: " + ec.message());
    return;
  }
  decoder_.Commit(bytes);
  if (listener_) listener_->OnFramesReady(*this);
  Read();
}

std::optional<wire::Frame> Connection::NextFrame() {
  auto frame = decoder_.Next();
  if (frame) Record(Direction::kClientToCore, /*handshake=*/false, frame->code, frame->payload);
  return frame;
}

void Connection::Write(std::span<const std::uint8_t> frame, bool from_queue) {
  writing_ = true;
  writing_from_queue_ = from_queue;
  Record(Direction::kCoreToClient, /*handshake=*/false, CodeOfFrame(frame),
         frame.subspan(wire::FrameDecoder::kHeaderBytes));
  asio::async_write(socket_, asio::buffer(frame.data(), frame.size()),
                    [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
                      self->OnWritten(ec);
                    });
}

void Connection::OnWritten(const boost::system::error_code& ec) {
  writing_ = false;
  if (writing_from_queue_) queue_.pop_front();
  if (!open_ || ec == asio::error::operation_aborted) return;
  if (ec) {
    RecordEvent(Direction::kClientToCore, "RST");
    if (closing_ || !listener_) {
      Close();
    } else {
      listener_->OnConnectionFailed(*this, "writing failed: " + ec.message());
    }
    return;
  }
  if (!queue_.empty()) {
    Write(queue_.front(), /*from_queue=*/true);
    return;
  }
  if (closing_) Close();
}

void Connection::SendTermAndClose() {
  Send(wire::Term{});
  CloseAfterWrites();
}

void Connection::CloseAfterWrites() {
  if (!open_ || closing_) return;
  closing_ = true;
  CancelDeadline();
  if (!writing_ && queue_.empty()) {
    Close();
    return;
  }
  // A peer that stopped reading must not keep a finished session's socket open forever.
  close_timer_.expires_after(close_timeout_);
  close_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (!ec) self->Close();
  });
}

void Connection::Close() {
  if (!open_) return;
  open_ = false;
  closing_ = true;
  deadline_.cancel();
  close_timer_.cancel();
  RecordEvent(Direction::kCoreToClient, "FIN");
  boost::system::error_code ignored;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
}

void Connection::ArmDeadline(std::chrono::milliseconds timeout) {
  CancelDeadline();
  if (timeout.count() <= 0 || !open_) return;
  deadline_.expires_after(timeout);
  deadline_.async_wait([self = shared_from_this(), generation = deadline_generation_](const boost::system::error_code& ec) {
    // A deadline cancelled after it fired still runs this handler: the generation tells.
    if (ec || !self->open_ || generation != self->deadline_generation_) return;
    if (self->listener_) self->listener_->OnDeadline(*self);
  });
}

void Connection::CancelDeadline() {
  ++deadline_generation_;
  deadline_.cancel();
}

void Connection::Record(Direction direction, bool handshake, std::int32_t code, std::span<const std::uint8_t> payload) {
  if (transcript_) transcript_->RecordFrame(transcript_number_, direction, handshake, code, payload, Clock::now());
}

void Connection::RecordEvent(Direction direction, std::string_view event) {
  if (transcript_) transcript_->RecordEvent(transcript_number_, direction, event, Clock::now());
}

}  // namespace rlbridge::net
