#include "codec/net/frame_text.h"

#include <charconv>
#include <cstdio>
#include <type_traits>

#include "codec/wire/frame_decoder.h"
#include "codec/wire/messages.h"
#include "codec/wire/parse.h"

namespace rlbridge::net {
namespace {

// Long arrays are shortened in the text; payload_hex always has every byte.
constexpr std::size_t kShownElements = 16;

void AppendDouble(std::string& out, double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string_view text(buffer, ec == std::errc{} ? static_cast<std::size_t>(end - buffer) : 0);
  out.append(text);
  // Python's repr, which the reference transcripts use, always shows a float as a float.
  if (text.find_first_of(".eni") == std::string_view::npos) out.append(".0");
}

void AppendQuoted(std::string& out, std::string_view bytes) {
  out.push_back('\'');
  for (unsigned char c : bytes) {
    if (c >= 0x20 && c < 0x7f && c != '\'' && c != '\\') {
      out.push_back(static_cast<char>(c));
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out.append(escaped);
    }
  }
  out.push_back('\'');
}

template <class T, class AppendOne>
void AppendList(std::string& out, const std::vector<T>& values, AppendOne append_one) {
  out.push_back('[');
  for (std::size_t i = 0; i < values.size() && i < kShownElements; ++i) {
    if (i) out.append(", ");
    append_one(values[i]);
  }
  if (values.size() > kShownElements) out.append(", ... (").append(std::to_string(values.size())).append(")");
  out.push_back(']');
}

void AppendAbstractType(std::string& out, const wire::AbstractType& value) {
  out.append("adt{ints=");
  AppendList(out, value.ints, [&](std::int32_t v) { out.append(std::to_string(v)); });
  out.append(" doubles=");
  AppendList(out, value.doubles, [&](double v) { AppendDouble(out, v); });
  out.append(" chars=");
  if (value.chars.size() > 4 * kShownElements) {
    AppendQuoted(out, std::string_view(value.chars).substr(0, 4 * kShownElements));
    out.append("...(").append(std::to_string(value.chars.size())).append(")");
  } else {
    AppendQuoted(out, value.chars);
  }
  out.push_back('}');
}

void AppendString(std::string& out, const std::string& text) {
  out.append("str(").append(std::to_string(text.size())).append(")=");
  AppendQuoted(out, text.size() > 256 ? std::string_view(text).substr(0, 256) : std::string_view(text));
  if (text.size() > 256) out.append("...");
}

// Every message's fields appear in wire order: terminal, reward, observation, action, or one
// scalar, or one string.
template <class M>
std::string FieldsText(const M& m) {
  std::string out;
  auto next = [&]() -> std::string& {
    if (!out.empty()) out.push_back(' ');
    return out;
  };
  if constexpr (requires { m.terminal; }) next().append("i32=").append(std::to_string(m.terminal));
  if constexpr (requires { m.reward; }) AppendDouble(next().append("f64="), m.reward);
  if constexpr (requires { m.total_reward; }) AppendDouble(next().append("f64="), m.total_reward);
  if constexpr (requires { m.num_steps; }) next().append("i32=").append(std::to_string(m.num_steps));
  if constexpr (requires { m.num_episodes; }) next().append("i32=").append(std::to_string(m.num_episodes));
  if constexpr (requires { m.max_steps; }) next().append("u32=").append(std::to_string(m.max_steps));
  if constexpr (requires { m.observation; }) AppendAbstractType(next(), m.observation);
  if constexpr (requires { m.action; }) AppendAbstractType(next(), m.action);
  if constexpr (requires { m.task_spec; }) AppendString(next(), m.task_spec);
  if constexpr (requires { m.text; }) AppendString(next(), m.text);
  if constexpr (requires { m.payload; }) {
    if (!m.payload.empty()) next().append("ignored(").append(std::to_string(m.payload.size())).append(" bytes)");
  }
  return out;
}

template <class Stream>
std::string ParseAndDescribe(const wire::Frame& frame, const wire::Limits& limits) {
  Stream message;
  if (auto error = wire::Parse(frame, limits, message)) {
    if (error->kind == wire::ErrorKind::kUnknownCode || error->kind == wire::ErrorKind::kUnexpectedCode) {
      return "unparsed(" + std::to_string(frame.payload.size()) + " bytes)";
    }
    return "undecodable(" + std::string(wire::ErrorKindName(error->kind)) + ": " + error->field + ")";
  }
  return std::visit([](const auto& m) { return FieldsText(m); }, message);
}

}  // namespace

std::string_view DirectionName(Direction direction) {
  return direction == Direction::kClientToCore ? "client->core" : "core->client";
}

std::string TranscriptCodeName(bool handshake, std::int32_t code) {
  if (handshake) {
    if (wire::RoleFromConnectionCode(code)) return std::string(*wire::CodeName(code));
    return "UNKNOWN_CONNECTION_TYPE";
  }
  if (auto name = wire::CodeName(code)) return std::string(*name);
  return "UNKNOWN";
}

std::string DecodePayloadText(wire::Role role, Direction direction, bool handshake, std::int32_t code,
                              std::span<const std::uint8_t> payload, const wire::Limits& limits) {
  const wire::Frame frame{.code = code, .payload = payload, .offset = 0};
  if (handshake) {
    if (payload.empty()) return {};
    std::string out;
    AppendQuoted(out, std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size()));
    return out;
  }
  const bool to_core = direction == Direction::kClientToCore;
  switch (role) {
    case wire::Role::kAgent:
      return to_core ? ParseAndDescribe<wire::AgentReply>(frame, limits) : ParseAndDescribe<wire::AgentRequest>(frame, limits);
    case wire::Role::kEnvironment:
      return to_core ? ParseAndDescribe<wire::EnvReply>(frame, limits) : ParseAndDescribe<wire::EnvRequest>(frame, limits);
    case wire::Role::kExperiment:
      return to_core ? ParseAndDescribe<wire::ExperimentRequest>(frame, limits)
                     : ParseAndDescribe<wire::ExperimentReply>(frame, limits);
  }
  return {};
}

std::string HexBytes(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 0xf]);
  }
  return out;
}

}  // namespace rlbridge::net
