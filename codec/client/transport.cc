#include "codec/client/transport.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

#include "codec/wire/encoder.h"

namespace rlbridge::client {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

struct Transport::Socket {
  asio::io_context io;
  tcp::socket socket{io};
};

namespace {

// spdlog's registry is a function-local static inside libspdlog.so, which sanitizers do not
// instrument: built on first use by whichever client thread logs first, ThreadSanitizer cannot see
// its guard and reports the next thread's log call as a data race. Building it during static
// initialisation, before any client thread exists, leaves nothing to guess.
[[maybe_unused]] const spdlog::logger* const kLoggerBuiltBeforeThreads = spdlog::default_logger_raw();

std::string Describe(const ConnectionOptions& options, wire::Role role) {
  std::string text = std::string(wire::RoleName(role)) + " client of " + options.Endpoint();
  if (!options.session.empty()) text += " (session '" + options.session + "')";
  return text;
}

// One connect attempt to every address the host resolves to; the last error if none accepted.
boost::system::error_code TryConnect(tcp::socket& socket, asio::io_context& io, const ConnectionOptions& options) {
  boost::system::error_code error;
  tcp::resolver resolver{io};
  auto endpoints = resolver.resolve(options.host, std::to_string(options.port), error);
  if (error) return error;
  asio::connect(socket, endpoints, error);
  return error;
}

}  // namespace

Transport::Transport() = default;
Transport::~Transport() = default;
Transport::Transport(Transport&&) noexcept = default;
Transport& Transport::operator=(Transport&&) noexcept = default;

Transport Transport::Connect(const ConnectionOptions& options, wire::Role role) {
  Transport transport;
  transport.socket_ = std::make_unique<Socket>();
  transport.reply_timeout_ = options.reply_timeout;
  transport.stop_requested_ = options.stop_requested;
  transport.description_ = Describe(options, role);
  tcp::socket& socket = transport.socket_->socket;

  using Clock = std::chrono::steady_clock;
  const auto give_up_at = Clock::now() + options.max_connect_wait;
  auto delay = options.first_retry_delay;
  constexpr int kRetryReportEvery = 16;  // at the 1 s retry ceiling, a line every 16 s
  int attempt = 0;
  for (;;) {
    const boost::system::error_code error = TryConnect(socket, transport.socket_->io, options);
    if (!error) break;
    const auto now = Clock::now();
    if (now + delay > give_up_at) {
      throw ClientError(ErrorKind::kConnectFailed,
                        transport.description_ + ": no RL-Glue core accepted a connection within " +
                            std::to_string(options.max_connect_wait.count()) + " ms (last error: " +
                            error.message() + "); is an RL-Glue core (rl_glue or `rlbridge core`) listening there?");
    }
    // The first retry and then one every kRetryReportEvery say that we are waiting; the others are
    // debug lines, so a client started before its core does not fill the log.
    const bool report = attempt % kRetryReportEvery == 0;
    spdlog::log(report ? spdlog::level::info : spdlog::level::debug,
                "{}: waiting for the RL-Glue core ({}); retrying in {} ms{}", transport.description_,
                error.message(), delay.count(), report && attempt > 0 ? " (still waiting)" : "");
    ++attempt;
    std::this_thread::sleep_for(delay);
    delay = std::min(delay * 2, options.max_retry_delay);
  }
  socket.set_option(tcp::no_delay(true));
  spdlog::debug("{}: connected from {}", transport.description_, socket.local_endpoint().port());

  wire::Encoder encoder;
  transport.Send(encoder.Encode(wire::Connect{.connection_type = wire::ToInt(wire::ConnectionCode(role)),
                                              .payload = options.HandshakePayload()}));
  return transport;
}

void Transport::Send(std::span<const std::uint8_t> frame) {
  if (!is_open()) throw ClientError(ErrorKind::kIo, description_ + ": send on a closed connection");
  boost::system::error_code error;
  asio::write(socket_->socket, asio::buffer(frame.data(), frame.size()), error);
  if (error) {
    throw ClientError(error == asio::error::broken_pipe || error == asio::error::connection_reset
                          ? ErrorKind::kPeerClosed
                          : ErrorKind::kIo,
                      description_ + ": sending a " + std::to_string(frame.size()) +
                          "-byte frame failed: " + error.message());
  }
}

std::size_t Transport::ReadSome(std::span<std::uint8_t> into, std::string_view awaiting) {
  if (!is_open()) throw ClientError(ErrorKind::kIo, description_ + ": receive on a closed connection");
  if (reply_timeout_ || stop_requested_) {
    // poll() rather than an async read with a timer: the connection stays a plain blocking
    // socket, and the wait costs one syscall per read only when a deadline or a stop is asked for.
    // poll() is never restarted after a signal handler (signal(7)), even under SA_RESTART, which
    // Asio's blocking read_some would retry forever; so a stop signal ends the wait here.
    const auto throw_if_stopped = [&] {
      if (stop_requested_ && stop_requested_()) {
        throw ClientError(ErrorKind::kStopped, description_ + ": stopped while waiting for " + std::string(awaiting));
      }
    };
    throw_if_stopped();
    pollfd descriptor{.fd = socket_->socket.native_handle(), .events = POLLIN, .revents = 0};
    for (;;) {
      // After an interruption the deadline starts again: a signal that is not a stop is rare.
      const int ready = ::poll(&descriptor, 1, reply_timeout_ ? static_cast<int>(reply_timeout_->count()) : -1);
      if (ready > 0) break;
      if (ready == 0) {
        throw ClientError(ErrorKind::kTimeout, description_ + ": no " + std::string(awaiting) + " within " +
                                                   std::to_string(reply_timeout_->count()) + " ms");
      }
      if (errno != EINTR) {
        throw ClientError(ErrorKind::kIo, description_ + ": waiting for " + std::string(awaiting) +
                                              " failed: " + std::strerror(errno));
      }
      throw_if_stopped();
    }
  }
  boost::system::error_code error;
  const std::size_t received = socket_->socket.read_some(asio::buffer(into.data(), into.size()), error);
  if (error == asio::error::eof) return 0;
  if (error == asio::error::connection_reset) return 0;  // a reset is a close without the courtesy
  if (error) {
    throw ClientError(ErrorKind::kIo, description_ + ": reading " + std::string(awaiting) + " failed: " +
                                          error.message());
  }
  return received;
}

void Transport::ThrowDecodeError(const wire::Error& error, std::string_view awaiting) const {
  throw ClientError(ErrorKind::kProtocol, description_ + ": while waiting for " + std::string(awaiting) +
                                              ", the core sent bytes that do not decode: " + error.Describe());
}

void Transport::ThrowPeerClosed(std::string_view awaiting, const wire::Error* truncated) const {
  std::string message = description_ + ": the core closed the connection while we waited for " + std::string(awaiting);
  if (truncated != nullptr) message += " (" + truncated->Describe() + ")";
  throw ClientError(ErrorKind::kPeerClosed, message);
}

void Transport::Close() {
  if (!is_open()) return;
  boost::system::error_code ignored;
  socket_->socket.shutdown(tcp::socket::shutdown_both, ignored);
  socket_->socket.close(ignored);
}

void AnswerTerm(Transport& connection, wire::Encoder& encoder) {
  try {
    connection.Send(encoder.EncodeEmpty(wire::Code::kRLTerm));
  } catch (const ClientError& error) {
    spdlog::debug("{}: answer to kRLTerm not delivered ({}); the core had closed already", connection.description(),
                  error.what());
  }
  connection.Close();
}

bool Transport::is_open() const { return socket_ != nullptr && socket_->socket.is_open(); }

}  // namespace rlbridge::client
