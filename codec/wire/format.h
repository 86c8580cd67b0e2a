// Messages as one line of text for logs and `rlbridge decode`:
//   AgentStep reward=0 observation{ints=[1]}
//   EnvInitTaskSpec task_spec='VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1.0 ...'(175 bytes)
// Long arrays and strings are abbreviated; empty arrays of an abstract type are left out.
#pragma once

#include <cstddef>
#include <string>

#include "codec/wire/messages.h"
#include "codec/wire/stream.h"

namespace rlbridge::wire {

struct FormatOptions {
  std::size_t max_items = 8;   // array elements shown before "... (N ints)"
  std::size_t max_text = 60;   // string bytes shown before "...'(N bytes)"
};

std::string ToString(const Connect& message, const FormatOptions& options = {});
std::string ToString(const AgentRequest& message, const FormatOptions& options = {});
std::string ToString(const AgentReply& message, const FormatOptions& options = {});
std::string ToString(const EnvRequest& message, const FormatOptions& options = {});
std::string ToString(const EnvReply& message, const FormatOptions& options = {});
std::string ToString(const ExperimentRequest& message, const FormatOptions& options = {});
std::string ToString(const ExperimentReply& message, const FormatOptions& options = {});
std::string ToString(const AnyMessage& message, const FormatOptions& options = {});

}  // namespace rlbridge::wire
