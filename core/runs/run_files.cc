#include "core/runs/run_files.h"

#include <string>

namespace rlbridge {
namespace {
std::filesystem::path WithSuffix(const std::filesystem::path& report, const std::string& suffix,
                                 const std::filesystem::path& extension) {
  std::filesystem::path result = report;
  result.replace_filename(report.stem().string() + suffix);
  result += extension;
  return result;
}
}  // namespace

std::filesystem::path PerRunPath(const std::filesystem::path& report, int run) {
  return WithSuffix(report, "-" + std::to_string(run), report.extension());
}

std::filesystem::path AggregatePath(const std::filesystem::path& report, std::string_view extension) {
  return WithSuffix(report, "-aggregate", std::filesystem::path(extension));
}

std::uint64_t RunSeed(std::uint64_t master_seed, int run) {
  return master_seed + static_cast<std::uint64_t>(run - 1);
}

}  // namespace rlbridge
