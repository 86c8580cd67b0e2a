#include "proxies/conformance/probe_session.h"

#include "codec/wire/codes.h"
#include "proxies/conformance/probe_values.h"

namespace rlbridge::conformance {

namespace {

std::string Bytes(std::size_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

std::string DescribeFrame(const Received& frame) {
  return wire::DescribeCode(frame.code) + " with " + Bytes(frame.payload.size()) + " of payload";
}

}  // namespace

void ProbeSession::Break(std::string reason) {
  if (!broken_) broken_ = "'" + current_check_ + "' ended the session: " + std::move(reason);
}

std::optional<std::string> ProbeSession::Exchange(std::span<const std::uint8_t> frame, wire::Code code,
                                                  const std::string& sent) {
  std::string why;
  if (!link_.Send(frame, why)) {
    peer_gone_ = true;
    Break(why);
    return sent + "; " + why + " (the component has gone)";
  }
  last_ = link_.Receive(reply_timeout_);
  switch (last_.kind) {
    case Received::Kind::kFrame:
      if (last_.code == wire::ToInt(code)) return std::nullopt;
      return sent + "; got " + DescribeFrame(last_) + "; expected code " + wire::DescribeCode(wire::ToInt(code)) +
             " (a reply carries its request's code, PROTOCOL.md §3)";
    case Received::Kind::kClosed:
      peer_gone_ = true;
      Break("the component closed the connection");
      return sent + "; the component closed the connection instead of answering";
    case Received::Kind::kTimedOut:
      Break("no reply within the reply timeout");
      return sent + "; no reply: " + last_.detail + " (--reply-timeout)";
    case Received::Kind::kUndecodable:
      Break("a reply that does not frame");
      return sent + "; the reply does not frame: " + last_.detail;
    case Received::Kind::kSocketError:
      peer_gone_ = true;
      Break(last_.detail);
      return sent + "; " + last_.detail;
  }
  return sent + "; unreachable";
}

std::optional<std::string> ProbeSession::AfterParse(const std::optional<wire::Error>& error, wire::Code code,
                                                    const std::string& sent) {
  if (error) {
    Break("a reply that does not decode");
    return sent + "; the reply (" + DescribeFrame(last_) + ") does not decode as a " +
           wire::DescribeCode(wire::ToInt(code)) + " reply: " + error->Describe();
  }
  // A reply is exactly one frame. More bytes mean a length field that undercounts what was
  // written, e.g. string lengths in UTF-16 units with UTF-8 bytes (the Java codec, PROTOCOL.md §3).
  if (const std::size_t extra = link_.UnrequestedBytes(std::chrono::milliseconds(0)); extra > 0) {
    Break("bytes beyond a reply, the stream is out of frame");
    return sent + "; the reply (" + DescribeFrame(last_) + ") was followed by " + Bytes(extra) +
           " nobody asked for: its length fields undercount what was written";
  }
  last_reply_frame_ = last_.WholeFrame();
  return std::nullopt;
}

Outcome ScoreProbe(const ProbeSession& session, const std::optional<std::string>& failure, std::string passed) {
  if (!failure) return Pass(std::move(passed));
  if (session.peer_gone())
    return Refused(*failure + "; a refusal of input beyond the task spec (RL-Glue has no error reply; a core would "
                              "end the experiment here), not a failure; the session ends here");
  return Fail(*failure);
}

void RunChecks(ProbeSession& session, const std::vector<Check>& checks, Report& report) {
  for (const Check& check : checks) {
    if (session.broken()) {
      report.Add(check.name, Verdict::kSkip, "not run: " + session.broken_reason());
      continue;
    }
    session.set_current_check(check.name);
    Outcome outcome = check.run();
    report.Add(check.name, outcome.verdict, std::move(outcome.why));
  }
}

bool CheckHandshake(ProbeLink& link, wire::Role expected, std::chrono::milliseconds accept_timeout, Report& report) {
  const std::int32_t want = wire::ToInt(wire::ConnectionCode(expected));
  std::string why;
  const std::optional<wire::Connect> handshake = link.Accept(accept_timeout, why);
  if (!handshake) {
    report.Add("handshake", Verdict::kFail, why + "; expected an " + std::string(wire::RoleName(expected)) +
                                                " to connect and send " + wire::DescribeCode(want) + ", 0");
    return false;
  }
  if (handshake->connection_type != want) {
    const std::optional<wire::Role> role = wire::RoleFromConnectionCode(handshake->connection_type);
    report.Add("handshake", Verdict::kFail,
               link.peer_address() + " sent " + wire::DescribeCode(handshake->connection_type) +
                   (role ? " (an " + std::string(wire::RoleName(*role)) + ")" : std::string()) + "; expected " +
                   wire::DescribeCode(want) + ": this battery checks an " + std::string(wire::RoleName(expected)));
    return false;
  }
  report.Add("handshake", Verdict::kPass,
             link.peer_address() + " sent " + wire::DescribeCode(want) + " with " +
                 std::to_string(handshake->payload.size()) + " payload bytes" +
                 (handshake->payload.empty() ? std::string() : " ('" + handshake->payload.substr(0, 40) + "')"));
  return true;
}

std::vector<Check> MessageChecks(ProbeSession& session, const std::string& request, const std::string& code,
                                 AskMessage ask) {
  std::vector<Check> checks;
  checks.push_back({request + " empty", [code, ask] {
    std::string answer;
    if (auto failure = ask("", answer)) return Fail(*failure);
    return Pass("sent " + code + " with ''; answered with " + QuoteText(answer));
  }});
  checks.push_back({request + " 100 KB", [code, ask] {
    std::string answer;
    if (auto failure = ask(LongAsciiMessage(), answer)) return Fail(*failure);
    return Pass("sent " + code + " with 102400 ASCII bytes; answered with " + QuoteText(answer));
  }});
  checks.push_back({request + " UTF-8", [&session, code, ask] {
    static constexpr const char* kJavaHint =
        " (a string length counted in characters, UTF-16 units, while UTF-8 bytes are written: the Java codec's "
        "bug, PROTOCOL.md §3)";
    const std::string sent = code + " with " + QuoteText(kUtf8Message) + " (" + std::to_string(kUtf8Message.size()) +
                             " bytes, 11 characters)";
    std::string answer;
    if (auto failure = ask(std::string(kUtf8Message), answer)) return Fail(*failure + kJavaHint);
    // The Java codec writes its surplus bytes with the frame; give them a moment to arrive anyway.
    if (const std::size_t extra = session.link().UnrequestedBytes(std::chrono::milliseconds(200)); extra > 0) {
      session.Break("bytes beyond a reply, the stream is out of frame");
      return Fail("sent " + sent + "; answered " + QuoteText(answer) + " and then " + Bytes(extra) +
                  " beyond its frame length" + kJavaHint);
    }
    if (!IsValidUtf8(answer))
      return Fail("sent " + sent + "; answered " + Bytes(answer.size()) +
                  " that are not valid UTF-8 (multi-byte text cut short?)" + kJavaHint);
    std::string after;
    if (auto failure = ask("ping", after))
      return Fail("the ASCII message after the UTF-8 one is out of step: " + *failure + kJavaHint);
    return Pass("sent " + sent + "; answered " + QuoteText(answer) + ", valid UTF-8" +
                (IsAscii(answer) ? " (all ASCII, so its encoding of non-ASCII replies was not exercised)" : "") +
                "; the next message was still in step");
  }});
  return checks;
}

std::vector<Check> TermChecks(ProbeSession& session) {
  auto answer = [&session]() -> Outcome {
    const std::string sent = "sent kRLTerm (35), 0";
    std::string why;
    if (!session.link().Send(session.encoder().EncodeEmpty(wire::Code::kRLTerm), why))
      return Fail(sent + " failed: " + why);
    const Received got = session.link().Receive(session.reply_timeout());
    switch (got.kind) {
      case Received::Kind::kClosed:
      case Received::Kind::kSocketError:
        return Pass(sent + "; the component closed the connection without answering (" + got.detail +
                    "), which the reference core accepts");
      case Received::Kind::kTimedOut:
        return Fail(sent + "; neither an answer nor a close: " + got.detail +
                    "; expected 35, 0 (C codec), a re-send of the previous reply (Java, Python) or a close");
      case Received::Kind::kUndecodable:
        return Fail(sent + "; the answer does not frame: " + got.detail);
      case Received::Kind::kFrame: break;
    }
    if (got.code == wire::ToInt(wire::Code::kRLTerm) && got.payload.empty())
      return Pass(sent + "; answered 35, 0 (as the C codec does)");
    if (!session.last_reply_frame().empty() && got.WholeFrame() == session.last_reply_frame())
      return Pass(sent + "; re-sent its previous reply, " + DescribeFrame(got) +
                  " (as the Java and Python codecs do; the core ignores it)");
    return Fail(sent + "; answered " + DescribeFrame(got) +
                "; expected 35, 0 (C codec), a byte-exact re-send of the previous reply (Java, Python) or a close");
  };
  auto closes = [&session]() -> Outcome {
    if (!session.link().connected()) return Pass("the connection is closed");
    const Received got = session.link().Receive(session.reply_timeout());
    switch (got.kind) {
      case Received::Kind::kClosed:
      case Received::Kind::kSocketError:
        return Pass("closed the connection after answering kRLTerm");
      case Received::Kind::kTimedOut:
        return Fail("still connected after kRLTerm and its answer (" + got.detail +
                    "); the reference codecs close and exit after kRLTerm");
      case Received::Kind::kUndecodable:
        return Fail("after kRLTerm sent bytes that do not frame: " + got.detail + "; expected a close");
      case Received::Kind::kFrame: break;
    }
    return Fail("after answering kRLTerm sent " + DescribeFrame(got) + " too; expected a close");
  };
  return {{"kRLTerm answer", answer}, {"close after kRLTerm", closes}};
}

}  // namespace rlbridge::conformance
