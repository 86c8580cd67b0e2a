#include "tools/cli/stderr_log.h"

#include <memory>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace rlbridge::cli {

spdlog::logger& StderrLog() {
  static spdlog::logger logger("rlbridge", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger.set_level(spdlog::get_level());
  return logger;
}

}  // namespace rlbridge::cli
