#include "proxies/remote_peer.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

#include "codec/wire/encoder.h"
#include "codec/wire/messages.h"
#include "proxies/peer_acceptor.h"

namespace rlbridge::proxies {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

struct RemotePeer::Sockets {
  asio::io_context io;
  tcp::acceptor acceptor{io};
  tcp::socket socket{io};
};

namespace {

// Enough for any step frame in one read; a bigger frame (a long task spec) takes a few.
constexpr std::size_t kReadChunk = 64 * 1024;
// After kRLTerm the remote usually answers at once and exits; we do not wait longer than this.
constexpr std::chrono::milliseconds kTermAnswerWait{1000};

std::string Endpoint(const tcp::endpoint& endpoint) { return EndpointText(endpoint); }

// The proxies' parameter root on the command line: an agent proxy is `--agent rlglue`.
std::string AllowFlag(wire::Role remote_role) {
  return remote_role == wire::Role::kAgent ? "--agent.allow" : "--env.allow";
}

// poll() on a blocking descriptor: the sockets stay plain blocking sockets, and a deadline costs
// one syscall per read only when one is asked for. Returns false when the time ran out.
bool WaitReadable(int descriptor, std::optional<std::chrono::milliseconds> timeout) {
  if (!timeout) return true;
  const auto give_up_at = Clock::now() + *timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    pollfd entry{.fd = descriptor, .events = POLLIN, .revents = 0};
    const int ready = ::poll(&entry, 1, static_cast<int>(std::max<std::int64_t>(left.count(), 0)));
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) return true;  // let the read that follows report the socket error
  }
}

std::string Seconds(std::chrono::milliseconds duration) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", static_cast<double>(duration.count()) / 1000.0);
  return text;
}

}  // namespace

RemotePeer::RemotePeer(wire::Role remote_role, std::string proxy_name)
    : remote_role_(remote_role), proxy_name_(std::move(proxy_name)) {
  who_ = "remote " + RoleText() + " (not connected yet, " + proxy_name_ + ")";
}

RemotePeer::~RemotePeer() { Close(); }

std::string RemotePeer::RoleText() const { return std::string(wire::RoleName(remote_role_)); }

bool RemotePeer::listening() const { return sockets_ && sockets_->acceptor.is_open(); }
bool RemotePeer::connected() const { return sockets_ && sockets_->socket.is_open(); }

void RemotePeer::Listen(const PeerOptions& options) {
  if (listening() || connected()) return;
  Close();
  options_ = options;
  sockets_ = std::make_unique<Sockets>();
  const std::string where = options.host + ":" + std::to_string(options.port);
  try {
    net::RequireAllowListForBind(proxy_name_, options.host, options.allow_given);
  } catch (const std::invalid_argument& refusal) {
    sockets_.reset();
    throw std::runtime_error(std::string(refusal.what()) + " (this proxy's parameter: " + AllowFlag(remote_role_) +
                             " NETWORKS, comma-separated)");
  }
  boost::system::error_code error;
  tcp::resolver resolver{sockets_->io};
  const auto endpoints = resolver.resolve(options.host, std::to_string(options.port),
                                          tcp::resolver::passive | tcp::resolver::numeric_service, error);
  if (error || endpoints.empty()) {
    throw std::runtime_error(proxy_name_ + ": cannot listen on " + where + ": the host does not resolve (" +
                             error.message() + "); set host to an address of this machine, e.g. 127.0.0.1");
  }
  const tcp::endpoint endpoint = *endpoints.begin();
  tcp::acceptor& acceptor = sockets_->acceptor;
  acceptor.open(endpoint.protocol(), error);
  // Lets a rerun bind the port at once while the previous run's connection is in TIME_WAIT.
  if (!error) acceptor.set_option(tcp::acceptor::reuse_address(true), error);
  if (!error) acceptor.bind(endpoint, error);
  if (!error) acceptor.listen(asio::socket_base::max_listen_connections, error);
  if (error) {
    sockets_.reset();
    throw std::runtime_error(proxy_name_ + ": cannot listen on " + where + " for a remote " + RoleText() + ": " +
                             error.message() + "; choose another port (port 0 picks a free one)");
  }
  const tcp::endpoint bound = acceptor.local_endpoint();
  bound_port_ = bound.port();
  who_ = "remote " + RoleText() + " (not connected yet, " + proxy_name_ + " on " + Endpoint(bound) + ")";
  // A fixed line on stderr rather than a logger line with a timestamp prefix: scripts and tests
  // read the port from it. Info level, like the rest of the start-up messages.
  if (spdlog::should_log(spdlog::level::info)) {
    std::fprintf(stderr, "rlglue proxy listening on %s for an %s\n", Endpoint(bound).c_str(), RoleText().c_str());
    std::fflush(stderr);
  }
}

void RemotePeer::Accept() {
  if (connected()) return;
  if (!listening()) Listen(options_);
  const std::string listen_address = Endpoint(sockets_->acceptor.local_endpoint());
  const bool forever = !options_.accept_timeout.has_value() || options_.accept_timeout->count() == 0;

  spdlog::info("{}: waiting for a remote RL-Glue {} to connect to {}{}", proxy_name_, RoleText(), listen_address,
               forever ? " (no time limit)" : " for " + Seconds(*options_.accept_timeout));
  AcceptOptions accept{.listener_name = proxy_name_ + " on " + listen_address,
                       .allow = options_.allow,
                       .allow_flag = AllowFlag(remote_role_) + " NETWORKS",
                       .limits = options_.limits,
                       .give_up_at = std::nullopt};
  if (!forever) accept.give_up_at = Clock::now() + *options_.accept_timeout;
  std::optional<AcceptedPeer> peer;
  try {
    peer = AcceptHandshakingPeer(sockets_->acceptor, accept);
  } catch (const std::runtime_error& error) {
    Close();
    throw std::runtime_error(std::string(error.what()) + "; start the run again");
  }
  if (!peer) {
    Close();
    throw std::runtime_error(proxy_name_ + ": no remote RL-Glue " + RoleText() + " connected to " + listen_address +
                             " within " + Seconds(*options_.accept_timeout) + " (accept_timeout); start the " +
                             RoleText() + " program with RLGLUE_PORT=" + std::to_string(bound_port_) +
                             " or raise accept_timeout (0 = wait forever)");
  }
  // One remote per connection: a second client gets "connection refused" instead of a silent wait.
  boost::system::error_code error;
  sockets_->acceptor.close(error);
  sockets_->socket = std::move(peer->socket);
  frames_ = std::move(peer->frames);
  who_ = "remote " + RoleText() + " at " + peer->address + " (" + proxy_name_ + " on " + listen_address + ")";
  CheckRole(peer->handshake);
  spdlog::debug("{}: handshake read", who_);
}

void RemotePeer::CheckRole(const wire::Connect& handshake) {
  const std::string role = RoleText();
  const std::optional<wire::Role> announced = wire::RoleFromConnectionCode(handshake.connection_type);
  if (announced == remote_role_) return;
  const std::string got = announced ? "an RL-Glue " + std::string(wire::RoleName(*announced)) + " (handshake " +
                                          wire::DescribeCode(handshake.connection_type) + ")"
                                    : "a handshake with connection type " + std::to_string(handshake.connection_type);
  const std::string other_proxy = remote_role_ == wire::Role::kAgent ? "--env rlglue" : "--agent rlglue";
  Fail("connected as " + got + ", but " + proxy_name_ + " waits for an RL-Glue " + role,
       "connect an RL-Glue " + role + " program to this port" +
           (announced == wire::Role::kExperiment ? std::string(" (an experiment program needs `rlbridge core`)")
            : announced                           ? " (a remote " + std::string(wire::RoleName(*announced)) +
                                                        " needs " + other_proxy + ")"
                                                  : std::string()));
}

void RemotePeer::Send(std::span<const std::uint8_t> frame, wire::Code request) {
  if (!connected()) Fail("cannot send " + wire::DescribeCode(wire::ToInt(request)) + ": not connected");
  boost::system::error_code error;
  // asio::write is one send() for a frame the socket buffer takes whole, i.e. every step frame;
  // on Linux asio passes MSG_NOSIGNAL, so a closed peer is an error here and not a SIGPIPE.
  asio::write(sockets_->socket, asio::buffer(frame.data(), frame.size()), error);
  if (error)
    Fail("sending " + wire::DescribeCode(wire::ToInt(request)) + " failed (" + error.message() +
         "); the remote has gone");
}

std::size_t RemotePeer::ReadSome(std::optional<std::chrono::milliseconds> deadline, wire::Code request) {
  if (!WaitReadable(sockets_->socket.native_handle(), deadline))
    Fail("sent no reply to " + wire::DescribeCode(wire::ToInt(request)) + " within " + Seconds(*deadline) +
         " (reply_timeout)");
  const std::span<std::uint8_t> space = frames_.Prepare(kReadChunk);
  boost::system::error_code error;
  const std::size_t received = sockets_->socket.read_some(asio::buffer(space.data(), space.size()), error);
  if (error == asio::error::eof || error == asio::error::connection_reset) {
    frames_.Commit(0);
    return 0;
  }
  if (error)
    Fail("reading the reply to " + wire::DescribeCode(wire::ToInt(request)) + " failed: " + error.message());
  frames_.Commit(received);
  return received;
}

wire::Frame RemotePeer::ReceiveFrame(wire::Code request) {
  if (!connected()) Fail("cannot wait for the reply to " + wire::DescribeCode(wire::ToInt(request)) + ": not connected");
  for (;;) {
    if (auto frame = frames_.Next()) return *frame;
    if (frames_.failed()) FailUndecodable(request, frames_.error());
    if (ReadSome(options_.reply_timeout, request) == 0) {
      frames_.FinishStream();
      if (auto frame = frames_.Next()) return *frame;
      Fail("closed the connection while " + proxy_name_ + " waited for the reply to " +
           wire::DescribeCode(wire::ToInt(request)) +
           (frames_.failed() ? " (in the middle of a frame: " + frames_.error().Describe() + ")" : std::string()));
    }
  }
}

void RemotePeer::FailWrongCode(wire::Code request, std::int32_t code) {
  Fail("answered " + wire::DescribeCode(wire::ToInt(request)) + " with " + wire::DescribeCode(code) +
       " (RL-Glue replies carry the request's code, PROTOCOL.md §3); it is out of step with the protocol");
}

void RemotePeer::FailUndecodable(wire::Code request, const wire::Error& error) {
  Fail("its reply to " + wire::DescribeCode(wire::ToInt(request)) + " does not decode: " + error.Describe());
}

void RemotePeer::Fail(const std::string& what, const std::string& fix) {
  Close();
  throw std::runtime_error(who_ + ": " + what + "; connection closed, the run ends with the reports written so far; " +
                           (fix.empty() ? "check the remote " + RoleText() + " program and start the run again" : fix));
}

void RemotePeer::Terminate() {
  if (!connected()) return;
  try {
    wire::Encoder encoder;
    Send(encoder.EncodeEmpty(wire::Code::kRLTerm), wire::Code::kRLTerm);
    const auto wait = options_.reply_timeout ? std::min(*options_.reply_timeout, kTermAnswerWait) : kTermAnswerWait;
    // Whatever comes (`35, 0`, a repeated reply, EOF) is only waited for, never checked.
    while (!frames_.Next() && WaitReadable(sockets_->socket.native_handle(), wait)) {
      if (ReadSome(wait, wire::Code::kRLTerm) == 0) break;
    }
  } catch (const std::runtime_error& error) {
    spdlog::debug("{}: after kRLTerm: {}", who_, error.what());
  }
  Close();
}

void RemotePeer::Close() {
  if (!sockets_) return;
  boost::system::error_code ignored;
  if (sockets_->socket.is_open()) {
    sockets_->socket.shutdown(tcp::socket::shutdown_both, ignored);
    sockets_->socket.close(ignored);
  }
  sockets_->acceptor.close(ignored);
}

ListenParameters::ListenParameters(Parametrized* owner)
    : host_(owner, "host", std::string(wire::kDefaultHost), "address to listen on for the remote RL-Glue program",
            Changeable::kBeforeStart),
      port_(owner, "port", wire::kDefaultPort, {0, 65535},
            "TCP port to listen on (0 = any free port, printed at start)", Changeable::kBeforeStart),
      allow_(owner, "allow", std::string(),
             "source networks that may connect, comma-separated (10.1.0.0/16,192.168.1.7); empty = loopback only, "
             "and listening beyond loopback needs it",
             Changeable::kBeforeStart),
      accept_timeout_(owner, "accept_timeout", 60, {0, {}},
                      "seconds to wait for the remote to connect; 0 = forever", Changeable::kBeforeStart),
      reply_timeout_(owner, "reply_timeout", 0, {0, {}},
                     "seconds each reply of the remote may take; 0 = no limit", Changeable::kBeforeStart),
      seed_remote_(owner, "seed_remote", false,
                   "send the remote 'rlbridge/1 hello' and, if it honours seed (rlbridge serve-agent/serve-env), "
                   "a seed from this component's stream; off: stock programs get no control messages",
                   Changeable::kBeforeStart) {}

PeerOptions ListenParameters::Options() const {
  auto milliseconds = [](double seconds) -> std::optional<std::chrono::milliseconds> {
    if (seconds == 0) return std::nullopt;
    // A tiny positive timeout still waits a little rather than meaning "forever".
    return std::chrono::milliseconds(std::max<std::int64_t>(1, static_cast<std::int64_t>(seconds * 1000)));
  };
  PeerOptions options;
  options.host = host_.Get();
  std::vector<std::string> networks;
  const std::string& allow = allow_.Get();
  for (std::size_t begin = 0; begin < allow.size();) {
    const std::size_t comma = std::min(allow.find(',', begin), allow.size());
    std::string network = allow.substr(begin, comma - begin);
    std::erase(network, ' ');  // "10.1.0.0/16, 192.168.1.7" reads as the user meant it
    if (!network.empty()) networks.push_back(std::move(network));
    begin = comma + 1;
  }
  options.allow = net::AllowList::FromNetworks(networks);
  options.allow_given = !networks.empty();
  options.port = static_cast<std::uint16_t>(port_.Get());
  options.accept_timeout = milliseconds(accept_timeout_);
  options.reply_timeout = milliseconds(reply_timeout_);
  return options;
}

std::uint64_t DrawSeed(Rng& rng) {
  // Two draws of 32 bits each: NextDouble has 53 random bits, more than one half needs.
  const auto high = static_cast<std::uint64_t>(rng.NextDouble() * 4294967296.0);
  const auto low = static_cast<std::uint64_t>(rng.NextDouble() * 4294967296.0);
  return (high << 32) | low;
}

}  // namespace rlbridge::proxies
