#include "codec/net/allow_list.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace rlbridge::net {
namespace {

namespace ip = boost::asio::ip;

TEST(AllowList, LoopbackOnlyAllowsTheWholeLoopbackRangeAndNothingElse) {
  const AllowList list = AllowList::LoopbackOnly();
  EXPECT_TRUE(list.Allows(ip::make_address("127.0.0.1")));
  EXPECT_TRUE(list.Allows(ip::make_address("127.0.0.2")));
  EXPECT_TRUE(list.Allows(ip::make_address("::1")));
  EXPECT_FALSE(list.Allows(ip::make_address("10.0.0.1")));
  EXPECT_FALSE(list.Allows(ip::make_address("::2")));
}

TEST(AllowList, EmptyNetworksMeanLoopbackOnly) {
  EXPECT_EQ(AllowList::FromNetworks({}).ToString(), AllowList::LoopbackOnly().ToString());
}

TEST(AllowList, PrefixMatchesOnlyItsNetwork) {
  const AllowList list = AllowList::FromNetworks({"10.1.0.0/16"});
  EXPECT_TRUE(list.Allows(ip::make_address("10.1.255.7")));
  EXPECT_FALSE(list.Allows(ip::make_address("10.2.0.1")));
  EXPECT_FALSE(list.Allows(ip::make_address("127.0.0.1"))) << "an explicit list replaces the loopback default";
}

TEST(AllowList, BareAddressIsOneHost) {
  const AllowList list = AllowList::FromNetworks({"127.0.0.1"});
  EXPECT_TRUE(list.Allows(ip::make_address("127.0.0.1")));
  EXPECT_FALSE(list.Allows(ip::make_address("127.0.0.2")));
  EXPECT_EQ(list.ToString(), "127.0.0.1/32");
}

TEST(AllowList, HostBitsAreMaskedAndNonByteAlignedPrefixesWork) {
  const AllowList list = AllowList::FromNetworks({"192.168.1.77/27"});
  EXPECT_EQ(list.ToString(), "192.168.1.64/27");
  EXPECT_TRUE(list.Allows(ip::make_address("192.168.1.95")));
  EXPECT_FALSE(list.Allows(ip::make_address("192.168.1.96")));
}

TEST(AllowList, ZeroPrefixAllowsEveryIpv4Source) {
  const AllowList list = AllowList::FromNetworks({"0.0.0.0/0"});
  EXPECT_TRUE(list.Allows(ip::make_address("203.0.113.9")));
  EXPECT_FALSE(list.Allows(ip::make_address("2001:db8::1"))) << "IPv4 networks do not admit IPv6 sources";
}

TEST(AllowList, MappedIpv4SourcesAreJudgedAsIpv4) {
  const AllowList list = AllowList::FromNetworks({"10.0.0.0/8"});
  EXPECT_TRUE(list.Allows(ip::make_address("::ffff:10.9.8.7")));
  EXPECT_TRUE(AllowList::LoopbackOnly().Allows(ip::make_address("::ffff:127.0.0.1")));
}

// A network written in its IPv4-mapped form is the IPv4 network it names: both an IPv4 source and
// the mapped form a dual-stack socket reports for it are admitted, and it prints as IPv4.
TEST(AllowList, MappedIpv4NetworksAreIpv4Networks) {
  const AllowList host = AllowList::FromNetworks({"::ffff:127.0.0.1"});
  EXPECT_EQ(host.ToString(), "127.0.0.1/32");
  EXPECT_TRUE(host.Allows(ip::make_address("127.0.0.1")));
  EXPECT_TRUE(host.Allows(ip::make_address("::ffff:127.0.0.1")));
  EXPECT_FALSE(host.Allows(ip::make_address("127.0.0.2")));
}

TEST(AllowList, Ipv6Prefixes) {
  const AllowList list = AllowList::FromNetworks({"fd00::/8"});
  EXPECT_TRUE(list.Allows(ip::make_address("fd12:3456::1")));
  EXPECT_FALSE(list.Allows(ip::make_address("fe80::1")));
}

TEST(AllowList, MalformedNetworksAreRejectedWithTheTextAndTheExpectedForm) {
  for (const char* bad : {"10.1.0.0/33", "10.1.0.0/", "10.1.0.0/x", "banana", "::1/129", "10.0.0.0/-1"}) {
    try {
      AllowList::FromNetworks({bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(bad), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("expected a network"), std::string::npos) << error.what();
    }
  }
}

TEST(AllowList, BindingBeyondLoopbackNeedsAnExplicitAllowList) {
  EXPECT_NO_THROW(RequireAllowListForBind("rlbridge core", "127.0.0.1", false));
  EXPECT_NO_THROW(RequireAllowListForBind("rlbridge core", "::1", false));
  EXPECT_NO_THROW(RequireAllowListForBind("rlbridge core", "localhost", false));
  EXPECT_NO_THROW(RequireAllowListForBind("rlbridge core", "0.0.0.0", true));
  try {
    RequireAllowListForBind("rlbridge core", "0.0.0.0", false);
    ADD_FAILURE() << "0.0.0.0 without --allow was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("--allow 0.0.0.0/0"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace rlbridge::net
