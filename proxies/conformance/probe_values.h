// What the batteries send: values inside a task spec's ranges, the extreme ints and doubles, the
// 600 KB abstract type, and the test messages; and how a reply is checked against a task spec.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "codec/taskspec/taskspec.h"
#include "codec/wire/types.h"

namespace rlbridge::conformance {

// The agent battery's task spec unless --task-spec gives another: ints and doubles observed, one
// int action, so both element types cross the wire in both directions' framing.
inline constexpr std::string_view kDefaultAgentTaskSpec =
    "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.9 OBSERVATIONS INTS (0 4) (-10 10) "
    "DOUBLES (-1.5 1.5) ACTIONS INTS (0 3) REWARDS (-1 1) EXTRA rlbridge check";

// One value in every declared dimension; `step` moves each along its range, so successive
// observations differ (a component that echoes stale data shows).
wire::AbstractType ValueInside(const taskspec::Space& space, std::uint32_t step);
// A uniformly drawn value in every dimension (the finite end of a half-open range; 0 if none), so
// a random walk of actions can reach an environment's terminal state.
wire::AbstractType RandomInside(const taskspec::Space& space, std::mt19937& rng);

// nullopt when `value` has the space's shape and every element lies in its range; otherwise the
// first difference ("ints[0] = 7 outside (0 3)").
std::optional<std::string> OutsideOf(const taskspec::Space& space, const wire::AbstractType& value);

// The space with every int range widened to the whole int32 range and every double range to
// NEGINF..POSINF, so the extreme values are inside the task spec (NaN is in no range).
taskspec::Space Widened(taskspec::Space space);

// 600 KB (600,012 bytes on the wire) of the space's element kinds: 50,000 ints + 50,000 doubles,
// or 150,000 ints, or 75,000 doubles; mixed when the space is empty. Ranges are the space's first.
taskspec::Space LargeSpaceLike(const taskspec::Space& like);
inline constexpr std::size_t kLargeWireBytes = 600'012;

// The extreme values a task spec allows, each a whole observation: every int dimension at its
// lowest allowed value, then every one at its highest ((0 49) gives 0 and 49; an infinite or
// UNSPEC end gives the int32 limit); the same for the doubles (an infinite or UNSPEC end gives
// -+DBL_MAX, a finite one itself), then -0.0 and the smallest denormal in every double dimension
// whose range holds them. Dimensions of the other kind keep ValueInside(space, 0).
std::vector<wire::AbstractType> ExtremeIntsInside(const taskspec::Space& space);
std::vector<wire::AbstractType> ExtremeDoublesInside(const taskspec::Space& space);
// The REWARDS range's extremes in the same way: its ends (-+DBL_MAX where infinite or UNSPEC),
// then -0.0 and the smallest denormal when the range holds them.
std::vector<double> ExtremeRewardsInside(const taskspec::DoubleRange& rewards);

// INT32_MIN, INT32_MAX and -1, 0 (around the sign) for the ints.
std::vector<std::int32_t> ExtremeInts();
// +0.0, -0.0, the smallest denormal, +-DBL_MAX, +-infinity and a quiet NaN.
std::vector<double> ExtremeDoubles();
// "-0", "4.94066e-324", "inf", "nan": as a why quotes a double.
std::string DoubleText(double value);

// The UTF-8 message: Latin-1, a symbol and CJK, 2, 3 and 3 bytes per character.
inline constexpr std::string_view kUtf8Message = "h\xc3\xa9llo \xe2\x9c\x93 \xe6\x97\xa5\xe6\x9c\xac";
// 100 KB of printable ASCII in a pattern, so a truncated or shifted echo is visible.
std::string LongAsciiMessage();

bool IsValidUtf8(std::string_view text);
bool IsAscii(std::string_view text);

// "2 ints [0, -3], 1 double [0.25]": a short description of an abstract type for a why.
std::string Summary(const wire::AbstractType& value);
// "'sample task spec'" or "'VERSION RL-Glue-3.0 PROBLEM...' (175 bytes)"
std::string QuoteText(std::string_view text, std::size_t shown = 40);

}  // namespace rlbridge::conformance
