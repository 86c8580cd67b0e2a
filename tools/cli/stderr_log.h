// The log of every rlbridge command: one stderr logger, one line format, so stdout stays free for a
// command's output (a report table, JSON, the core's listening line) and a pipeline reading it.
//
//   [2026-12-15 20:07:42.847] [info] rlglue agent proxy: waiting for a remote RL-Glue agent ...
//
// The format names no logger: every command's lines look alike, whoever wrote them (the CLI, the
// proxies, codec/client, the core server). The level is --log-level's.
#pragma once

#include <spdlog/logger.h>

namespace rlbridge::cli {

// The pattern of every line, applied to every spdlog logger (also those made later).
inline constexpr const char* kLogPattern = "[%Y-%m-%d %H:%M:%S.%e] [%l] %v";

// Makes a stderr logger with kLogPattern the default logger; main calls it before parsing flags.
void UseStderrLog();

// The default logger: what UseStderrLog installed.
spdlog::logger& StderrLog();

}  // namespace rlbridge::cli
