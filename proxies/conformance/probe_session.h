// A battery's view of one connection to an agent or environment: ask a request, get a typed reply
// or one line saying what went wrong, and remember when the session is broken so the checks that
// remain are skipped with the reason instead of failing one after another.
//
//   wire::AgentReply reply;
//   if (auto failure = session.Ask(wire::AgentInit{spec}, reply)) return Fail(*failure);
//
// A reply with the wrong code fails the check but leaves the session usable (the frame was whole,
// the next exchange is still aligned); a close, a timeout, a reply that does not decode or bytes
// beyond the reply break it.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "codec/wire/encoder.h"
#include "codec/wire/format.h"
#include "codec/wire/limits.h"
#include "codec/wire/parse.h"
#include "proxies/conformance/probe_link.h"
#include "proxies/conformance/report.h"

namespace rlbridge::conformance {

class ProbeSession {
 public:
  ProbeSession(ProbeLink& link, std::chrono::milliseconds reply_timeout, wire::Limits limits = {})
      : link_(link), reply_timeout_(reply_timeout), limits_(limits) {}

  // Sends `request` (one alternative of AgentRequest or EnvRequest) and reads the reply into
  // `reply` (AgentReply or EnvReply). nullopt on success, else what was sent, what came back and
  // what was expected.
  template <class Request, class Reply>
  std::optional<std::string> Ask(const Request& request, Reply& reply);

  // The raw frame of the last reply (or whatever the last read produced).
  const Received& last_received() const { return last_; }
  // The whole frame of the last reply that decoded, as it came: what a Java or Python codec
  // re-sends when it answers kRLTerm.
  const std::vector<std::uint8_t>& last_reply_frame() const { return last_reply_frame_; }

  // The component has gone: a send failed, or a read found the connection closed or reset (not a
  // timeout, not bytes that do not decode).
  bool peer_gone() const { return peer_gone_; }
  bool broken() const { return broken_.has_value(); }
  const std::string& broken_reason() const { return *broken_; }
  void Break(std::string reason);

  ProbeLink& link() { return link_; }
  wire::Encoder& encoder() { return encoder_; }
  std::chrono::milliseconds reply_timeout() const { return reply_timeout_; }
  const wire::Limits& limits() const { return limits_; }
  // Set by RunChecks, so a broken session says which check broke it.
  void set_current_check(std::string name) { current_check_ = std::move(name); }

  // "kAgentStep (6) reward=0 observation{ints=[1]}": a request as a check's why quotes it.
  template <class Stream, class Request>
  static std::string Quote(const Request& request) {
    return wire::ToString(Stream{request}, wire::FormatOptions{.max_items = 4, .max_text = 24});
  }

 private:
  // Sends the frame and reads one reply frame; nullopt or the failure (the session broken).
  std::optional<std::string> Exchange(std::span<const std::uint8_t> frame, wire::Code code, const std::string& sent);
  std::optional<std::string> AfterParse(const std::optional<wire::Error>& error, wire::Code code,
                                        const std::string& sent);

  ProbeLink& link_;
  std::chrono::milliseconds reply_timeout_;
  wire::Limits limits_;
  wire::Encoder encoder_;
  Received last_;
  std::vector<std::uint8_t> last_reply_frame_;
  std::optional<std::string> broken_;
  bool peer_gone_ = false;
  std::string current_check_;
};

template <class Request, class Reply>
std::optional<std::string> ProbeSession::Ask(const Request& request, Reply& reply) {
  using Stream = std::conditional_t<std::is_same_v<Reply, wire::AgentReply>, wire::AgentRequest, wire::EnvRequest>;
  const std::string sent = "sent " + Quote<Stream>(request);
  if (auto failure = Exchange(encoder_.Encode(request), Request::kCode, sent)) return failure;
  return AfterParse(wire::Parse(last_.AsFrame(), limits_, reply), Request::kCode, sent);
}

// ---- Running a list of checks.

struct Outcome {
  Verdict verdict = Verdict::kPass;
  std::string why;
};
inline Outcome Pass(std::string why) { return {Verdict::kPass, std::move(why)}; }
inline Outcome Fail(std::string why) { return {Verdict::kFail, std::move(why)}; }
inline Outcome Skip(std::string why) { return {Verdict::kSkip, std::move(why)}; }
inline Outcome Refused(std::string why) { return {Verdict::kRefused, std::move(why)}; }

// How often the agent and environment batteries cycle init/cleanup before their episode: enough to
// catch state kept from one init to the next.
inline constexpr int kInitCleanupCycles = 3;

struct Check {
  std::string name;
  std::function<Outcome()> run;
};

// Scores a probe beyond the task spec (battery.h): nullopt from the exchanges is PASS with
// `passed`; a failure because the component closed or reset the connection is REFUSED; any other
// failure is FAIL.
Outcome ScoreProbe(const ProbeSession& session, const std::optional<std::string>& failure, std::string passed);

// Runs each check in order and adds its row; once the session is broken the rest are SKIP with
// the reason.
void RunChecks(ProbeSession& session, const std::vector<Check>& checks, Report& report);

// The kRLTerm checks both component batteries end with: the answer (`35, 0`, the previous reply
// re-sent, or a plain close) and the close that must follow.
std::vector<Check> TermChecks(ProbeSession& session);

// The three message checks of a component: an empty message, 100 KB of ASCII, and a UTF-8 message
// followed by an ASCII one that must still be in step. `request` names them ("agent_message"),
// `code` is how a why names the code ("kAgentMessage (10)"); `ask` sends one message.
using AskMessage = std::function<std::optional<std::string>(std::string text, std::string& answer)>;
std::vector<Check> MessageChecks(ProbeSession& session, const std::string& request, const std::string& code,
                                 AskMessage ask);

// The handshake row: `expected` is the connection code the role sends. False when the battery
// cannot go on (nothing connected, or another role).
bool CheckHandshake(ProbeLink& link, wire::Role expected, std::chrono::milliseconds accept_timeout, Report& report);

}  // namespace rlbridge::conformance
