// What every test that reads ../shared (RLBRIDGE_SHARED_DIR, tests/CMakeLists.txt) does when the
// data is not there: skip with a message saying where it looked, or, with RLBRIDGE_REQUIRE_SHARED=1
// in the environment (tools/setup/test sets it when CI=true), fail, so a CI run without ../shared
// cannot pass by skipping the replay and golden-trace tests.
//
//   TEST(WireReplay, ...) {
//     RLBRIDGE_SKIP_WITHOUT_SHARED(rlbridge::testing::SharedPath("interop/traces"));
//     ...  // the data is there: a section that no longer parses is a failure, never a skip
//   }
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

namespace rlbridge::testing {

// RLBRIDGE_SHARED_DIR / relative.
inline std::filesystem::path SharedPath(std::string_view relative) {
  return std::filesystem::path(RLBRIDGE_SHARED_DIR) / relative;
}

// True when RLBRIDGE_REQUIRE_SHARED is set to anything but "" or "0".
inline bool SharedDataRequired() {
  const char* value = std::getenv("RLBRIDGE_REQUIRE_SHARED");
  return value != nullptr && *value != '\0' && std::string_view(value) != "0";
}

// "" when `path` exists, else the line a skip or a failure prints.
inline std::string MissingSharedData(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) return {};
  return "shared reference data not found at " + path.string() +
         " (the shared/ folder beside the checkout, RLBRIDGE_SHARED_DIR at configure time)";
}

}  // namespace rlbridge::testing

// Skips the test, or fails it under RLBRIDGE_REQUIRE_SHARED=1, with `why` (a std::string).
#define RLBRIDGE_SHARED_DATA_MISSING(why)                                                          \
  do {                                                                                             \
    if (::rlbridge::testing::SharedDataRequired())                                                 \
      GTEST_FAIL() << (why) << "; RLBRIDGE_REQUIRE_SHARED=1 (CI) makes missing shared data a failure"; \
    GTEST_SKIP() << (why) << "; skipped (RLBRIDGE_REQUIRE_SHARED=1 makes this a failure)";          \
  } while (false)

// Skips (or fails, as above) unless `path` exists. Use it first in the test body.
#define RLBRIDGE_SKIP_WITHOUT_SHARED(path)                                                          \
  do {                                                                                              \
    if (const std::string rlbridge_missing = ::rlbridge::testing::MissingSharedData(path);          \
        !rlbridge_missing.empty())                                                                  \
      RLBRIDGE_SHARED_DATA_MISSING(rlbridge_missing);                                               \
  } while (false)
