#include "codec/client/errors.h"

namespace rlbridge::client {

std::string_view ErrorKindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kConnectFailed: return "connect failed";
    case ErrorKind::kPeerClosed: return "peer closed";
    case ErrorKind::kTimeout: return "timeout";
    case ErrorKind::kProtocol: return "protocol error";
    case ErrorKind::kUnexpectedReply: return "unexpected reply";
    case ErrorKind::kIo: return "i/o error";
    case ErrorKind::kStopped: return "stopped";
  }
  return "unknown";
}

}  // namespace rlbridge::client
