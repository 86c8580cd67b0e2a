// rlbridge decode [FILE]: re-decodes a recorded RL-Glue transcript with rlbridge's own codec and
// prints one line per frame — who sent it to whom, the typed message, or the decoding error.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "codec/wire/format.h"
#include "codec/wire/transcript.h"
#include "codec/wire/transcript_replay.h"
#include "tools/cli/command.h"

#ifndef RLBRIDGE_SHARED_DIR
#define RLBRIDGE_SHARED_DIR "../shared"
#endif

namespace rlbridge::cli {
namespace {

constexpr std::string_view kDefaultTranscript = "interop/traces/skeleton_C-env_C-agent_C-exp.session.txt";

struct DecodeOptions {
  std::string file;
  std::string shared = RLBRIDGE_SHARED_DIR;
};

void PrintOutcome(const wire::ReplayOutcome& outcome) {
  std::cout << 'c' << outcome.conn << ' ';
  if (outcome.msg > 0) {
    std::cout << '#' << outcome.msg;
  } else {
    std::cout << "eof";  // the peer stopped inside a frame
  }
  std::cout << '\t' << wire::FlowLabel(outcome.direction, outcome.role) << '\t';
  if (outcome.message) std::cout << wire::ToString(*outcome.message);
  if (!outcome.stream && outcome.msg > 0 && !outcome.error) {
    std::cout << "undecoded: role '" << outcome.role << "' and the code do not say which stream this is";
  }
  if (outcome.error) std::cout << (outcome.message ? "  " : "") << "error: " << outcome.error->Describe();
  std::cout << '\n';
}

int RunDecode(const DecodeOptions& options) {
  std::filesystem::path path = options.file;
  if (path.empty()) {
    path = std::filesystem::path(options.shared) / kDefaultTranscript;
    if (!std::filesystem::exists(path)) {
      std::cerr << "rlbridge decode: no FILE given and the default transcript is not at " << path.string()
                << " (--shared " << options.shared << "); pass a .connN-role.txt or .session.txt file\n";
      return 1;
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "rlbridge decode: cannot read " << path.string() << '\n';
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  const wire::Transcript transcript = wire::ParseTranscript(text.str());
  if (!transcript.ok()) {
    std::cerr << "rlbridge decode: " << path.string() << ": " << transcript.error << '\n';
    return 1;
  }

  wire::TranscriptReplayer replayer;
  std::size_t frames = 0, errors = 0;
  for (const auto& record : transcript.records) {
    auto outcome = replayer.Replay(record);
    if (!outcome) continue;
    frames += record.is_event ? 0 : 1;
    errors += outcome->error ? 1 : 0;
    PrintOutcome(*outcome);
  }
  for (const auto& truncated : replayer.Finish()) {
    ++errors;
    PrintOutcome(truncated);
  }
  std::cout << path.filename().string() << ": " << frames << " frames decoded, decoding errors: " << errors << '\n';
  return 0;
}

void AddDecodeCommand(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<DecodeOptions>();
  CLI::App* command = root.add_subcommand(
      "decode", "Re-decode a recorded RL-Glue transcript (.connN-role.txt or .session.txt) with rlbridge's codec");
  command->add_option("FILE", options->file,
                      "transcript to decode (default: <shared>/" + std::string(kDefaultTranscript) + ")");
  command->add_option("--shared", options->shared, "the shared/ reference folder")->capture_default_str();
  command->callback([options, &exit_code] { exit_code = RunDecode(*options); });
}

}  // namespace

RLBRIDGE_COMMAND(AddDecodeCommand);

}  // namespace rlbridge::cli
