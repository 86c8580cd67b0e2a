#include "tools/cli/stderr_log.h"

#include <memory>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace rlbridge::cli {

void UseStderrLog() {
  auto logger = std::make_shared<spdlog::logger>("", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  spdlog::set_default_logger(logger);
  // Through the registry, so loggers registered later (stderr_color_mt) take the same format.
  spdlog::set_pattern(kLogPattern);
}

spdlog::logger& StderrLog() { return *spdlog::default_logger_raw(); }

}  // namespace rlbridge::cli
