// libFuzzer target for the Task Spec 3.0 parser: any bytes either parse, are passed on as
// NotTaskSpec3 verbatim, or give an error inside the input; whatever parses must survive
// Emit -> Parse unchanged, and Emit must be canonical (a second Emit gives the same text).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "codec/taskspec/taskspec.h"

namespace {

using namespace rlbridge::taskspec;

[[noreturn]] void Violated(const char* what, std::string_view input, std::string_view detail) {
  std::fprintf(stderr, "fuzz_taskspec: %s\n  input:  %.*s\n  detail: %.*s\n", what, static_cast<int>(input.size()),
               input.data(), static_cast<int>(detail.size()), detail.data());
  std::abort();
}

void CheckSpec(const TaskSpec& spec, std::string_view input) {
  if (auto problem = Validate(spec)) Violated("Parse returned a spec that Validate rejects", input, *problem);
  const std::string emitted = Emit(spec);
  const ParseResult reparsed = Parse(emitted);
  const auto* again = std::get_if<TaskSpec>(&reparsed);
  if (!again) {
    const auto* error = std::get_if<ParseError>(&reparsed);
    Violated("Emit output does not parse", input, emitted + (error ? "\n  error:  " + error->Message() : ""));
  }
  if (!(*again == spec)) Violated("Parse(Emit(spec)) != spec", input, emitted);
  if (Emit(*again) != emitted) Violated("Emit is not canonical", input, emitted);
  // The per-dimension accessors agree with the counts (bounded: a repeat count can claim 2^31).
  for (std::size_t i = 0; i < spec.NumIntObservations() && i < 64; ++i) (void)spec.IntObservation(i);
  for (std::size_t i = 0; i < spec.NumDoubleActions() && i < 64; ++i) (void)spec.DoubleAction(i);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const ParseResult result = Parse(input);
  if (const auto* spec = std::get_if<TaskSpec>(&result)) {
    CheckSpec(*spec, input);
  } else if (const auto* other = std::get_if<NotTaskSpec3>(&result)) {
    if (other->text != input) Violated("NotTaskSpec3 did not keep the input verbatim", input, other->text);
  } else {
    const ParseError& error = std::get<ParseError>(result);
    if (error.byte > size) Violated("error position past the end of the input", input, error.Message());
  }
  return 0;
}
