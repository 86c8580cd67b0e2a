#include "proxies/peer_acceptor.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "codec/wire/parse.h"

namespace rlbridge::proxies {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kReadChunk = 64 * 1024;
// Connections waiting for their handshake at once; beyond this the oldest is dropped, so a flood of
// silent connections cannot exhaust descriptors while the real peer is still to come.
constexpr std::size_t kMaxCandidates = 32;

struct Candidate {
  Candidate(asio::io_context& io, const wire::Limits& limits) : socket(io), frames(limits) {}
  tcp::socket socket;
  wire::FrameDecoder frames;
  std::string address;
};

int PollTimeout(const std::optional<Clock::time_point>& give_up_at) {
  if (!give_up_at) return -1;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*give_up_at - Clock::now()).count();
  return static_cast<int>(std::clamp<std::int64_t>(left, 0, 1 << 30));
}

}  // namespace

std::string EndpointText(const tcp::endpoint& endpoint) {
  asio::ip::address address = endpoint.address();
  if (address.is_v6() && address.to_v6().is_v4_mapped())
    address = asio::ip::make_address_v4(asio::ip::v4_mapped, address.to_v6());
  return address.to_string() + ":" + std::to_string(endpoint.port());
}

std::optional<AcceptedPeer> AcceptHandshakingPeer(tcp::acceptor& acceptor, const AcceptOptions& options) {
  auto& io = static_cast<asio::io_context&>(acceptor.get_executor().context());
  std::vector<std::unique_ptr<Candidate>> candidates;
  std::vector<pollfd> entries;
  const auto drop = [&](std::size_t index, const std::string& why) {
    spdlog::info("{}: connection from {} {}; still waiting for the peer", options.listener_name,
                 candidates[index]->address, why);
    boost::system::error_code ignored;
    candidates[index]->socket.close(ignored);
    candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(index));
  };

  for (;;) {
    entries.assign(1, pollfd{.fd = acceptor.native_handle(), .events = POLLIN, .revents = 0});
    for (const auto& candidate : candidates)
      entries.push_back(pollfd{.fd = candidate->socket.native_handle(), .events = POLLIN, .revents = 0});
    const int ready = ::poll(entries.data(), entries.size(), PollTimeout(options.give_up_at));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw std::runtime_error(options.listener_name + ": waiting for connections failed: " + std::strerror(errno));
    if (ready == 0) {
      for (const auto& candidate : candidates)
        spdlog::info("{}: connection from {} sent no RL-Glue handshake before the accept timeout; closed it",
                     options.listener_name, candidate->address);
      return std::nullopt;
    }

    // Candidates first (from the back, so erasing keeps the indices of those not yet looked at).
    for (std::size_t i = candidates.size(); i-- > 0;) {
      if (entries[i + 1].revents == 0) continue;
      Candidate& candidate = *candidates[i];
      const std::span<std::uint8_t> space = candidate.frames.Prepare(kReadChunk);
      boost::system::error_code error;
      const std::size_t received = candidate.socket.read_some(asio::buffer(space.data(), space.size()), error);
      candidate.frames.Commit(error ? 0 : received);
      if (error) {
        drop(i, error == asio::error::eof ? "closed before sending an RL-Glue handshake"
                                          : "failed before its RL-Glue handshake (" + error.message() + ")");
        continue;
      }
      const std::optional<wire::Frame> frame = candidate.frames.Next();
      if (!frame) {
        if (candidate.frames.failed())
          drop(i, "sent no RL-Glue handshake (" + candidate.frames.error().Describe() + ")");
        continue;
      }
      wire::Connect handshake;
      if (auto parse_error = wire::Parse(*frame, options.limits, handshake)) {
        drop(i, "sent no RL-Glue handshake (" + parse_error->Describe() + ")");
        continue;
      }
      AcceptedPeer peer(io, options.limits);
      peer.socket = std::move(candidate.socket);
      peer.frames = std::move(candidate.frames);
      peer.handshake = std::move(handshake);
      peer.address = std::move(candidate.address);
      peer.socket.set_option(tcp::no_delay(true), error);
      return peer;  // the other candidates close with `candidates`
    }

    if (entries[0].revents == 0) continue;
    auto candidate = std::make_unique<Candidate>(io, options.limits);
    boost::system::error_code error;
    acceptor.accept(candidate->socket, error);
    if (error == asio::error::connection_aborted || error == asio::error::would_block) continue;
    if (error)
      throw std::runtime_error(options.listener_name + ": accepting a connection failed: " + error.message());
    const tcp::endpoint remote = candidate->socket.remote_endpoint(error);
    if (error) continue;  // already reset by the other side
    candidate->address = EndpointText(remote);
    if (!options.allow.Allows(remote.address())) {
      spdlog::warn("{}: refused a connection from {}: not in the allowed source networks ({}); {} admits it",
                   options.listener_name, candidate->address, options.allow.ToString(), options.allow_flag);
      candidate->socket.close(error);
      continue;
    }
    spdlog::debug("{}: connection from {}, waiting for its handshake", options.listener_name, candidate->address);
    candidates.push_back(std::move(candidate));
    if (candidates.size() > kMaxCandidates) drop(0, "was the oldest of too many connections without a handshake");
  }
}

}  // namespace rlbridge::proxies
