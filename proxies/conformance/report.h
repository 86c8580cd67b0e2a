// The result of a conformance battery: one row per check (name, PASS/FAIL/SKIP, why), plus free
// notes (what an experiment program exercised, warnings that are not failures), and the two ways
// `rlbridge check` prints it: an aligned table for people and JSON for scripts and tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rlbridge::conformance {

// kRefused: the component closed the connection in answer to a probe beyond the task spec it
// declared or was given (battery.h says which probes those are). Not a failure: RL-Glue has no
// error reply, so a close is the only way to refuse. The session ends there.
enum class Verdict : std::uint8_t { kPass, kFail, kSkip, kRefused };

std::string_view VerdictName(Verdict verdict);  // "PASS", "FAIL", "SKIP", "REFUSED"

struct CheckRow {
  std::string name;
  Verdict verdict = Verdict::kPass;
  // What was sent, what came back and, on a failure, what was expected.
  std::string why;
};

class Report {
 public:
  explicit Report(std::string component) : component_(std::move(component)) {}

  void Add(std::string name, Verdict verdict, std::string why);
  void Note(std::string line) { notes_.push_back(std::move(line)); }

  const std::string& component() const { return component_; }
  const std::vector<CheckRow>& rows() const { return rows_; }
  const std::vector<std::string>& notes() const { return notes_; }
  std::size_t Count(Verdict verdict) const;
  bool HasFailure() const { return Count(Verdict::kFail) > 0; }

 private:
  std::string component_;
  std::vector<CheckRow> rows_;
  std::vector<std::string> notes_;
};

// Columns check | result | why, then the notes and a one-line summary.
std::string FormatTable(const Report& report);
// {"component": ..., "checks": [{"name", "result", "why"}...], "notes": [...], "passed": bool}
std::string FormatJson(const Report& report);

}  // namespace rlbridge::conformance
