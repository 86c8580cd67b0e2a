// Who may connect to a listening rlbridge command. RL-Glue has no authentication and the reference
// codecs cannot send a credential, so the source address is all a listener can judge by: every
// listener (`core`, `check`, the rlglue proxies) keeps an allow-list of source networks and refuses
// any other source at accept, before it reads a byte.
//
// Without --allow only loopback sources (127.0.0.0/8, ::1) are allowed; binding beyond loopback
// without an explicit --allow is refused (RequireAllowListForBind), so opening a core to a network
// is always a decision: `--allow 0.0.0.0/0` lets every IPv4 source in on purpose.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/ip/address.hpp>

namespace rlbridge::net {

class AllowList {
 public:
  // 127.0.0.0/8 and ::1/128.
  static AllowList LoopbackOnly();
  // Parses each of "10.1.0.0/16", "192.168.1.7" (= /32), "::1", "fd00::/8"; an empty list gives
  // LoopbackOnly(). Throws std::invalid_argument naming the text and the expected form.
  static AllowList FromNetworks(const std::vector<std::string>& networks);

  // IPv4-mapped IPv6 sources (::ffff:a.b.c.d, as a dual-stack socket reports them) are judged as
  // their IPv4 address.
  bool Allows(const boost::asio::ip::address& source) const;
  // "127.0.0.0/8, ::1/128", for the listening log line and refusals.
  std::string ToString() const;

 private:
  struct Network {
    boost::asio::ip::address base;  // already masked to the prefix
    int prefix_length;
  };
  static Network Parse(std::string_view text);
  std::vector<Network> networks_;
};

// Throws std::invalid_argument when `host` is not a loopback address and no --allow was given,
// with a message that says how to allow sources on purpose.
void RequireAllowListForBind(std::string_view command, const std::string& host, bool allow_given);

}  // namespace rlbridge::net
