#include "proxies/control_messages.h"

#include <array>
#include <charconv>

namespace rlbridge::proxies {
namespace {

constexpr std::string_view kFamilyPrefix = "rlbridge/";

// Splits on runs of spaces; the views point into `text`.
std::vector<std::string_view> Tokens(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t position = 0;
  while (position < text.size()) {
    const std::size_t start = text.find_first_not_of(' ', position);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(text.find(' ', start), text.size());
    tokens.push_back(text.substr(start, end - start));
    position = end;
  }
  return tokens;
}

std::optional<ControlVerb> VerbFromName(std::string_view name) {
  constexpr std::array kAll = {ControlVerb::kHello, ControlVerb::kFreezeLearning,
                               ControlVerb::kUnfreezeLearning, ControlVerb::kSeed};
  for (ControlVerb verb : kAll) {
    if (VerbName(verb) == name) return verb;
  }
  return std::nullopt;
}

ParsedControlMessage Malformed(std::string problem) {
  return {.kind = ParsedControlMessage::Kind::kMalformed, .command = {}, .problem = std::move(problem)};
}

}  // namespace

std::string_view VerbName(ControlVerb verb) {
  switch (verb) {
    case ControlVerb::kHello: return kHelloVerb;
    case ControlVerb::kFreezeLearning: return kFreezeLearningVerb;
    case ControlVerb::kUnfreezeLearning: return kUnfreezeLearningVerb;
    case ControlVerb::kSeed: return kSeedVerb;
  }
  return {};
}

ParsedControlMessage ParseControlMessage(std::string_view text) {
  const std::vector<std::string_view> tokens = Tokens(text);
  if (tokens.empty() || !tokens[0].starts_with(kFamilyPrefix)) return {};
  if (tokens[0] != kControlPrefix) {
    return Malformed("unsupported control version '" + std::string(tokens[0]) + "' (this peer speaks " +
                     std::string(kControlPrefix) + ")");
  }
  if (tokens.size() < 2) return Malformed("no command after " + std::string(kControlPrefix));
  const std::optional<ControlVerb> verb = VerbFromName(tokens[1]);
  if (!verb) return Malformed("unknown command '" + std::string(tokens[1]) + "'");

  ControlCommand command{.verb = *verb};
  const std::size_t expected_tokens = *verb == ControlVerb::kSeed ? 3 : 2;
  if (tokens.size() != expected_tokens) {
    return Malformed("'" + std::string(tokens[1]) + "' takes " +
                     (*verb == ControlVerb::kSeed ? "one unsigned decimal seed" : "no argument"));
  }
  if (*verb == ControlVerb::kSeed) {
    const std::string_view digits = tokens[2];
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), command.seed);
    if (error != std::errc{} || end != digits.data() + digits.size()) {
      return Malformed("seed '" + std::string(digits) + "' is not an unsigned 64-bit decimal");
    }
  }
  return {.kind = ParsedControlMessage::Kind::kCommand, .command = command, .problem = {}};
}

std::string FormatControlCommand(const ControlCommand& command) {
  std::string text{kControlPrefix};
  text += ' ';
  text += VerbName(command.verb);
  if (command.verb == ControlVerb::kSeed) {
    text += ' ';
    text += std::to_string(command.seed);
  }
  return text;
}

std::string FormatHelloReply(const std::vector<ControlVerb>& honoured) {
  std::string reply{kControlOkReply};
  for (ControlVerb verb : honoured) {
    reply += ' ';
    reply += VerbName(verb);
  }
  return reply;
}

std::string FormatErrorReply(std::string_view problem) {
  std::string reply{kControlErrorReplyPrefix};
  reply += ' ';
  reply += problem;
  return reply;
}

bool IsControlOkReply(std::string_view reply) {
  const std::vector<std::string_view> tokens = Tokens(reply);
  return tokens.size() >= 2 && tokens[0] == kControlPrefix && tokens[1] == "ok";
}

std::optional<std::vector<ControlVerb>> ParseHelloReply(std::string_view reply) {
  if (!IsControlOkReply(reply)) return std::nullopt;
  const std::vector<std::string_view> tokens = Tokens(reply);
  std::vector<ControlVerb> honoured;
  for (std::size_t i = 2; i < tokens.size(); ++i) {
    if (const std::optional<ControlVerb> verb = VerbFromName(tokens[i])) honoured.push_back(*verb);
  }
  return honoured;
}

}  // namespace rlbridge::proxies
