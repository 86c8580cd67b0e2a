// Reads one environment section of ../shared/golden/golden_traces.txt:
//
//   == TITLE
//     s0 = [..] terminal=False
//     t=1 a=[..] r=R sum=S terminal=False
//       s=[..]
//
// A test skips (with a message) only when ../shared itself is absent; once it exists, a missing file,
// a missing section or a line that does not parse is a failure, so a changed trace cannot silently
// turn a golden test into a pass.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace rlbridge::testing {

struct GoldenStep {
  int t = 0;
  std::vector<double> action;
  double reward = 0, sum = 0;
  bool terminal = false;
  std::vector<double> state;
};

struct GoldenTrace {
  std::vector<double> s0;
  bool s0_terminal = false;
  std::vector<GoldenStep> steps;
};

inline bool SharedDirPresent() { return std::filesystem::is_directory(RLBRIDGE_SHARED_DIR); }

inline std::vector<double> ParseNumbers(const std::string& list) {
  std::vector<double> values;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stod(item));
  return values;
}

// Fills `trace` from the section whose title starts with `title`; returns "" or what went wrong.
inline std::string LoadGoldenTrace(std::string_view title, GoldenTrace& trace) {
  const auto path = std::filesystem::path(RLBRIDGE_SHARED_DIR) / "golden" / "golden_traces.txt";
  std::ifstream file(path);
  if (!file) return "cannot read " + path.string();
  std::string line;
  const std::string header = "== " + std::string(title);
  while (std::getline(file, line) && line.rfind(header, 0) != 0) {
  }
  if (!file) return "no section '" + header + "' in " + path.string();
  static const std::regex s0(R"(^\s+s0 = \[([^\]]*)\] terminal=(True|False)\s*$)");
  static const std::regex step(R"(^\s+t=(\d+) a=\[([^\]]*)\] r=(\S+) sum=(\S+) terminal=(True|False)\s*$)");
  static const std::regex state(R"(^\s+s=\[([^\]]*)\]\s*$)");
  std::smatch m;
  try {
    while (std::getline(file, line) && line.rfind("==", 0) != 0) {
      if (std::regex_match(line, m, s0)) {
        trace.s0 = ParseNumbers(m[1]);
        trace.s0_terminal = m[2] == "True";
      } else if (std::regex_match(line, m, step)) {
        trace.steps.push_back({std::stoi(m[1]), ParseNumbers(m[2]), std::stod(m[3]), std::stod(m[4]), m[5] == "True", {}});
      } else if (std::regex_match(line, m, state) && !trace.steps.empty()) {
        trace.steps.back().state = ParseNumbers(m[1]);
      } else {
        return "section '" + header + "': unreadable line '" + line + "'";
      }
    }
  } catch (const std::exception& error) {
    return "section '" + header + "': a number does not parse (" + error.what() + ") in '" + line + "'";
  }
  if (trace.s0.empty() || trace.steps.empty()) return "section '" + header + "' has no s0 or no steps";
  for (const GoldenStep& s : trace.steps)
    if (s.state.empty()) return "section '" + header + "': step t=" + std::to_string(s.t) + " has no state line";
  return "";
}

// Relative 1e-9 (COMPONENTS.md §7.4: an independent transcription matched every printed digit); a
// golden 0 must come out as 0.
inline ::testing::AssertionResult CloseTo(double actual, double golden, double relative = 1e-9) {
  if (golden == 0 ? actual == 0 : std::abs(actual - golden) <= relative * std::abs(golden))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::setprecision(17) << actual << " vs golden " << golden
                                       << " (relative tolerance " << relative << ")";
}

}  // namespace rlbridge::testing

// Skips when ../shared is absent; otherwise loads the section or fails the test.
#define RLBRIDGE_LOAD_GOLDEN(title, trace)                                                          \
  if (!::rlbridge::testing::SharedDirPresent())                                                     \
    GTEST_SKIP() << RLBRIDGE_SHARED_DIR << " is absent: golden trace '" << (title) << "' not checked"; \
  ASSERT_EQ(::rlbridge::testing::LoadGoldenTrace((title), (trace)), "")
