#include "codec/wire/format.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <span>
#include <string_view>
#include <type_traits>

#include "codec/wire/layout.h"

namespace rlbridge::wire {
namespace {

void AppendDouble(std::string& out, double value) {
  char text[32];
  // Shortest text that reads back as the same double: what was on the wire, no more, no less.
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

// Quoted, with anything that is not printable ASCII escaped, so a line stays one line.
void AppendQuoted(std::string& out, std::string_view bytes, std::size_t max_text) {
  const std::size_t shown = std::min(bytes.size(), max_text);
  // Like Python's repr: double quotes when that spares escaping an apostrophe.
  const std::string_view visible = bytes.substr(0, shown);
  const char quote = visible.find('\'') != std::string_view::npos && visible.find('"') == std::string_view::npos ? '"' : '\'';
  out.push_back(quote);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == static_cast<unsigned char>(quote) || c == '\\') {
      out.push_back('\\');
      out.push_back(static_cast<char>(c));
    } else if (c >= 0x20 && c < 0x7F) {
      out.push_back(static_cast<char>(c));
    } else {
      char escape[5];
      std::snprintf(escape, sizeof escape, "\\x%02x", c);
      out.append(escape);
    }
  }
  if (shown < bytes.size()) out.append("...");
  out.push_back(quote);
  if (shown < bytes.size()) out.append("(").append(std::to_string(bytes.size())).append(" bytes)");
}

template <class T>
void AppendArray(std::string& out, std::string_view name, std::span<const T> items, std::size_t max_items) {
  out.append(name).append("=[");
  const std::size_t shown = std::min(items.size(), max_items);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out.push_back(',');
    if constexpr (std::is_same_v<T, double>) {
      AppendDouble(out, items[i]);
    } else {
      out.append(std::to_string(items[i]));
    }
  }
  if (shown < items.size()) out.append(",... (").append(std::to_string(items.size())).append(" ").append(name).append(")");
  out.push_back(']');
}

// A write sink for detail::Layout that prints " name=value" per field.
struct TextSink {
  std::string& out;
  const FormatOptions& options;

  void Int32(std::string_view name, std::int32_t v) { Name(name).append(std::to_string(v)); }
  void UInt32(std::string_view name, std::uint32_t v) { Name(name).append(std::to_string(v)); }
  void Double(std::string_view name, double v) { AppendDouble(Name(name), v); }
  void String(std::string_view name, std::string_view text) { AppendQuoted(Name(name), text, options.max_text); }
  void Raw(std::string_view name, std::string_view bytes) {
    if (!bytes.empty()) String(name, bytes);  // an empty handshake / kRLTerm payload is the norm
  }
  void Abstract(std::string_view name, AbstractTypeView value) {
    out.append(" ").append(name).append("{");
    bool first = true;
    auto separate = [&] {
      if (!first) out.push_back(' ');
      first = false;
    };
    if (!value.ints.empty()) {
      separate();
      AppendArray(out, "ints", value.ints, options.max_items);
    }
    if (!value.doubles.empty()) {
      separate();
      AppendArray(out, "doubles", value.doubles, options.max_items);
    }
    if (!value.chars.empty()) {
      separate();
      out.append("chars=");
      AppendQuoted(out, value.chars, options.max_text);
    }
    out.append("}");
  }

  std::string& Name(std::string_view name) { return out.append(" ").append(name).append("="); }
};

template <class M>
void AppendMessage(std::string& out, const M& message, const FormatOptions& options) {
  out.append(detail::kMessageName<M>);
  TextSink sink{out, options};
  detail::Layout(sink, message);
}

template <class V>
std::string VariantToString(const V& message, const FormatOptions& options) {
  std::string out;
  std::visit([&](const auto& m) { AppendMessage(out, m, options); }, message);
  return out;
}

}  // namespace

std::string ToString(const Connect& message, const FormatOptions& options) {
  // Connection types share numbers with agent codes (1-3 vs 4+ only by convention), so they
  // are named by role, never by DescribeCode.
  std::string out = "Connect type=" + std::to_string(message.connection_type);
  const auto role = RoleFromConnectionCode(message.connection_type);
  out.append(" (").append(role ? RoleName(*role) : "unknown connection type").append(")");
  TextSink sink{out, options};
  detail::Layout(sink, message);
  return out;
}

std::string ToString(const AgentRequest& m, const FormatOptions& o) { return VariantToString(m, o); }
std::string ToString(const AgentReply& m, const FormatOptions& o) { return VariantToString(m, o); }
std::string ToString(const EnvRequest& m, const FormatOptions& o) { return VariantToString(m, o); }
std::string ToString(const EnvReply& m, const FormatOptions& o) { return VariantToString(m, o); }
std::string ToString(const ExperimentRequest& m, const FormatOptions& o) { return VariantToString(m, o); }
std::string ToString(const ExperimentReply& m, const FormatOptions& o) { return VariantToString(m, o); }

std::string ToString(const AnyMessage& message, const FormatOptions& options) {
  return std::visit([&](const auto& m) { return ToString(m, options); }, message);
}

}  // namespace rlbridge::wire
