#include "proxies/conformance/report.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace rlbridge::conformance {

std::string_view VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass: return "PASS";
    case Verdict::kFail: return "FAIL";
    case Verdict::kSkip: return "SKIP";
    case Verdict::kRefused: return "REFUSED";
  }
  return "?";
}

void Report::Add(std::string name, Verdict verdict, std::string why) {
  rows_.push_back({std::move(name), verdict, std::move(why)});
}

std::size_t Report::Count(Verdict verdict) const {
  return static_cast<std::size_t>(
      std::count_if(rows_.begin(), rows_.end(), [verdict](const CheckRow& row) { return row.verdict == verdict; }));
}

std::string FormatTable(const Report& report) {
  std::size_t name_width = 5;
  for (const CheckRow& row : report.rows()) name_width = std::max(name_width, row.name.size());
  auto padded = [](std::string text, std::size_t width) {
    text.resize(std::max(text.size(), width), ' ');
    return text;
  };
  std::string out = padded("check", name_width) + "  " + padded("result", 7) + " why\n";
  for (const CheckRow& row : report.rows())
    out += padded(row.name, name_width) + "  " + padded(std::string(VerdictName(row.verdict)), 7) + " " + row.why + "\n";
  for (const std::string& note : report.notes()) out += "note: " + note + "\n";
  out += report.component() + ": " + std::to_string(report.Count(Verdict::kPass)) + " passed, " +
         std::to_string(report.Count(Verdict::kFail)) + " failed, " + std::to_string(report.Count(Verdict::kSkip)) +
         " skipped" +
         (report.Count(Verdict::kRefused) ? ", " + std::to_string(report.Count(Verdict::kRefused)) + " refused" : "") +
         "\n";
  return out;
}

std::string FormatJson(const Report& report) {
  nlohmann::json checks = nlohmann::json::array();
  for (const CheckRow& row : report.rows())
    checks.push_back({{"name", row.name}, {"result", std::string(VerdictName(row.verdict))}, {"why", row.why}});
  const nlohmann::json document = {{"component", report.component()},
                                   {"checks", checks},
                                   {"notes", report.notes()},
                                   {"passed", !report.HasFailure()}};
  // Replacement of invalid UTF-8: a peer's reply quoted in `why` may be anything.
  return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace rlbridge::conformance
