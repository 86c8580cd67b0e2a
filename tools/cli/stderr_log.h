// The log of `rlbridge run`: progress and the files written go to stderr, so stdout stays free for
// a command's output and a pipeline reading it.
#pragma once

#include <spdlog/logger.h>

namespace rlbridge::cli {

// A spdlog logger writing to stderr at the level --log-level set for the default logger.
spdlog::logger& StderrLog();

}  // namespace rlbridge::cli
