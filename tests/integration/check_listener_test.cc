// `rlbridge check`'s listener as a port scanner or a stranger meets it: probes that close or send
// garbage, and a source outside --allow, are skipped, and the component that comes after them gets
// the whole battery. The checker is the real binary (tests/check/check_process.h).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/check/check_process.h"

namespace rlbridge::conformance::testing {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

// One connection to the checker from `source`, writing `bytes`, then closed.
void Probe(std::uint16_t port, const std::string& bytes, const std::string& source = "127.0.0.1") {
  asio::io_context io;
  tcp::socket socket(io);
  socket.open(tcp::v4());
  socket.bind(tcp::endpoint(asio::ip::make_address(source), 0));
  socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  if (!bytes.empty()) asio::write(socket, asio::buffer(bytes));
}

std::vector<std::string> ServeAgent(std::uint16_t port) {
  return {RLBRIDGE_BINARY, "serve-agent", "random", "--port", std::to_string(port)};
}

TEST(CheckListener, AProbeThatClosesAndOneThatSendsGarbageDoNotEndTheCheck) {
  const CheckRun run = RunCheck("agent", {"--accept-timeout", "30"}, [](std::uint16_t port) {
    Probe(port, "");
    Probe(port, "GET / HTTP/1.1\r\n\r\n");
    return ServeAgent(port);
  });
  ASSERT_TRUE(run.report.is_object()) << run.Table();
  EXPECT_EQ(run.Row("handshake")["result"], "PASS") << run.Table();
  EXPECT_EQ(run.exit_code, 0) << run.Table();
  EXPECT_THAT(run.checker_stderr, ::testing::HasSubstr("closed before sending an RL-Glue handshake"));
  EXPECT_THAT(run.checker_stderr, ::testing::HasSubstr("sent no RL-Glue handshake"));
}

TEST(CheckListener, ASourceOutsideAllowIsRefusedWithALogLineNamingItsAddress) {
  const std::array<char, 8> agent_handshake{0, 0, 0, 2, 0, 0, 0, 0};
  const CheckRun run = RunCheck("agent", {"--allow", "127.0.0.1/32"}, [&](std::uint16_t port) {
    Probe(port, std::string(agent_handshake.begin(), agent_handshake.end()), "127.0.0.2");
    return ServeAgent(port);
  });
  ASSERT_TRUE(run.report.is_object()) << run.Table();
  EXPECT_EQ(run.Row("handshake")["result"], "PASS") << run.Table();
  EXPECT_THAT(run.Row("handshake")["why"].get<std::string>(), ::testing::StartsWith("127.0.0.1:")) << run.Table();
  EXPECT_THAT(run.checker_stderr, ::testing::HasSubstr("refused a connection from 127.0.0.2:"));
}

TEST(CheckListener, ListeningBeyondLoopbackWithoutAllowIsRefused) {
  const CheckRun run = RunCheck("agent", {"--host", "0.0.0.0"}, ServeAgent);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.checker_stderr, ::testing::HasSubstr("--allow 0.0.0.0/0"));
}

}  // namespace
}  // namespace rlbridge::conformance::testing
