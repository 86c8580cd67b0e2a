#include "codec/net/core_server.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <map>
#include <stdexcept>
#include <vector>

#include "codec/net/connection.h"
#include "codec/net/session.h"
#include "codec/net/session_grouping.h"
#include "codec/wire/parse.h"

namespace rlbridge::net {

using asio::ip::tcp;

class CoreServer::Impl final : public ConnectionListener, public SessionOwner {
 public:
  explicit Impl(ServerOptions options) : options_(std::move(options)), acceptor_(io_), retry_timer_(io_) { Listen(); }

  std::uint16_t bound_port() const { return bound_port_; }
  asio::io_context& io() { return io_; }
  int sessions_started() const { return sessions_started_.load(); }
  int sessions_ended() const { return sessions_ended_.load(); }

  void Run() {
    Accept();
    io_.run();
  }

  void Stop() {
    asio::post(io_, [this] {
      if (stopping_) return;
      stopping_ = true;
      spdlog::info("core: stopping; ending {} session(s)", sessions_.size());
      StopAccepting("the core is stopping");
      for (const auto& session : std::vector(sessions_)) session->Shutdown("the core is stopping");
      FinishIfDone();
    });
  }

  // ---- handshake phase (ConnectionListener for connections that have not joined a session)

  void OnFramesReady(Connection& connection) override {
    auto frame = connection.NextFrame();
    if (!frame) {
      if (connection.decode_failed()) {
        Drop(connection, "sent a handshake the codec rejects: " + connection.decode_error().Describe(), true);
      }
      return;
    }
    connection.CancelDeadline();
    wire::Connect connect;
    if (auto error = wire::Parse(*frame, connection.limits(), connect)) {
      // The reference logs "Unknown Connection Type" and leaks the socket; we close it.
      Drop(connection, "sent a handshake the core cannot use: " + error->Describe(), true);
      return;
    }
    const wire::Role role = *wire::RoleFromConnectionCode(frame->code);
    connection.SetHandshake(role, frame->code, frame->payload, Connection::Clock::now());
    auto owned = TakePending(connection);
    Place(std::move(owned), role, SessionNameFromHandshake(connect.payload));
  }

  void OnPeerClosed(Connection& connection) override {
    if (connection.decode_failed()) {
      Drop(connection, "closed inside its handshake (" + connection.decode_error().Describe() + ")", true);
    } else {
      Drop(connection, "closed before sending a handshake", false);
    }
  }

  void OnConnectionFailed(Connection& connection, const std::string& what) override {
    Drop(connection, "lost its connection (" + what + ") before sending a handshake", false);
  }

  void OnDeadline(Connection& connection) override {
    Drop(connection,
         "sent no handshake within " + std::to_string(options_.handshake_timeout.count()) + " ms (handshake timeout)",
         true);
  }

  // ---- sessions (SessionOwner)

  void OnSessionStarted(Session& session) override {
    ++sessions_started_;
    (void)session;
    if (options_.sessions > 0 && sessions_started_.load() >= options_.sessions) {
      // Like rl_glue once its three clients are there: no further connections.
      const std::string why = "the core serves " + std::to_string(options_.sessions) + " session(s) (--sessions)";
      StopAccepting(why);
      for (const auto& other : std::vector(sessions_)) {
        if (!other->started()) other->Shutdown("no further session will start: " + why);
      }
    }
  }

  void OnSessionEnded(Session& session) override {
    if (session.started()) ++sessions_ended_;
    std::erase_if(sessions_, [&](const auto& s) { return s.get() == &session; });
    FinishIfDone();
  }

 private:
  void Listen() {
    boost::system::error_code ec;
    tcp::endpoint endpoint;
    if (const auto address = asio::ip::make_address(options_.host, ec); !ec) {
      endpoint = tcp::endpoint(address, options_.port);
    } else {
      // A name such as "localhost", as clients also accept in RLGLUE_HOST.
      tcp::resolver resolver(io_);
      const auto results = resolver.resolve(options_.host, std::to_string(options_.port), ec);
      if (ec || results.empty()) {
        throw std::runtime_error("cannot listen on '" + options_.host + "': " +
                                 (ec ? ec.message() : std::string("the name has no address")));
      }
      endpoint = results.begin()->endpoint();
    }
    const std::string where = options_.host + ":" + std::to_string(options_.port);
    auto fail_if = [&](const boost::system::error_code& error) {
      if (error) throw std::runtime_error("cannot listen on " + where + ": " + error.message());
    };
    acceptor_.open(endpoint.protocol(), ec);
    fail_if(ec);
    acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
    // Accepted sockets inherit it on Linux; each Connection sets it again anyway.
    acceptor_.set_option(tcp::no_delay(true), ec);
    acceptor_.bind(endpoint, ec);
    fail_if(ec);
    acceptor_.listen(asio::socket_base::max_listen_connections, ec);
    fail_if(ec);
    bound_port_ = acceptor_.local_endpoint().port();
  }

  void Accept() {
    if (!accepting_) return;
    acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (!accepting_) return;
      if (ec) {
        // E.g. out of file descriptors: keep serving the live sessions, try again shortly.
        spdlog::warn("core: accepting a connection failed ({}); sessions go on, retrying in 100 ms", ec.message());
        retry_timer_.expires_after(std::chrono::milliseconds(100));
        retry_timer_.async_wait([this](const boost::system::error_code& wait_error) {
          if (!wait_error) Accept();
        });
        return;
      }
      auto connection = std::make_shared<Connection>(std::move(socket), ++next_serial_, options_.limits,
                                                     options_.close_timeout);
      spdlog::debug("core: connection from {} accepted", connection->peer_address());
      pending_.emplace(connection->serial(), connection);
      connection->SetListener(this);
      connection->ArmDeadline(options_.handshake_timeout);
      connection->StartReading();
      Accept();
    });
  }

  void StopAccepting(const std::string& why) {
    if (!accepting_) return;
    accepting_ = false;
    boost::system::error_code ignored;
    acceptor_.close(ignored);
    retry_timer_.cancel();
    for (auto& [serial, connection] : std::map(pending_)) {
      spdlog::info("core: connection from {} closed before its handshake: {}", connection->peer_address(), why);
      connection->SetListener(nullptr);
      connection->Close();
    }
    pending_.clear();
  }

  std::shared_ptr<Connection> TakePending(Connection& connection) {
    auto it = pending_.find(connection.serial());
    if (it == pending_.end()) return nullptr;
    auto owned = std::move(it->second);
    pending_.erase(it);
    return owned;
  }

  void Drop(Connection& connection, const std::string& why, bool is_fault) {
    auto owned = TakePending(connection);
    connection.SetListener(nullptr);
    connection.Close();
    if (is_fault) {
      spdlog::warn("core: connection from {} {}; connection closed, no session affected", connection.peer_address(), why);
    } else {
      spdlog::info("core: connection from {} {}; no session affected", connection.peer_address(), why);
    }
  }

  void Place(std::shared_ptr<Connection> connection, wire::Role role, std::optional<std::string> name) {
    if (!connection) return;
    std::vector<SessionSlots> slots;
    slots.reserve(sessions_.size());
    for (const auto& session : sessions_) slots.push_back(session->slots());
    const Placement placement = PlaceConnection(role, name, slots);

    if (placement.kind == Placement::Kind::kReject) {
      const bool term = role != wire::Role::kExperiment;
      spdlog::warn("core: {} {} rejected: {}; the live peer keeps its place; {}connection closed, no session affected",
                   wire::RoleName(role), connection->peer_address(), placement.reason, term ? "kRLTerm sent, " : "");
      connection->SetListener(nullptr);
      if (term) {
        connection->SendTermAndClose();
      } else {
        connection->Close();
      }
      return;
    }
    std::shared_ptr<Session> session;
    if (placement.kind == Placement::Kind::kJoin) {
      for (const auto& s : sessions_) {
        if (s->id() == placement.session_id) session = s;
      }
    }
    if (!session) {
      session = std::make_shared<Session>(io_, ++next_session_id_, std::move(name), options_, *this);
      sessions_.push_back(session);
    }
    session->Join(std::move(connection), role);
  }

  void FinishIfDone() {
    if (finished_) return;
    const bool sessions_done = options_.sessions > 0 && sessions_ended_.load() >= options_.sessions;
    if (!(stopping_ || sessions_done) || !sessions_.empty()) return;
    if (sessions_done) StopAccepting("the core has served its sessions");
    finished_ = true;
    spdlog::info("core: done; {} session(s) served", sessions_ended_.load());
    if (options_.on_finished) options_.on_finished();
  }

  ServerOptions options_;
  asio::io_context io_;
  tcp::acceptor acceptor_;
  asio::steady_timer retry_timer_;
  std::uint16_t bound_port_ = 0;

  std::map<std::uint64_t, std::shared_ptr<Connection>> pending_;  // accepted, handshake not yet read
  std::vector<std::shared_ptr<Session>> sessions_;                 // forming and running, oldest first
  std::uint64_t next_serial_ = 0;
  std::uint64_t next_session_id_ = 0;
  std::atomic<int> sessions_started_{0};
  std::atomic<int> sessions_ended_{0};
  bool accepting_ = true;
  bool stopping_ = false;
  bool finished_ = false;
};

CoreServer::CoreServer(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
CoreServer::~CoreServer() = default;
std::uint16_t CoreServer::bound_port() const { return impl_->bound_port(); }
void CoreServer::Run() { impl_->Run(); }
void CoreServer::Stop() { impl_->Stop(); }
boost::asio::io_context& CoreServer::io_context() { return impl_->io(); }
int CoreServer::sessions_started() const { return impl_->sessions_started(); }
int CoreServer::sessions_ended() const { return impl_->sessions_ended(); }

}  // namespace rlbridge::net
