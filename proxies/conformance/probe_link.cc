#include "proxies/conformance/probe_link.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>

#include "codec/wire/parse.h"
#include "proxies/peer_acceptor.h"

namespace rlbridge::conformance {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

struct ProbeLink::Sockets {
  asio::io_context io;
  tcp::acceptor acceptor{io};
  tcp::socket socket{io};
};

namespace {

constexpr std::size_t kReadChunk = 256 * 1024;

// poll() keeps the sockets plain blocking sockets with a deadline per read. False = time ran out.
bool WaitReadable(int descriptor, Clock::time_point give_up_at) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    pollfd entry{.fd = descriptor, .events = POLLIN, .revents = 0};
    const int ready = ::poll(&entry, 1, static_cast<int>(std::clamp<std::int64_t>(left.count(), 0, 1 << 30)));
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) return true;  // the read that follows reports the error
  }
}

}  // namespace

std::string SecondsText(std::chrono::milliseconds duration) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", static_cast<double>(duration.count()) / 1000.0);
  return text;
}

std::vector<std::uint8_t> Received::WholeFrame() const {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(8 + payload.size());
  for (const std::uint32_t field : {static_cast<std::uint32_t>(code), static_cast<std::uint32_t>(payload.size())})
    for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<std::uint8_t>(field >> shift));
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return bytes;
}

ProbeLink::ProbeLink(wire::Limits limits) : limits_(limits), frames_(limits) {}
ProbeLink::~ProbeLink() { Close(); }

bool ProbeLink::connected() const { return sockets_ && sockets_->socket.is_open(); }

std::uint16_t ProbeLink::Listen(const std::string& host, std::uint16_t port, net::AllowList allow) {
  allow_ = std::move(allow);
  sockets_ = std::make_unique<Sockets>();
  const std::string where = host + ":" + std::to_string(port);
  boost::system::error_code error;
  const asio::ip::address address = asio::ip::make_address(host, error);
  if (error)
    throw std::runtime_error("rlbridge check: cannot listen on " + where + ": '" + host +
                             "' is not an IP address; use 127.0.0.1");
  const tcp::endpoint endpoint{address, port};
  tcp::acceptor& acceptor = sockets_->acceptor;
  acceptor.open(endpoint.protocol(), error);
  if (!error) acceptor.set_option(tcp::acceptor::reuse_address(true), error);
  if (!error) acceptor.bind(endpoint, error);
  if (!error) acceptor.listen(asio::socket_base::max_listen_connections, error);
  if (error)
    throw std::runtime_error("rlbridge check: cannot listen on " + where + ": " + error.message() +
                             "; choose another --port (0 picks a free one)");
  return acceptor.local_endpoint().port();
}

std::optional<wire::Connect> ProbeLink::Accept(std::chrono::milliseconds timeout, std::string& why) {
  const std::string listen_address = proxies::EndpointText(sockets_->acceptor.local_endpoint());
  std::optional<proxies::AcceptedPeer> peer;
  try {
    peer = proxies::AcceptHandshakingPeer(sockets_->acceptor, {.listener_name = "rlbridge check on " + listen_address,
                                                               .allow = allow_,
                                                               .allow_flag = "--allow NETWORK",
                                                               .limits = limits_,
                                                               .give_up_at = Clock::now() + timeout});
  } catch (const std::runtime_error& error) {
    why = error.what();
    return std::nullopt;
  }
  if (!peer) {
    why = "nothing connected and sent a handshake within " + SecondsText(timeout) + " (--accept-timeout)";
    return std::nullopt;
  }
  // As the reference core does after its three clients: no second connection to this session.
  boost::system::error_code error;
  sockets_->acceptor.close(error);
  sockets_->socket = std::move(peer->socket);
  frames_ = std::move(peer->frames);
  peer_address_ = std::move(peer->address);
  return std::move(peer->handshake);
}

bool ProbeLink::Send(std::span<const std::uint8_t> frame, std::string& why) {
  if (!connected()) {
    why = "the connection is closed";
    return false;
  }
  boost::system::error_code error;
  // On Linux asio sends with MSG_NOSIGNAL: a peer that has gone is an error here, not SIGPIPE.
  asio::write(sockets_->socket, asio::buffer(frame.data(), frame.size()), error);
  if (error) why = "sending failed: " + error.message();
  return !error;
}

std::optional<std::size_t> ProbeLink::ReadSome(Clock::time_point give_up_at, std::string& why) {
  if (!WaitReadable(sockets_->socket.native_handle(), give_up_at)) return std::nullopt;
  const std::span<std::uint8_t> space = frames_.Prepare(kReadChunk);
  boost::system::error_code error;
  const std::size_t received = sockets_->socket.read_some(asio::buffer(space.data(), space.size()), error);
  if (error == asio::error::eof) {
    frames_.Commit(0);
    return 0;
  }
  if (error) {
    frames_.Commit(0);
    why = error.message();
    return 0;
  }
  frames_.Commit(received);
  return received;
}

Received ProbeLink::Receive(std::chrono::milliseconds deadline) {
  Received out;
  if (!connected()) {
    out.kind = Received::Kind::kClosed;
    out.detail = "the connection was already closed";
    return out;
  }
  const auto give_up_at = Clock::now() + deadline;
  for (;;) {
    if (auto frame = frames_.Next()) {
      out.kind = Received::Kind::kFrame;
      out.code = frame->code;
      out.payload.assign(frame->payload.begin(), frame->payload.end());
      return out;
    }
    if (frames_.failed()) {
      out.kind = Received::Kind::kUndecodable;
      out.detail = frames_.error().Describe();
      return out;
    }
    std::string socket_error;
    const std::optional<std::size_t> received = ReadSome(give_up_at, socket_error);
    if (!received) {
      out.kind = Received::Kind::kTimedOut;
      out.detail = "no complete frame within " + SecondsText(deadline) +
                   (frames_.buffered() > 0 ? " (" + std::to_string(frames_.buffered()) + " bytes of a frame came)" : "");
      return out;
    }
    if (!socket_error.empty()) {
      out.kind = Received::Kind::kSocketError;
      out.detail = "the connection failed: " + socket_error;
      Close();
      return out;
    }
    if (*received == 0) {
      frames_.FinishStream();
      if (auto frame = frames_.Next()) {
        out.kind = Received::Kind::kFrame;
        out.code = frame->code;
        out.payload.assign(frame->payload.begin(), frame->payload.end());
        return out;
      }
      out.kind = frames_.failed() ? Received::Kind::kUndecodable : Received::Kind::kClosed;
      out.detail = frames_.failed() ? "closed in the middle of a frame: " + frames_.error().Describe()
                                    : "closed the connection (EOF)";
      Close();
      return out;
    }
  }
}

std::size_t ProbeLink::UnrequestedBytes(std::chrono::milliseconds grace) {
  if (frames_.buffered() == 0 && connected()) {
    std::string ignored;
    ReadSome(Clock::now() + grace, ignored);
  }
  return frames_.buffered();
}

void ProbeLink::Close() {
  if (!sockets_) return;
  boost::system::error_code ignored;
  if (sockets_->socket.is_open()) {
    sockets_->socket.shutdown(tcp::socket::shutdown_both, ignored);
    sockets_->socket.close(ignored);
  }
  sockets_->acceptor.close(ignored);
}

}  // namespace rlbridge::conformance
