// How reports spell numbers: the shortest text that reads back as the same double
// (std::to_chars without a precision), so a CSV cell loses nothing and carries no noise digits.
#pragma once

#include <optional>
#include <string>

namespace rlbridge {

// "0.1", "3", "1e-05", "-inf", "nan". Integral values print without a decimal point.
std::string FormatShortest(double value);

// A CSV cell: the shortest spelling, or the empty string for "no value" (std::nullopt).
std::string FormatCell(std::optional<double> value);
// The same cell appended to `out`, without a string of its own.
void AppendCell(std::string& out, std::optional<double> value);

}  // namespace rlbridge
