#include "tools/ui/ui_server.h"

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "tools/ui/access_token.h"
#include "tools/ui/embedded_assets.h"

namespace rlbridge::ui {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using asio::awaitable;
using asio::use_awaitable;
using boost::system::error_code;

constexpr auto kTickInterval = std::chrono::milliseconds(100);
constexpr auto kHttpIdleTimeout = std::chrono::seconds(30);
// A new connection must send its first request's header within this: one that sends nothing only
// holds a slot this long (a browser sends at once).
constexpr auto kFirstRequestDeadline = std::chrono::seconds(3);
constexpr std::string_view kTokenCookie = "rlbridge_token";

std::string_view View(beast::string_view text) { return {text.data(), text.size()}; }

std::string ErrorJson(const std::string& message) { return nlohmann::json{{"error", message}}.dump(); }

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string PercentDecoded(std::string_view text) {
  std::string decoded;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      decoded += ' ';
    } else if (text[i] == '%' && i + 2 < text.size() && HexValue(text[i + 1]) >= 0 && HexValue(text[i + 2]) >= 0) {
      decoded += static_cast<char>(HexValue(text[i + 1]) * 16 + HexValue(text[i + 2]));
      i += 2;
    } else {
      decoded += text[i];
    }
  }
  return decoded;
}

struct Target {
  std::string path;
  std::map<std::string, std::string> query;
};

Target ParseTarget(std::string_view target) {
  Target parsed;
  const std::size_t question = target.find('?');
  parsed.path = PercentDecoded(target.substr(0, question));
  if (question == std::string_view::npos) return parsed;
  std::string_view rest = target.substr(question + 1);
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const std::size_t equals = pair.find('=');
    parsed.query[PercentDecoded(pair.substr(0, equals))] =
        equals == std::string_view::npos ? std::string() : PercentDecoded(pair.substr(equals + 1));
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
  }
  return parsed;
}

std::optional<std::string_view> CookieValue(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const std::size_t semicolon = header.find(';');
    std::string_view pair = header.substr(0, semicolon);
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    if (pair.starts_with(name) && pair.size() > name.size() && pair[name.size()] == '=')
      return pair.substr(name.size() + 1);
    header = semicolon == std::string_view::npos ? std::string_view() : header.substr(semicolon + 1);
  }
  return std::nullopt;
}

// "127.0.0.1:8080" -> "127.0.0.1", "[::1]:8080" -> "::1".
std::string_view HostName(std::string_view host_header) {
  if (host_header.starts_with('[')) {
    const std::size_t close = host_header.find(']');
    return close == std::string_view::npos ? host_header : host_header.substr(1, close - 1);
  }
  return host_header.substr(0, host_header.find(':'));
}

using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

Response MakeResponse(const Request& request, unsigned status, std::string_view content_type, std::string body) {
  Response response{static_cast<http::status>(status), request.version()};
  response.set(http::field::server, "rlbridge-ui");
  response.set(http::field::content_type, beast::string_view(content_type.data(), content_type.size()));
  response.set(http::field::cache_control, "no-store");
  response.set("X-Content-Type-Options", "nosniff");
  response.keep_alive(request.keep_alive());
  response.body() = std::move(body);
  response.prepare_payload();
  return response;
}

}  // namespace

// One WebSocket client: its stream, its bounded queue and what it subscribes to. Lives on the
// server's thread; the reader and writer coroutines share it.
struct WebSocketClient {
  struct Outgoing {
    std::string text;
    std::string latest_of;  // a newer message of the same key replaces it ("frame:e1"); empty: none
  };

  WebSocketClient(tcp::socket socket, std::size_t max_queued)
      : stream(std::move(socket)), wake(stream.get_executor()), writer_done(stream.get_executor()), max_queued(max_queued) {}

  void Enqueue(const std::string& text, const std::string& latest_of = {}) {
    if (closed) return;
    if (!latest_of.empty())
      for (Outgoing& waiting : queue)
        if (waiting.latest_of == latest_of) {
          waiting.text = text;
          return;
        }
    if (queue.size() >= max_queued) {
      const auto unkeyed = std::find_if(queue.begin(), queue.end(), [](const Outgoing& o) { return o.latest_of.empty(); });
      if (latest_of.empty() || unkeyed == queue.end()) {
        ++dropped;
        return;
      }
      queue.erase(unkeyed);
      ++dropped;
    }
    queue.push_back({text, latest_of});
    wake.cancel();
  }

  websocket::stream<beast::tcp_stream> stream;
  asio::steady_timer wake;
  // A close the reader asks for is sent by the writer (Beast allows one write at a time), which
  // then ends and cancels writer_done.
  std::optional<websocket::close_reason> close_with;
  asio::steady_timer writer_done;
  bool writer_ended = false;
  std::deque<Outgoing> queue;
  std::set<std::string> subscriptions;
  std::size_t max_queued;
  std::uint64_t dropped = 0;
  bool closed = false;
};

class UiServer::Impl final : public Publisher {
 public:
  Impl(ServerOptions options, Backend& backend)
      : options_(std::move(options)), backend_(backend), acceptor_(io_), tick_timer_(io_) {
    if (!IsLoopbackHost(options_.host)) {
      if (!options_.token || options_.token->empty()) options_.token = NewAccessToken();
    }
    error_code error;
    const auto address = asio::ip::make_address(options_.host, error);
    if (error)
      throw std::runtime_error("--host '" + options_.host + "' is not an IP address (give e.g. 127.0.0.1 or 0.0.0.0)");
    const tcp::endpoint endpoint(address, options_.port);
    const std::string where = options_.host + ":" + std::to_string(options_.port);
    acceptor_.open(endpoint.protocol(), error);
    if (!error) acceptor_.set_option(asio::socket_base::reuse_address(true), error);
    if (!error) acceptor_.bind(endpoint, error);
    if (!error) acceptor_.listen(asio::socket_base::max_listen_connections, error);
    if (error) throw std::runtime_error("cannot listen on " + where + ": " + error.message());
  }

  ~Impl() override {
    io_.stop();
    clients_.clear();
  }

  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }

  std::string Url() const {
    const bool v6 = options_.host.find(':') != std::string::npos;
    std::string url = "http://" + (v6 ? "[" + options_.host + "]" : options_.host) + ":" + std::to_string(port()) + "/";
    if (options_.token) url += "?token=" + *options_.token;
    return url;
  }

  void Run(bool handle_signals) {
    std::optional<asio::signal_set> signals;
    if (handle_signals) {
      signals.emplace(io_, SIGINT, SIGTERM);
      signals->async_wait([this](const error_code& error, int) {
        if (!error) Stop();
      });
    }
    asio::co_spawn(io_, Accept(), asio::detached);
    asio::co_spawn(io_, TickLoop(), asio::detached);
    io_.run();
  }

  void Stop() { io_.stop(); }

  void Broadcast(const std::string& message, const std::string& latest_of) override {
    for (const auto& client : clients_) client->Enqueue(message, latest_of);
  }

  void SendFrame(const std::string& id, const std::string& message) override {
    const std::string key = "frame:" + id;
    for (const auto& client : clients_)
      if (client->subscriptions.contains(id)) client->Enqueue(message, key);
  }

 private:
  enum class Access { kGranted, kGrantedByQuery, kNoToken, kForeignOrigin, kForeignHost };

  Access Authorize(const Request& request, const Target& target) const {
    const std::string_view host = View(request[http::field::host]);
    if (const std::string_view origin = View(request[http::field::origin]); !origin.empty()) {
      if (origin != "http://" + std::string(host)) return Access::kForeignOrigin;
    }
    if (!options_.token) {
      // A loopback server answers only to loopback names, so a page that rebinds its own DNS name
      // to 127.0.0.1 cannot reach it.
      return IsLoopbackHost(HostName(host)) ? Access::kGranted : Access::kForeignHost;
    }
    if (const auto query = target.query.find("token"); query != target.query.end())
      return TokensEqual(query->second, *options_.token) ? Access::kGrantedByQuery : Access::kNoToken;
    const std::string_view authorization = View(request[http::field::authorization]);
    if (authorization.starts_with("Bearer "))
      return TokensEqual(authorization.substr(7), *options_.token) ? Access::kGranted : Access::kNoToken;
    if (const auto cookie = CookieValue(View(request[http::field::cookie]), kTokenCookie))
      return TokensEqual(*cookie, *options_.token) ? Access::kGranted : Access::kNoToken;
    return Access::kNoToken;
  }

  static std::optional<Response> Denial(const Request& request, Access access) {
    switch (access) {
      case Access::kGranted:
      case Access::kGrantedByQuery:
        return std::nullopt;
      case Access::kNoToken:
        return MakeResponse(request, 401, "application/json",
                            ErrorJson("this server needs its access token: open the URL it printed at start "
                                      "(...?token=...), or send Authorization: Bearer TOKEN"));
      case Access::kForeignOrigin:
        return MakeResponse(request, 403, "application/json",
                            ErrorJson("request from another site (Origin " + std::string(View(request[http::field::origin])) +
                                      ") refused; open the page from this server"));
      case Access::kForeignHost:
        return MakeResponse(request, 403, "application/json",
                            ErrorJson("Host '" + std::string(View(request[http::field::host])) +
                                      "' refused: this server listens on loopback only; use 127.0.0.1 or localhost"));
    }
    return std::nullopt;
  }

  Response Answer(const Request& request, const Target& target) {
    const bool get = request.method() == http::verb::get || request.method() == http::verb::head;
    if (target.path.starts_with("/api/")) {
      if (!get && request.method() != http::verb::post)
        return MakeResponse(request, 405, "application/json", ErrorJson("method not allowed; use GET or POST"));
      ApiRequest api{std::string(request.method_string()), target.path, target.query, request.body()};
      try {
        if (auto answer = backend_.HandleApi(api))
          return MakeResponse(request, answer->status, answer->content_type, std::move(answer->body));
        return MakeResponse(request, 404, "application/json", ErrorJson("no API path " + target.path + " (see API.md)"));
      } catch (const ApiError& e) {
        return MakeResponse(request, e.status(), "application/json", ErrorJson(e.what()));
      } catch (const std::exception& e) {
        spdlog::error("rlbridge ui: {} {} failed: {}", api.method, api.path, e.what());
        return MakeResponse(request, 500, "application/json", ErrorJson(e.what()));
      }
    }
    if (!get) return MakeResponse(request, 405, "application/json", ErrorJson("method not allowed; the page is GET only"));
    const std::string name = target.path == "/" ? "index.html" : target.path.substr(1);
    if (const EmbeddedAsset* asset = FindAsset(name))
      return MakeResponse(request, 200, ContentTypeFor(name), std::string(asset->Text()));
    return MakeResponse(request, 404, "application/json",
                        ErrorJson(EmbeddedAssets().empty() ? "this build has no page embedded (tools/ui/assets/ was empty)"
                                                           : "no file " + target.path));
  }

  awaitable<void> Accept() {
    for (;;) {
      error_code error;
      tcp::socket socket = co_await acceptor_.async_accept(asio::redirect_error(use_awaitable, error));
      if (error == asio::error::operation_aborted) co_return;
      if (error) {
        spdlog::warn("rlbridge ui: accept failed: {}", error.message());
        continue;
      }
      asio::co_spawn(io_, ServeConnection(std::move(socket)), asio::detached);
    }
  }

  awaitable<void> TickLoop() {
    for (;;) {
      tick_timer_.expires_after(kTickInterval);
      error_code error;
      co_await tick_timer_.async_wait(asio::redirect_error(use_awaitable, error));
      if (error) co_return;
      try {
        backend_.Tick(*this);
      } catch (const std::exception& e) {
        spdlog::error("rlbridge ui: live update failed: {}", e.what());
      }
    }
  }

  struct ConnectionCount {
    explicit ConnectionCount(std::size_t& count) : count(count) { ++count; }
    ~ConnectionCount() { --count; }
    std::size_t& count;
  };

  awaitable<void> ServeConnection(tcp::socket socket) {
    ConnectionCount counted(connections_);
    // Per source address beyond loopback (the page's own machine is not limited): one machine
    // on the network cannot take every slot.
    error_code peer_error;
    const auto peer = socket.remote_endpoint(peer_error).address();
    const bool limited_source = !peer_error && !peer.is_loopback();
    const std::string source = limited_source ? peer.to_string() : std::string();
    if (limited_source) ++per_source_[source];
    struct SourceCount {
      std::map<std::string, std::size_t>& counts;
      const std::string& source;
      ~SourceCount() {
        if (!source.empty() && --counts[source] == 0) counts.erase(source);
      }
    } source_counted{per_source_, source};
    beast::tcp_stream stream(std::move(socket));
    const bool source_over = limited_source && per_source_[source] > options_.limits.max_connections_per_source;
    if (connections_ > options_.limits.max_connections || source_over) {
      // Answered before reading anything, so idle connections over the limit hold nothing for long.
      Request minimal;
      minimal.version(11);
      Response response = MakeResponse(minimal, 503, "application/json",
                                       ErrorJson(source_over ? "too many connections from " + source + " (limit " +
                                                                   std::to_string(options_.limits.max_connections_per_source) +
                                                                   " per address); close other tabs"
                                                             : "too many connections (limit " +
                                                                   std::to_string(options_.limits.max_connections) +
                                                                   "); close other tabs"));
      response.keep_alive(false);
      stream.expires_after(std::chrono::seconds(5));
      error_code error;
      co_await http::async_write(stream, response, asio::redirect_error(use_awaitable, error));
      stream.socket().shutdown(tcp::socket::shutdown_send, error);
      co_return;
    }
    beast::flat_buffer buffer;
    for (bool first = true;; first = false) {
      http::request_parser<http::string_body> parser;
      parser.header_limit(static_cast<std::uint32_t>(options_.limits.max_header_bytes));
      parser.body_limit(options_.limits.max_body_bytes);
      stream.expires_after(first ? kFirstRequestDeadline : kHttpIdleTimeout);
      error_code error;
      co_await http::async_read(stream, buffer, parser, asio::redirect_error(use_awaitable, error));
      if (error == http::error::end_of_stream || error == asio::error::operation_aborted ||
          error == beast::error::timeout || error == asio::error::connection_reset)
        break;
      if (error) {
        unsigned status = 400;
        std::string message = "malformed HTTP request: " + error.message();
        if (error == http::error::body_limit) {
          status = 413;
          message = "request body over " + std::to_string(options_.limits.max_body_bytes) + " bytes refused";
        } else if (error == http::error::header_limit) {
          status = 431;
          message = "request header over " + std::to_string(options_.limits.max_header_bytes) + " bytes refused";
        }
        Request minimal;
        minimal.version(11);
        Response response = MakeResponse(minimal, status, "application/json", ErrorJson(message));
        response.keep_alive(false);
        co_await http::async_write(stream, response, asio::redirect_error(use_awaitable, error));
        break;
      }
      Request request = parser.release();
      const Target target = ParseTarget(View(request.target()));
      std::optional<Response> response;
      const Access access = Authorize(request, target);
      if (auto denial = Denial(request, access)) {
        response = std::move(denial);
      } else if (websocket::is_upgrade(request)) {
        if (target.path == "/ws" && websockets_ >= options_.limits.max_websockets) {
          // WebSockets stay long; capped below max_connections, so pages and API calls always get in.
          response = MakeResponse(request, 503, "application/json",
                                  ErrorJson("too many live pages (limit " + std::to_string(options_.limits.max_websockets) +
                                            " WebSocket connections); close other tabs"));
          response->keep_alive(false);
        } else if (target.path == "/ws") {
          ConnectionCount live(websockets_);
          co_await ServeWebSocket(stream.release_socket(), std::move(request));
          co_return;
        } else {
          response = MakeResponse(request, 404, "application/json", ErrorJson("the WebSocket is at /ws"));
        }
      } else {
        response = Answer(request, target);
        if (request.method() == http::verb::head) {  // the GET's headers, no body
          const std::size_t length = response->body().size();
          response->body().clear();
          response->content_length(length);
        }
        if (access == Access::kGrantedByQuery)
          response->set(http::field::set_cookie,
                        std::string(kTokenCookie) + "=" + *options_.token + "; Path=/; HttpOnly; SameSite=Strict");
      }
      co_await http::async_write(stream, *response, asio::redirect_error(use_awaitable, error));
      if (error || !response->keep_alive()) break;
    }
    error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  awaitable<void> ServeWebSocket(tcp::socket socket, Request request) {
    auto client = std::make_shared<WebSocketClient>(std::move(socket), options_.limits.max_queued_messages);
    client->stream.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    // The limit is checked here as a message arrives in pieces, not by Beast's read_message_max:
    // Beast closes an oversized message with a bare 1009 (and a full read buffer fails the stream),
    // while this closes it with 1009 and its reason (API.md). The buffer never holds more than the
    // limit plus one piece, whatever a frame header claims.
    client->stream.read_message_max(std::numeric_limits<std::size_t>::max());
    error_code error;
    co_await client->stream.async_accept(request, asio::redirect_error(use_awaitable, error));
    if (error) co_return;
    clients_.insert(client);
    for (const std::string& message : backend_.Greeting()) client->Enqueue(message);
    asio::co_spawn(io_, WriteQueue(client), asio::detached);

    constexpr std::size_t kReadPiece = 4096;
    const std::size_t limit = options_.limits.max_websocket_message_bytes;
    beast::flat_buffer buffer;
    for (;;) {
      co_await client->stream.async_read_some(buffer, kReadPiece, asio::redirect_error(use_awaitable, error));
      if (error) break;  // closed or timed out
      if (buffer.size() > limit) {
        client->close_with = websocket::close_reason(websocket::close_code::too_big,
                                                     "message too big: at most " + std::to_string(limit) + " bytes");
        client->wake.cancel();
        if (!client->writer_ended) {
          client->writer_done.expires_at(asio::steady_timer::time_point::max());
          co_await client->writer_done.async_wait(asio::redirect_error(use_awaitable, error));
        }
        break;
      }
      if (!client->stream.is_message_done()) continue;
      const std::string text = beast::buffers_to_string(buffer.data());
      buffer.consume(buffer.size());
      HandleClientMessage(*client, text);
    }
    client->closed = true;
    client->wake.cancel();
    for (const std::string& id : client->subscriptions) Unwatch(id);
    client->subscriptions.clear();
    clients_.erase(client);
  }

  awaitable<void> WriteQueue(std::shared_ptr<WebSocketClient> client) {
    while (!client->closed) {
      error_code error;
      if (client->close_with) {
        co_await client->stream.async_close(*client->close_with, asio::redirect_error(use_awaitable, error));
        break;
      }
      if (client->queue.empty()) {
        client->wake.expires_at(asio::steady_timer::time_point::max());
        co_await client->wake.async_wait(asio::redirect_error(use_awaitable, error));
        continue;
      }
      const std::string text = std::move(client->queue.front().text);
      client->queue.pop_front();
      client->stream.text(true);
      co_await client->stream.async_write(asio::buffer(text), asio::redirect_error(use_awaitable, error));
      if (error) {
        client->closed = true;
        break;
      }
    }
    client->writer_ended = true;
    client->writer_done.cancel();
  }

  void HandleClientMessage(WebSocketClient& client, const std::string& text) {
    const auto reply_error = [&](const std::string& message) {
      client.Enqueue(nlohmann::json{{"type", "error"}, {"message", message}}.dump());
    };
    const nlohmann::json message = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (message.is_discarded() || !message.is_object())
      return reply_error("not a JSON object; send {\"type\":\"subscribe\",\"id\":\"e1\"}");
    for (const auto& [key, value] : message.items())
      if (key != "type" && key != "id") return reply_error("unknown field '" + key + "' (known: type, id)");
    if (!message.contains("type") || !message["type"].is_string())
      return reply_error("field 'type' must be a string: subscribe or unsubscribe");
    const std::string type = message["type"];
    if (type != "subscribe" && type != "unsubscribe")
      return reply_error("unknown message type '" + type + "' (known: subscribe, unsubscribe)");
    if (!message.contains("id") || !message["id"].is_string()) return reply_error("field 'id' must be a string");
    const std::string id = message["id"];
    if (type == "unsubscribe") {
      if (client.subscriptions.erase(id)) Unwatch(id);
      return;
    }
    try {
      const std::vector<std::string> first = backend_.Subscribed(id);
      if (client.subscriptions.insert(id).second && ++watchers_[id] == 1) backend_.SetWatched(id, true);
      for (const std::string& reply : first) client.Enqueue(reply);
    } catch (const ApiError& e) {
      reply_error(e.what());
    }
  }

  void Unwatch(const std::string& id) {
    if (--watchers_[id] == 0) {
      watchers_.erase(id);
      backend_.SetWatched(id, false);
    }
  }

  ServerOptions options_;
  Backend& backend_;
  std::size_t connections_ = 0;  // before io_: coroutine frames destroyed with io_ still count down
  std::size_t websockets_ = 0;
  std::map<std::string, std::size_t> per_source_;  // open connections per non-loopback address
  asio::io_context io_;
  tcp::acceptor acceptor_;
  asio::steady_timer tick_timer_;
  std::set<std::shared_ptr<WebSocketClient>> clients_;
  std::map<std::string, int> watchers_;
};

UiServer::UiServer(ServerOptions options, Backend& backend)
    : impl_(std::make_unique<Impl>(std::move(options), backend)) {}
UiServer::~UiServer() = default;
std::uint16_t UiServer::port() const { return impl_->port(); }
std::string UiServer::Url() const { return impl_->Url(); }
void UiServer::Run(bool handle_signals) { impl_->Run(handle_signals); }
void UiServer::Stop() { impl_->Stop(); }

}  // namespace rlbridge::ui
