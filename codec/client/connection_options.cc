#include "codec/client/connection_options.h"

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace rlbridge::client {

ConnectionOptions ConnectionOptions::FromEnvironment() {
  ConnectionOptions options;
  if (const char* host = std::getenv("RLGLUE_HOST"); host != nullptr && *host != '\0') options.host = host;
  if (const char* port = std::getenv("RLGLUE_PORT"); port != nullptr && *port != '\0') {
    std::string_view text{port};
    unsigned value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || value == 0 || value > 65535) {
      throw std::invalid_argument("RLGLUE_PORT='" + std::string(text) + "' is not a TCP port (1-65535)");
    }
    options.port = static_cast<std::uint16_t>(value);
  }
  return options;
}

}  // namespace rlbridge::client
