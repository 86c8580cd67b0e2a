#include "tests/ui/ui_client.h"

#include <utility>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace rlbridge::ui::testing {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

HttpReply Http(std::uint16_t port, const std::string& method, const std::string& target, const std::string& body,
               const std::map<std::string, std::string>& headers) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(30));
  stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> request{http::string_to_verb(method), target, 11};
  request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  for (const auto& [name, value] : headers) request.set(name, value);
  request.body() = body;
  request.prepare_payload();
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  if (method == "HEAD") parser.skip(true);  // a HEAD answer has headers only
  parser.body_limit(1u << 30);
  http::read(stream, buffer, parser);
  HttpReply reply;
  reply.status = parser.get().result_int();
  for (const auto& field : parser.get()) {
    std::string name(field.name_string());
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    reply.headers[name] = std::string(field.value());
  }
  reply.body = parser.get().body();
  beast::error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
  return reply;
}

struct WebSocket::Impl {
  asio::io_context io;
  websocket::stream<beast::tcp_stream> stream{io};
  beast::flat_buffer buffer;
};

WebSocket::WebSocket(std::uint16_t port, const std::string& target) : impl_(std::make_unique<Impl>()) {
  beast::get_lowest_layer(impl_->stream).expires_after(std::chrono::seconds(30));
  beast::get_lowest_layer(impl_->stream).connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  impl_->stream.handshake("127.0.0.1:" + std::to_string(port), target);
  impl_->stream.text(true);
}

WebSocket::~WebSocket() {
  beast::error_code ignored;
  beast::get_lowest_layer(impl_->stream).socket().close(ignored);
}

void WebSocket::Send(const std::string& text) {
  beast::get_lowest_layer(impl_->stream).expires_after(std::chrono::seconds(30));
  impl_->stream.write(asio::buffer(text));
}

bool WebSocket::TrySend(const std::string& text) {
  beast::get_lowest_layer(impl_->stream).expires_after(std::chrono::seconds(30));
  beast::error_code error;
  impl_->stream.write(asio::buffer(text), error);
  return !error;
}

std::optional<std::string> WebSocket::Read(std::chrono::milliseconds wait) {
  // Beast's timeouts act on async operations only, so run one with a deadline.
  beast::get_lowest_layer(impl_->stream).expires_after(wait);
  beast::error_code error;
  bool done = false;
  impl_->stream.async_read(impl_->buffer, [&](beast::error_code e, std::size_t) {
    error = e;
    done = true;
  });
  impl_->io.restart();
  while (!done && impl_->io.run_one() > 0) {
  }
  if (error) return std::nullopt;
  std::string text = beast::buffers_to_string(impl_->buffer.data());
  impl_->buffer.consume(impl_->buffer.size());
  return text;
}

std::optional<nlohmann::json> WebSocket::ReadUntil(const std::function<bool(const nlohmann::json&)>& match,
                                                   std::chrono::milliseconds wait) {
  while (auto text = Read(wait)) {
    nlohmann::json message = nlohmann::json::parse(*text, nullptr, false);
    if (match(message)) return message;
  }
  return std::nullopt;
}

int WebSocket::close_code() const { return impl_->stream.reason().code; }
std::string WebSocket::close_reason() const { return std::string(impl_->stream.reason().reason.c_str()); }

}  // namespace rlbridge::ui::testing
