// Which session a freshly handshaken connection belongs to. Pure: no sockets, testable alone.
//
// The rule (documented for users in core_server.h):
//  1. A handshake payload "session=<name>" (UTF-8, no length prefix; what rlbridge clients send)
//     names the session. Connections with the same name form one session; the first one creates
//     it. Any other payload, including the empty one every reference codec sends, is anonymous.
//  2. Anonymous connections join the oldest anonymous session still forming that lacks their
//     role; if there is none they start a new one. So a second anonymous agent while a session
//     is forming starts (or joins) the next forming session instead of replacing the first.
//  3. A named connection whose session is already running, or already has a peer of that role,
//     is rejected: the live peer is never displaced.
// Names are compared byte for byte; a name is free again once its session has ended.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "codec/wire/codes.h"

namespace rlbridge::net {

inline constexpr std::string_view kSessionPrefix = "session=";

// The session name in a handshake payload, or std::nullopt for an anonymous connection.
std::optional<std::string> SessionNameFromHandshake(std::string_view payload);

// What the grouping needs to know about one existing session.
struct SessionSlots {
  std::uint64_t id = 0;
  std::optional<std::string> name;
  bool started = false;
  bool has_experiment = false, has_agent = false, has_environment = false;

  bool Has(wire::Role role) const;
};

struct Placement {
  enum class Kind : std::uint8_t { kJoin, kCreate, kReject };
  Kind kind = Kind::kCreate;
  std::uint64_t session_id = 0;  // kJoin / kReject: the session concerned
  std::string reason;            // kReject: why, e.g. "session 'a' already has an agent"
};

// `sessions` in creation order (oldest first).
Placement PlaceConnection(wire::Role role, const std::optional<std::string>& name,
                          std::span<const SessionSlots> sessions);

// A session name as it may appear in a log line or a file name: printable ASCII kept, the rest
// escaped (log) or replaced by '_' (file).
std::string PrintableName(std::string_view name);
std::string FileSafeName(std::string_view name);

}  // namespace rlbridge::net
