// The sanitizer runs (tools/setup/test) repeat the unit tests to find memory errors, undefined
// behaviour and races; those show in a run's first thousands of steps as well as in its last, while
// a step costs 10-50 times as much there. So a long random run, long only to meet a rare NaN or a
// state outside its bounds, takes a tenth of its steps under sanitizers, and what it counts with them.
#pragma once

#include <algorithm>

namespace rlbridge::testing {

// RLBRIDGE_SANITIZED: 1 in a build with RLBRIDGE_SANITIZE set (tests/CMakeLists.txt).
#if RLBRIDGE_SANITIZED
inline constexpr long kSanitizerShare = 10;
#else
inline constexpr long kSanitizerShare = 1;
#endif

// `count` (steps, seeds, or what a test expects to count in them) as this build runs it.
constexpr long UnderSanitizers(long count) { return std::max(1L, count / kSanitizerShare); }

}  // namespace rlbridge::testing
