#include "codec/net/allow_list.h"

#include <array>
#include <charconv>
#include <stdexcept>

namespace rlbridge::net {
namespace {

namespace ip = boost::asio::ip;

// Both families as 16 bytes (IPv4 in its mapped form), so one masking routine serves both.
std::array<unsigned char, 16> Bytes(const ip::address& address) {
  if (address.is_v4()) return ip::make_address_v6(ip::v4_mapped, address.to_v4()).to_bytes();
  return address.to_v6().to_bytes();
}

ip::address Normalized(const ip::address& address) {
  if (address.is_v6() && address.to_v6().is_v4_mapped())
    return ip::make_address_v4(ip::v4_mapped, address.to_v6());
  return address;
}

bool SamePrefix(const ip::address& a, const ip::address& b, int prefix_length, bool v4) {
  const auto x = Bytes(a), y = Bytes(b);
  int bits = prefix_length + (v4 ? 96 : 0);  // a mapped IPv4 address starts with 96 fixed bits
  for (std::size_t i = 0; i < 16 && bits > 0; ++i, bits -= 8) {
    const unsigned char mask = bits >= 8 ? 0xFF : static_cast<unsigned char>(0xFF << (8 - bits));
    if ((x[i] & mask) != (y[i] & mask)) return false;
  }
  return true;
}

ip::address Masked(const ip::address& address, int prefix_length) {
  if (address.is_v4()) {
    const auto value = address.to_v4().to_uint();
    const auto mask = prefix_length == 0 ? 0u : ~0u << (32 - prefix_length);
    return ip::address_v4(value & mask);
  }
  auto bytes = address.to_v6().to_bytes();
  int bits = prefix_length;
  for (auto& byte : bytes) {
    const unsigned char mask = bits >= 8 ? 0xFF : bits <= 0 ? 0 : static_cast<unsigned char>(0xFF << (8 - bits));
    byte &= mask;
    bits -= 8;
  }
  return ip::address_v6(bytes);
}

}  // namespace

AllowList::Network AllowList::Parse(std::string_view text) {
  const auto fail = [&](std::string_view why) {
    return std::invalid_argument("--allow " + std::string(text) + ": " + std::string(why) +
                                 " (expected a network such as 10.1.0.0/16, 192.168.1.7, ::1 or fd00::/8)");
  };
  const auto slash = text.find('/');
  boost::system::error_code error;
  const ip::address address = Normalized(ip::make_address(std::string(text.substr(0, slash)), error));
  if (error) throw fail("not an IP address");
  const int max_length = address.is_v4() ? 32 : 128;
  int prefix_length = max_length;
  if (slash != std::string_view::npos) {
    const std::string_view digits = text.substr(slash + 1);
    const auto [end, status] = std::from_chars(digits.data(), digits.data() + digits.size(), prefix_length);
    if (digits.empty() || status != std::errc() || end != digits.data() + digits.size() || prefix_length < 0 ||
        prefix_length > max_length)
      throw fail("the prefix length must be 0 to " + std::to_string(max_length));
  }
  return {Masked(address, prefix_length), prefix_length};
}

AllowList AllowList::LoopbackOnly() { return FromNetworks({"127.0.0.0/8", "::1/128"}); }

AllowList AllowList::FromNetworks(const std::vector<std::string>& networks) {
  if (networks.empty()) return LoopbackOnly();
  AllowList list;
  for (const std::string& text : networks) list.networks_.push_back(Parse(text));
  return list;
}

bool AllowList::Allows(const ip::address& source) const {
  const ip::address address = Normalized(source);
  for (const Network& network : networks_)
    if (network.base.is_v4() == address.is_v4() &&
        SamePrefix(network.base, address, network.prefix_length, address.is_v4()))
      return true;
  return false;
}

std::string AllowList::ToString() const {
  std::string text;
  for (const Network& network : networks_) {
    if (!text.empty()) text += ", ";
    text += network.base.to_string() + "/" + std::to_string(network.prefix_length);
  }
  return text;
}

void RequireAllowListForBind(std::string_view command, const std::string& host, bool allow_given) {
  if (allow_given) return;
  boost::system::error_code error;
  const ip::address address = ip::make_address(host, error);
  if (!error && Normalized(address).is_loopback()) return;
  if (error && host == "localhost") return;
  throw std::invalid_argument(
      std::string(command) + " --host " + host +
      ": listening beyond loopback needs an allow-list of source networks, because RL-Glue has no "
      "authentication; add --allow NETWORK (repeatable, e.g. --allow 10.1.0.0/16), or --allow 0.0.0.0/0 "
      "to let every IPv4 source connect on purpose");
}

}  // namespace rlbridge::net
