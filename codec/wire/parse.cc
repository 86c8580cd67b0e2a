#include "codec/wire/parse.h"

#include <string>
#include <utility>

#include "codec/wire/byte_order.h"
#include "codec/wire/layout.h"

namespace rlbridge::wire {
namespace {

constexpr std::uint64_t kHeaderBytes = FrameDecoder::kHeaderBytes;

// The stream a variant travels on, for "never sent on this stream" errors.
template <class V> constexpr std::string_view kStreamName = {};
template <> constexpr std::string_view kStreamName<AgentRequest> = "core -> agent";
template <> constexpr std::string_view kStreamName<AgentReply> = "agent -> core";
template <> constexpr std::string_view kStreamName<EnvRequest> = "core -> environment";
template <> constexpr std::string_view kStreamName<EnvReply> = "environment -> core";
template <> constexpr std::string_view kStreamName<ExperimentRequest> = "experiment -> core";
template <> constexpr std::string_view kStreamName<ExperimentReply> = "core -> experiment";

std::string Join(std::string_view name, std::string_view suffix) {
  std::string field(name);
  field.append(suffix);
  return field;
}

// A read sink for detail::Layout: walks the payload field by field, each read bounded by what is
// left. After the first error every further read is a no-op, so a layout needs no checks of its
// own; Finish() then reports that first error, or trailing bytes.
class PayloadReader {
 public:
  PayloadReader(const Frame& frame, const Limits& limits, std::string_view message)
      : data_(frame.payload.data()),
        size_(frame.payload.size()),
        payload_offset_(frame.offset + kHeaderBytes),
        code_(frame.code),
        limits_(limits),
        message_(message) {}

  void Int32(std::string_view name, std::int32_t& value) {
    if (Need(name, {}, 4)) value = static_cast<std::int32_t>(TakeBe32());
  }
  void UInt32(std::string_view name, std::uint32_t& value) {
    if (Need(name, {}, 4)) value = TakeBe32();
  }
  void Double(std::string_view name, double& value) {
    if (!Need(name, {}, 8)) return;
    value = detail::LoadBeDouble(data_ + pos_);
    pos_ += 8;
  }

  void String(std::string_view name, std::string& value) {
    if (!Need(name, ".length", 4)) return;
    const std::size_t length_pos = pos_;
    const std::uint32_t length = TakeBe32();
    if (length > limits_.max_string_bytes) {
      Fail(ErrorKind::kStringTooLong, Join(name, ".length"), length_pos,
           std::to_string(length) + " > limit " + std::to_string(limits_.max_string_bytes));
      return;
    }
    if (length > Left()) {
      Fail(ErrorKind::kPayloadTooShort, std::string(name), pos_,
           "length " + std::to_string(length) + " but " + std::to_string(Left()) + " bytes left");
      return;
    }
    value.assign(reinterpret_cast<const char*>(data_ + pos_), length);
    pos_ += length;
  }

  void Abstract(std::string_view name, AbstractType& value) {
    std::uint32_t num_ints = 0, num_doubles = 0, num_chars = 0;
    if (!Count(name, ".numInts", num_ints) || !Count(name, ".numDoubles", num_doubles) ||
        !Count(name, ".numChars", num_chars)) {
      return;
    }
    // Every count is within the limit; now make sure the payload really holds the arrays before
    // any vector is sized (a claim of 1e6 ints in a 24-byte payload must not allocate 4 MB).
    const std::uint64_t int_bytes = 4ull * num_ints, double_bytes = 8ull * num_doubles;
    const std::uint64_t left = Left();
    if (int_bytes > left) {
      FailArray(name, ".ints", pos_, "numInts", num_ints, int_bytes, left);
      return;
    }
    if (int_bytes + double_bytes > left) {
      FailArray(name, ".doubles", pos_ + int_bytes, "numDoubles", num_doubles, double_bytes, left - int_bytes);
      return;
    }
    if (int_bytes + double_bytes + num_chars > left) {
      FailArray(name, ".chars", pos_ + int_bytes + double_bytes, "numChars", num_chars, num_chars,
                left - int_bytes - double_bytes);
      return;
    }
    // resize() keeps the capacity of a message parsed in place: no allocation once warm.
    value.ints.resize(num_ints);
    for (std::uint32_t i = 0; i < num_ints; ++i) {
      value.ints[i] = static_cast<std::int32_t>(detail::LoadBe32(data_ + pos_ + 4 * std::size_t{i}));
    }
    pos_ += int_bytes;
    value.doubles.resize(num_doubles);
    for (std::uint32_t i = 0; i < num_doubles; ++i) {
      value.doubles[i] = detail::LoadBeDouble(data_ + pos_ + 8 * std::size_t{i});
    }
    pos_ += double_bytes;
    value.chars.assign(reinterpret_cast<const char*>(data_ + pos_), num_chars);
    pos_ += num_chars;
  }

  void Raw(std::string_view name, std::string& value) {
    if (error_) return;
    if (Left() > limits_.max_string_bytes) {
      Fail(ErrorKind::kStringTooLong, std::string(name), pos_,
           std::to_string(Left()) + " bytes > limit " + std::to_string(limits_.max_string_bytes));
      return;
    }
    value.assign(reinterpret_cast<const char*>(data_ + pos_), Left());
    pos_ = size_;
  }

  std::optional<Error> Finish() {
    if (!error_ && pos_ != size_) {
      Fail(ErrorKind::kTrailingBytes, "payload", pos_,
           std::to_string(Left()) + " bytes after the end of the " + std::string(message_) + " layout (" +
               std::to_string(pos_) + " bytes)");
    }
    return std::move(error_);
  }

 private:
  std::size_t Left() const { return size_ - pos_; }

  std::uint32_t TakeBe32() {
    const std::uint32_t v = detail::LoadBe32(data_ + pos_);
    pos_ += 4;
    return v;
  }

  bool Need(std::string_view name, std::string_view suffix, std::size_t bytes) {
    if (error_) return false;
    if (Left() >= bytes) return true;
    Fail(ErrorKind::kPayloadTooShort, Join(name, suffix), pos_,
         "needs " + std::to_string(bytes) + " bytes, " + std::to_string(Left()) + " left");
    return false;
  }

  bool Count(std::string_view name, std::string_view suffix, std::uint32_t& count) {
    if (!Need(name, suffix, 4)) return false;
    const std::size_t count_pos = pos_;
    count = TakeBe32();
    if (count <= limits_.max_count) return true;
    Fail(ErrorKind::kCountOverLimit, Join(name, suffix), count_pos,
         std::to_string(count) + " > limit " + std::to_string(limits_.max_count));
    return false;
  }

  void FailArray(std::string_view name, std::string_view suffix, std::uint64_t at, std::string_view count_name,
                 std::uint32_t count, std::uint64_t needed, std::uint64_t left) {
    Fail(ErrorKind::kPayloadTooShort, Join(name, suffix), at,
         std::string(count_name) + " " + std::to_string(count) + " needs " + std::to_string(needed) + " bytes, " +
             std::to_string(left) + " left");
  }

  void Fail(ErrorKind kind, std::string field, std::uint64_t payload_pos, std::string detail) {
    error_ = Error{.kind = kind,
                   .code = code_,
                   .field = std::move(field),
                   .offset = payload_offset_ + payload_pos,
                   .detail = std::move(detail)};
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::uint64_t payload_offset_;
  std::int32_t code_;
  const Limits& limits_;
  std::string_view message_;
  std::optional<Error> error_;
};

Error CodeError(const Frame& frame, std::string_view stream) {
  if (CodeName(frame.code)) {
    return Error{.kind = ErrorKind::kUnexpectedCode,
                 .code = frame.code,
                 .field = "code",
                 .offset = frame.offset,
                 .detail = DescribeCode(frame.code) + " is never sent on the " + std::string(stream) + " stream"};
  }
  return Error{.kind = ErrorKind::kUnknownCode,
               .code = frame.code,
               .field = "code",
               .offset = frame.offset,
               .detail = std::to_string(frame.code) + " is not an RL-Glue code"};
}

// Parses into alternative I, reusing it when `out` already holds one (its vectors keep capacity).
template <std::size_t I, class V>
std::optional<Error> ParseAlternative(const Frame& frame, const Limits& limits, V& out) {
  using M = std::variant_alternative_t<I, V>;
  M* message = std::get_if<I>(&out);
  if (message == nullptr) message = &out.template emplace<I>();
  PayloadReader reader(frame, limits, detail::kMessageName<M>);
  detail::Layout(reader, *message);
  return reader.Finish();
}

// Within one stream every code names at most one message (a request and its reply share a code,
// but they travel on different streams), so the frame's code alone picks the alternative.
template <class V, std::size_t... I>
std::optional<Error> ParseStream(const Frame& frame, const Limits& limits, V& out, std::index_sequence<I...>) {
  std::optional<Error> result;
  const bool known = ((ToInt(std::variant_alternative_t<I, V>::kCode) == frame.code
                           ? (result = ParseAlternative<I>(frame, limits, out), true)
                           : false) ||
                      ...);
  if (!known) result = CodeError(frame, kStreamName<V>);
  return result;
}

template <class V>
std::optional<Error> ParseStream(const Frame& frame, const Limits& limits, V& out) {
  return ParseStream(frame, limits, out, std::make_index_sequence<std::variant_size_v<V>>{});
}

}  // namespace

std::optional<Error> Parse(const Frame& frame, const Limits& limits, Connect& out) {
  // Filled even for an unknown type, so the caller can log what the client announced.
  out.connection_type = frame.code;
  PayloadReader reader(frame, limits, detail::kMessageName<Connect>);
  detail::Layout(reader, out);
  if (auto error = reader.Finish()) return error;
  if (RoleFromConnectionCode(frame.code)) return std::nullopt;
  return Error{.kind = ErrorKind::kUnknownConnectionType,
               .code = frame.code,
               .field = "code",
               .offset = frame.offset,
               .detail = std::to_string(frame.code) + " is not 1 (experiment), 2 (agent) or 3 (environment)"};
}

std::optional<Error> Parse(const Frame& frame, const Limits& limits, AgentRequest& out) {
  return ParseStream(frame, limits, out);
}
std::optional<Error> Parse(const Frame& frame, const Limits& limits, AgentReply& out) {
  return ParseStream(frame, limits, out);
}
std::optional<Error> Parse(const Frame& frame, const Limits& limits, EnvRequest& out) {
  return ParseStream(frame, limits, out);
}
std::optional<Error> Parse(const Frame& frame, const Limits& limits, EnvReply& out) {
  return ParseStream(frame, limits, out);
}
std::optional<Error> Parse(const Frame& frame, const Limits& limits, ExperimentRequest& out) {
  return ParseStream(frame, limits, out);
}
std::optional<Error> Parse(const Frame& frame, const Limits& limits, ExperimentReply& out) {
  return ParseStream(frame, limits, out);
}

}  // namespace rlbridge::wire
