#include "core/reporting/number_format.h"

#include <array>
#include <charconv>

namespace rlbridge {

std::string FormatShortest(double value) {
  // 32 characters hold any double's shortest form ("-2.2250738585072014e-308" is 24).
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string FormatCell(std::optional<double> value) { return value ? FormatShortest(*value) : std::string(); }

void AppendCell(std::string& out, std::optional<double> value) {
  if (!value) return;
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *value);
  out.append(buffer.data(), result.ptr);
}

}  // namespace rlbridge
