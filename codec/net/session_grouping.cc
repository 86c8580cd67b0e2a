#include "codec/net/session_grouping.h"

#include <cstdio>

namespace rlbridge::net {

std::optional<std::string> SessionNameFromHandshake(std::string_view payload) {
  if (!payload.starts_with(kSessionPrefix)) return std::nullopt;
  payload.remove_prefix(kSessionPrefix.size());
  if (payload.empty()) return std::nullopt;  // "session=" names nothing: anonymous
  return std::string(payload);
}

bool SessionSlots::Has(wire::Role role) const {
  switch (role) {
    case wire::Role::kExperiment: return has_experiment;
    case wire::Role::kAgent: return has_agent;
    case wire::Role::kEnvironment: return has_environment;
  }
  return false;
}

Placement PlaceConnection(wire::Role role, const std::optional<std::string>& name,
                          std::span<const SessionSlots> sessions) {
  if (name) {
    for (const auto& session : sessions) {
      if (session.name != name) continue;
      const std::string label = "session '" + PrintableName(*name) + "'";
      if (session.started) {
        return {Placement::Kind::kReject, session.id, label + " is already running"};
      }
      if (session.Has(role)) {
        return {Placement::Kind::kReject, session.id,
                label + " already has an " + std::string(wire::RoleName(role))};
      }
      return {Placement::Kind::kJoin, session.id, {}};
    }
    return {Placement::Kind::kCreate, 0, {}};
  }
  for (const auto& session : sessions) {
    if (!session.name && !session.started && !session.Has(role)) return {Placement::Kind::kJoin, session.id, {}};
  }
  return {Placement::Kind::kCreate, 0, {}};
}

std::string PrintableName(std::string_view name) {
  std::string out;
  for (unsigned char c : name) {
    if (c >= 0x20 && c < 0x7f && c != '\'' && c != '\\') {
      out.push_back(static_cast<char>(c));
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out.append(escaped);
    }
  }
  return out;
}

std::string FileSafeName(std::string_view name) {
  std::string out;
  for (unsigned char c : name.substr(0, 64)) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || c == '.';
    out.push_back(safe ? static_cast<char>(c) : '_');
  }
  return out;
}

}  // namespace rlbridge::net
