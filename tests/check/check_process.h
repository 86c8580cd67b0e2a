// Runs `rlbridge check ROLE --port 0 --json ...` against a component process started on the port
// the checker prints, and collects the checker's exit status and JSON report. Readiness is the
// printed "listening" line, never a sleep.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rlbridge::conformance::testing {

struct CheckRun {
  int exit_code = -1;          // the checker's exit status (-1: it did not exit normally)
  nlohmann::json report;       // its --json output (null if it printed none)
  std::string checker_stderr;  // for assertion messages

  // The row of one check, or an empty object when there is none.
  nlohmann::json Row(const std::string& name) const;
  // "check  RESULT  why" lines for every row: what a failed assertion prints.
  std::string Table() const;
};

// `component(port)` is the argv of the component under test.
CheckRun RunCheck(const std::string& role, const std::vector<std::string>& checker_flags,
                  const std::function<std::vector<std::string>(std::uint16_t)>& component);

}  // namespace rlbridge::conformance::testing
