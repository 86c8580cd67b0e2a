// Scripts for ScriptedRemote: a well-behaved remote agent and a well-behaved remote environment that
// answer every request and write one readable line per request ("start 0", "step -1 1", "end -1"),
// so a test states the whole conversation it expects as a list of lines. Numbers print in %g form,
// so an int 1 and a double 1.0 read the same and one expectation serves every problem type.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "codec/wire/types.h"
#include "tests/proxies/scripted_remote.h"

namespace rlbridge::proxies::testing {

inline std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// "0", "1 2.5", "3 chars:ab": the ints, then the doubles, then the chars of an abstract type.
inline std::string Values(const wire::AbstractType& value) {
  std::string text;
  auto add = [&](const std::string& word) { text += (text.empty() ? "" : " ") + word; };
  for (auto i : value.ints) add(Number(i));
  for (auto d : value.doubles) add(Number(d));
  if (!value.chars.empty()) add("chars:" + value.chars);
  return text.empty() ? "(empty)" : text;
}

// One value of type T as an abstract type: an int in ints, a double in doubles.
template <class T>
wire::AbstractType One(T value) {
  wire::AbstractType type;
  if constexpr (std::is_same_v<T, int>) {
    type.ints = {value};
  } else {
    type.doubles = {value};
  }
  return type;
}

// How a scripted remote answers agent_message / env_message: "" like the reference codecs, or as an
// rlbridge peer that honours `capabilities` ("freeze-learning unfreeze-learning seed").
struct ControlAnswers {
  bool rlbridge_peer = false;
  std::string capabilities;

  std::string Answer(const std::string& text) const {
    if (!rlbridge_peer) return "";
    if (text == "rlbridge/1 hello") return capabilities.empty() ? "rlbridge/1 ok" : "rlbridge/1 ok " + capabilities;
    return "rlbridge/1 ok";
  }
};

struct AgentScriptOptions {
  ControlAnswers control{};
  // Closes the connection instead of answering the n-th action request (kAgentStart / kAgentStep,
  // counted from 1); 0 = never.
  int disconnect_at_action = 0;
};

// A remote agent that always answers action 1 (of type A). `lines` receives one line per request;
// `task_spec` the text of kAgentInit.
template <class A>
void ServeAsAgent(ScriptedAgent& remote, std::vector<std::string>& lines, std::string& task_spec,
                  AgentScriptOptions options = {}) {
  const wire::AbstractType action = One<A>(A{1});
  int actions = 0;
  for (;;) {
    const wire::AgentRequest& request = remote.Next();
    wire::Encoder& encoder = remote.encoder();
    if (const auto* message = std::get_if<wire::AgentMessage>(&request)) {
      lines.push_back("message " + message->text);
      remote.Reply(encoder.EncodeString(wire::Code::kAgentMessage, options.control.Answer(message->text)));
    } else if (const auto* init = std::get_if<wire::AgentInit>(&request)) {
      lines.push_back("init");
      task_spec = init->task_spec;
      remote.Reply(encoder.EncodeEmpty(wire::Code::kAgentInit));
    } else if (const auto* start = std::get_if<wire::AgentStart>(&request)) {
      lines.push_back("start " + Values(start->observation));
      if (++actions == options.disconnect_at_action) return remote.Disconnect();
      remote.Reply(encoder.EncodeAbstractType(wire::Code::kAgentStart, action));
    } else if (const auto* step = std::get_if<wire::AgentStep>(&request)) {
      lines.push_back("step " + Number(step->reward) + " " + Values(step->observation));
      if (++actions == options.disconnect_at_action) return remote.Disconnect();
      remote.Reply(encoder.EncodeAbstractType(wire::Code::kAgentStep, action));
    } else if (const auto* end = std::get_if<wire::AgentEnd>(&request)) {
      lines.push_back("end " + Number(end->reward));
      remote.Reply(encoder.EncodeEmpty(wire::Code::kAgentEnd));
    } else if (std::holds_alternative<wire::AgentCleanup>(request)) {
      lines.push_back("cleanup");
      remote.Reply(encoder.EncodeEmpty(wire::Code::kAgentCleanup));
    } else if (std::holds_alternative<wire::Term>(request)) {
      lines.push_back("term");
      remote.Reply(encoder.EncodeEmpty(wire::Code::kRLTerm));
      return;
    }
  }
}

struct EnvironmentScriptOptions {
  ControlAnswers control{};
  std::string task_spec;
  // The corridor's end: reaching this position is terminal.
  int length = 3;
  // The observation at a position.
  std::function<wire::AbstractType(int position)> observe;
  // Closes the connection instead of answering the n-th kEnvStep (counted from 1); 0 = never.
  int disconnect_at_step = 0;
};

// A remote corridor: kEnvStart puts it at 0, an action value above 0.5 moves right, -1 a step,
// terminal (flag 1) at `length`.
inline void ServeAsEnvironment(ScriptedEnvironment& remote, std::vector<std::string>& lines,
                               const EnvironmentScriptOptions& options) {
  int position = 0, steps = 0;
  for (;;) {
    const wire::EnvRequest& request = remote.Next();
    wire::Encoder& encoder = remote.encoder();
    if (const auto* message = std::get_if<wire::EnvMessage>(&request)) {
      lines.push_back("message " + message->text);
      remote.Reply(encoder.EncodeString(wire::Code::kEnvMessage, options.control.Answer(message->text)));
    } else if (std::holds_alternative<wire::EnvInit>(request)) {
      lines.push_back("init");
      remote.Reply(encoder.EncodeString(wire::Code::kEnvInit, options.task_spec));
    } else if (std::holds_alternative<wire::EnvStart>(request)) {
      lines.push_back("start");
      position = 0;
      remote.Reply(encoder.EncodeAbstractType(wire::Code::kEnvStart, options.observe(position)));
    } else if (const auto* step = std::get_if<wire::EnvStep>(&request)) {
      lines.push_back("step " + Values(step->action));
      if (++steps == options.disconnect_at_step) return remote.Disconnect();
      const double move = step->action.ints.empty() ? step->action.doubles.at(0) : step->action.ints.at(0);
      if (move > 0.5) ++position;
      remote.Reply(encoder.EncodeStepResult(wire::Code::kEnvStep, position >= options.length ? 1 : 0, -1,
                                            options.observe(position)));
    } else if (std::holds_alternative<wire::EnvCleanup>(request)) {
      lines.push_back("cleanup");
      remote.Reply(encoder.EncodeEmpty(wire::Code::kEnvCleanup));
    } else if (std::holds_alternative<wire::Term>(request)) {
      lines.push_back("term");
      remote.Reply(encoder.EncodeEmpty(wire::Code::kRLTerm));
      return;
    }
  }
}

}  // namespace rlbridge::proxies::testing
