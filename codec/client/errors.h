// What can go wrong for an RL-Glue client, as one exception type with a kind a caller can branch
// on (retry a connect, report a protocol fault, stop on a closed core) and a one-line message.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rlbridge::client {

enum class ErrorKind : std::uint8_t {
  kConnectFailed,    // no core answered within the bounded wait
  kPeerClosed,       // the core closed the connection (EOF) where a frame was expected
  kTimeout,          // no reply within ConnectionOptions::reply_timeout
  kProtocol,         // the bytes from the core do not decode (wire::Error)
  kUnexpectedReply,  // a well-formed reply with another code than the request's
  kIo,               // a socket error other than EOF (reset, broken pipe, ...)
  kStopped,          // ConnectionOptions::stop_requested said stop while we waited for a frame
};

std::string_view ErrorKindName(ErrorKind kind);

class ClientError : public std::runtime_error {
 public:
  ClientError(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace rlbridge::client
