// Parse against the reference parsers' results on every string of
// ../shared/interop/taskspecs/{taskspec_cases,probe_edge_cases}.json (what each field means:
// that folder's README.md), and against the strings in ../shared/golden/taskspec_strings.txt.
//
// The reference is the C parser (decode_taskspec). Where we part from it on purpose the expected
// value is written here with the reason, and the Java and Python parsers' results are the witness.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "codec/taskspec/taskspec.h"
#include "tests/support/shared_data.h"

namespace rlbridge::taskspec {
namespace {

using nlohmann::json;

const std::filesystem::path kSharedDir = RLBRIDGE_SHARED_DIR;

// Loads a shared file, or says why not (the caller then skips).
std::optional<std::string> ReadShared(const std::filesystem::path& relative, std::string& why_not) {
  const std::filesystem::path path = kSharedDir / relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why_not = "shared reference data not found at " + path.string() +
              " (the shared/ folder beside the checkout; set RLBRIDGE_SHARED_DIR to point elsewhere)";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The "cases" array of a file in interop/taskspecs/, or nullopt with the reason in why_not.
std::optional<json> LoadCases(const std::string& file, std::string& why_not) {
  const auto text = ReadShared(std::filesystem::path("interop/taskspecs") / file, why_not);
  if (!text) return std::nullopt;
  return json::parse(*text).at("cases");
}

// A bound as the JSON writes it: a number, "NEGINF" / "POSINF" / "UNSPEC", or for C's numeric
// infinities "-inf(numeric)" / "inf(numeric)".
template <typename T>
Bound<T> BoundFromJson(const json& value) {
  if (value.is_number()) return value.get<T>();
  const std::string word = value.get<std::string>();
  if (word == "NEGINF") return Bound<T>::NegInf();
  if (word == "POSINF") return Bound<T>::PosInf();
  if (word == "UNSPEC") return Bound<T>::Unspec();
  if constexpr (std::is_same_v<T, double>) {
    if (word == "-inf(numeric)") return -std::numeric_limits<double>::infinity();
    if (word == "inf(numeric)") return std::numeric_limits<double>::infinity();
  }
  ADD_FAILURE() << "unknown bound in the JSON: " << value;
  return Bound<T>::Unspec();
}

// [[repeat, min, max], ...]: the tuples as written.
template <typename T>
std::vector<RepeatedRange<T>> TuplesFromJson(const json& tuples) {
  std::vector<RepeatedRange<T>> out;
  for (const json& tuple : tuples) {
    out.push_back({tuple.at(0).get<std::int32_t>(), {BoundFromJson<T>(tuple.at(1)), BoundFromJson<T>(tuple.at(2))}});
  }
  return out;
}

// [[min, max], ...]: one entry per dimension (the Java and Python parsers' view).
template <typename T>
std::vector<Range<T>> DimensionsFromJson(const json& dimensions) {
  std::vector<Range<T>> out;
  for (const json& dimension : dimensions) {
    out.push_back({BoundFromJson<T>(dimension.at(0)), BoundFromJson<T>(dimension.at(1))});
  }
  return out;
}

template <typename T>
std::vector<Range<T>> DimensionsByAccessor(std::size_t count, Range<T> (Space::*accessor)(std::size_t) const,
                                           const Space& space) {
  std::vector<Range<T>> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back((space.*accessor)(i));
  return out;
}

// Our value against the C parser's decoded fields.
void ExpectMatchesCParser(const TaskSpec& ours, const json& c) {
  const std::string problem_type = c.at("problem_type");
  if (problem_type == "other") {
    // C reports only the class; we keep the word too (checked in taskspec_parse_test.cc).
    EXPECT_EQ(ours.problem_kind(), ProblemKind::kOther) << ours.problem_type;
  } else {
    EXPECT_EQ(ours.problem_type, problem_type);
    EXPECT_EQ(ours.problem_kind(), problem_type == "episodic" ? ProblemKind::kEpisodic : ProblemKind::kContinuing);
  }
  EXPECT_EQ(ours.discount_factor, c.at("discount_factor").get<double>());
  EXPECT_EQ(ours.observations.ints, TuplesFromJson<std::int32_t>(c.at("obs_ints")));
  EXPECT_EQ(ours.observations.doubles, TuplesFromJson<double>(c.at("obs_doubles")));
  EXPECT_EQ(ours.actions.ints, TuplesFromJson<std::int32_t>(c.at("act_ints")));
  EXPECT_EQ(ours.actions.doubles, TuplesFromJson<double>(c.at("act_doubles")));
  EXPECT_EQ(ours.ObservationCharCount(), c.at("obs_charcount").get<std::int32_t>());
  EXPECT_EQ(ours.ActionCharCount(), c.at("act_charcount").get<std::int32_t>());
  EXPECT_EQ(ours.NumIntObservations(), c.at("num_int_obs_dims").get<std::size_t>());
  EXPECT_EQ(ours.NumDoubleObservations(), c.at("num_double_obs_dims").get<std::size_t>());
  EXPECT_EQ(ours.NumIntActions(), c.at("num_int_act_dims").get<std::size_t>());
  EXPECT_EQ(ours.NumDoubleActions(), c.at("num_double_act_dims").get<std::size_t>());
  EXPECT_EQ(ours.reward, (DoubleRange{BoundFromJson<double>(c.at("reward").at(0)),
                                      BoundFromJson<double>(c.at("reward").at(1))}));
  if (c.at("extra").is_null()) {
    EXPECT_EQ(ours.extra, std::nullopt);
  } else {
    EXPECT_EQ(ours.extra, c.at("extra").get<std::string>());
  }
}

// Our per-dimension accessors against the Python parser's per-dimension lists.
void ExpectDimensionsMatchPython(const TaskSpec& ours, const json& python) {
  EXPECT_EQ(DimensionsByAccessor(ours.NumIntObservations(), &Space::IntDimension, ours.observations),
            DimensionsFromJson<std::int32_t>(python.at("obs_int_dims")));
  EXPECT_EQ(DimensionsByAccessor(ours.NumDoubleObservations(), &Space::DoubleDimension, ours.observations),
            DimensionsFromJson<double>(python.at("obs_double_dims")));
  EXPECT_EQ(DimensionsByAccessor(ours.NumIntActions(), &Space::IntDimension, ours.actions),
            DimensionsFromJson<std::int32_t>(python.at("act_int_dims")));
  EXPECT_EQ(DimensionsByAccessor(ours.NumDoubleActions(), &Space::DoubleDimension, ours.actions),
            DimensionsFromJson<double>(python.at("act_double_dims")));
  EXPECT_EQ(ours.ObservationCharCount(), python.at("obs_charcount").get<std::int32_t>());
  EXPECT_EQ(ours.ActionCharCount(), python.at("act_charcount").get<std::int32_t>());
}

// Python's reward is [[min, max]] and Java's [min, max]; Java's int dimensions come as numbers.
void ExpectMatchesJavaAndPython(const TaskSpec& ours, const json& java, const json& python) {
  ExpectDimensionsMatchPython(ours, python);
  const auto int_obs = DimensionsByAccessor(ours.NumIntObservations(), &Space::IntDimension, ours.observations);
  const auto double_obs = DimensionsByAccessor(ours.NumDoubleObservations(), &Space::DoubleDimension, ours.observations);
  EXPECT_EQ(int_obs, DimensionsFromJson<std::int32_t>(java.at("obs_int_dims")));
  EXPECT_EQ(double_obs, DimensionsFromJson<double>(java.at("obs_double_dims")));
  EXPECT_EQ(ours.reward, (DimensionsFromJson<double>(python.at("reward")).at(0)));
  EXPECT_EQ(ours.extra, java.at("extra").get<std::string>());
}

// Where our result deliberately differs from the C parser's: (file, id) -> the tuples we keep.
// TASKSPEC.md "Bugs with repeated tuples": C reads the min of (k min max) as if it were a max, so
// it rejects (2 NEGINF 5) and turns (2 UNSPEC 5) into (2 UNSPEC UNSPEC). We read (k min max) as
// the template defines it; the Java and Python parsers do too and are checked as the witness.
struct Deviation {
  std::vector<RepeatedRange<std::int32_t>> obs_ints;
  std::vector<RepeatedRange<double>> obs_doubles;
};
const std::map<std::pair<std::string, int>, Deviation>& Deviations() {
  static const auto* const deviations = new std::map<std::pair<std::string, int>, Deviation>{
      {{"probe_edge_cases.json", 17}, {{{2, {IntBound::NegInf(), 5}}}, {}}},         // C: -1
      {{"probe_edge_cases.json", 18}, {{}, {{2, {DoubleBound::NegInf(), 5.0}}}}},    // C: -1
      {{"probe_edge_cases.json", 19}, {{{2, {IntBound::Unspec(), 5}}}, {}}},         // C: (2 UNSPEC UNSPEC)
  };
  return *deviations;
}

// Strings that end after REWARDS with no EXTRA: C and Python reject them, we read them as "no
// extra" (with Java) because the reference C encoder and dotRL's encoder write them (taskspec.cc).
const std::map<std::pair<std::string, int>, std::vector<RepeatedRange<std::int32_t>>>& AcceptedWithoutExtra() {
  static const auto* const accepted = new std::map<std::pair<std::string, int>, std::vector<RepeatedRange<std::int32_t>>>{
      {{"probe_edge_cases.json", 7}, {{1, {0, 1}}}},
  };
  return *accepted;
}

// Where the C parser rejects (-1) a string that starts with VERSION RL-Glue-3.0: the text our
// error points at (its first occurrence; empty = end of input) and a word of what we expected.
const std::map<std::pair<std::string, int>, std::pair<std::string, std::string>>& ExpectedErrors() {
  static const auto* const errors = new std::map<std::pair<std::string, int>, std::pair<std::string, std::string>>{
      {{"taskspec_cases.json", 17}, {"0 -0.07 0.07", "repeat count"}},
      {{"probe_edge_cases.json", 5}, {"POSINF", "minimum"}},
      {{"probe_edge_cases.json", 9}, {"1.5", "discount factor"}},
      {{"probe_edge_cases.json", 10}, {"-1", "char count"}},
      {{"probe_edge_cases.json", 12}, {"1) EXTRA", "REWARDS takes exactly (min max)"}},
      {{"probe_edge_cases.json", 16}, {"3) ACTIONS", "')' closing the range"}},
  };
  return *errors;
}

// The strings C rejects that are not Task Spec 3.0 at all: the pre-3.0 colon formats and the
// codec test environments' "sample task spec". We return NotTaskSpec3 (no version) so callers pass
// them through, as the core and the codecs do (TASKSPEC.md "Role in the protocol").
bool IsNotTaskSpec3AtAll(const json& test_case) {
  return test_case.value("legacy_pre_3_0_format", false) || test_case.at("spec") == "sample task spec";
}

void CheckCase(const std::string& file, const json& test_case) {
  const int id = test_case.at("id");
  const std::string spec_text = test_case.at("spec");
  const json& c = test_case.at("c_parser");
  SCOPED_TRACE(file + " case " + std::to_string(id) + ": " + spec_text);
  const ParseResult result = Parse(spec_text);
  const auto key = std::make_pair(file, id);

  if (auto accepted = AcceptedWithoutExtra().find(key); accepted != AcceptedWithoutExtra().end()) {
    const auto* ours = std::get_if<TaskSpec>(&result);
    ASSERT_NE(ours, nullptr);
    EXPECT_EQ(ours->observations.ints, accepted->second);
    EXPECT_FALSE(ours->extra.has_value());
    EXPECT_EQ(test_case.at("java_parser").at("extra"), "");  // the witness: Java reads it too
    return;
  }
  if (auto deviation = Deviations().find(key); deviation != Deviations().end()) {
    const auto* ours = std::get_if<TaskSpec>(&result);
    ASSERT_NE(ours, nullptr);
    EXPECT_EQ(ours->observations.ints, deviation->second.obs_ints);
    EXPECT_EQ(ours->observations.doubles, deviation->second.obs_doubles);
    ExpectMatchesJavaAndPython(*ours, test_case.at("java_parser"), test_case.at("python_parser"));
    return;
  }
  switch (c.at("decode_result").get<int>()) {
    case 0: {
      const auto* ours = std::get_if<TaskSpec>(&result);
      ASSERT_NE(ours, nullptr) << (std::holds_alternative<ParseError>(result)
                                       ? std::get<ParseError>(result).Message()
                                       : std::string("NotTaskSpec3"));
      ExpectMatchesCParser(*ours, c);
      if (test_case.at("python_parser").at("valid") == true) {
        ExpectDimensionsMatchPython(*ours, test_case.at("python_parser"));
      }
      break;
    }
    case 1:
      EXPECT_EQ(result, ParseResult(NotTaskSpec3{spec_text, c.at("version").get<std::string>()}));
      break;
    case -1: {
      if (IsNotTaskSpec3AtAll(test_case)) {
        EXPECT_EQ(result, ParseResult(NotTaskSpec3{spec_text, std::nullopt}));
        break;
      }
      const auto* error = std::get_if<ParseError>(&result);
      ASSERT_NE(error, nullptr);
      const auto expected = ExpectedErrors().find(key);
      ASSERT_NE(expected, ExpectedErrors().end()) << "no expected error listed for " << error->Message();
      const auto& [at_text, mentions] = expected->second;
      const std::size_t at = at_text.empty() ? spec_text.size() : spec_text.find(at_text);
      EXPECT_EQ(error->byte, at) << error->Message();
      EXPECT_NE(error->expected.find(mentions), std::string::npos) << error->Message();
      break;
    }
    default:
      ADD_FAILURE() << "unknown decode_result " << c.at("decode_result");
  }
}

// Checks every case of one file; returns how many it checked.
int CheckCaseFile(const std::string& file, const json& cases) {
  int checked = 0;
  for (const json& test_case : cases) {
    CheckCase(file, test_case);
    ++checked;
  }
  return checked;
}

TEST(TaskSpecReferenceCases, EveryCollectedStringParsesAsTheReferenceParsersSay) {
  std::string cases_why_not;
  const std::optional<json> cases = LoadCases("taskspec_cases.json", cases_why_not);
  if (!cases) RLBRIDGE_SHARED_DATA_MISSING(cases_why_not);
  EXPECT_EQ(CheckCaseFile("taskspec_cases.json", *cases), 26);
}

TEST(TaskSpecReferenceCases, EveryProbeStringParsesAsTheReferenceParsersSay) {
  std::string cases_why_not;
  const std::optional<json> cases = LoadCases("probe_edge_cases.json", cases_why_not);
  if (!cases) RLBRIDGE_SHARED_DATA_MISSING(cases_why_not);
  EXPECT_EQ(CheckCaseFile("probe_edge_cases.json", *cases), 19);
}

void CheckRoundTripOfEveryParsedCase(const json& cases) {
  for (const json& test_case : cases) {
    const std::string spec_text = test_case.at("spec");
    SCOPED_TRACE(spec_text);
    const ParseResult result = Parse(spec_text);
    if (const auto* spec = std::get_if<TaskSpec>(&result)) {
      EXPECT_EQ(Validate(*spec), std::nullopt);
      EXPECT_EQ(Parse(Emit(*spec)), result) << Emit(*spec);
    }
  }
}

TEST(TaskSpecReferenceCases, EmitOfEveryParsedCaseParsesBackEqual) {
  std::string cases_why_not;
  const std::optional<json> cases = LoadCases("taskspec_cases.json", cases_why_not);
  if (!cases) RLBRIDGE_SHARED_DATA_MISSING(cases_why_not);
  std::string probes_why_not;
  const std::optional<json> probes = LoadCases("probe_edge_cases.json", probes_why_not);
  if (!probes) RLBRIDGE_SHARED_DATA_MISSING(probes_why_not);
  CheckRoundTripOfEveryParsedCase(*cases);
  CheckRoundTripOfEveryParsedCase(*probes);
}

// The C encoder's output (`encoded`) parses to the values C decoded from it. Without an extra it
// omits EXTRA, which C itself then rejects (encoded_redecode_result -1); we read it as no extra.
void CheckReferenceEncoderOutputs(const json& cases) {
  for (const json& test_case : cases) {
    const json& c = test_case.at("c_parser");
    if (c.at("decode_result") != 0) continue;
    const std::string encoded = c.at("encoded");
    SCOPED_TRACE(encoded);
    if (c.at("extra").is_null()) {
      EXPECT_EQ(c.at("encoded_redecode_result"), -1);
      const ParseResult result = Parse(encoded);
      ASSERT_TRUE(std::holds_alternative<TaskSpec>(result));
      ExpectMatchesCParser(std::get<TaskSpec>(result), c);
      EXPECT_EQ(Parse(encoded + "EXTRA"), result);
    } else {
      EXPECT_EQ(c.at("encoded_redecode_result"), 0);
      const ParseResult result = Parse(encoded);
      ASSERT_TRUE(std::holds_alternative<TaskSpec>(result));
      ExpectMatchesCParser(std::get<TaskSpec>(result), c);
    }
  }
}

TEST(TaskSpecReferenceCases, ReferenceEncoderOutputsParseToTheSameValues) {
  std::string cases_why_not;
  const std::optional<json> cases = LoadCases("taskspec_cases.json", cases_why_not);
  if (!cases) RLBRIDGE_SHARED_DATA_MISSING(cases_why_not);
  std::string probes_why_not;
  const std::optional<json> probes = LoadCases("probe_edge_cases.json", probes_why_not);
  if (!probes) RLBRIDGE_SHARED_DATA_MISSING(probes_why_not);
  CheckReferenceEncoderOutputs(*cases);
  CheckReferenceEncoderOutputs(*probes);
}

// Our canonical form is the C encoder's wherever C's is exact: same order, single spaces, repeat
// count only above 1, and the values in the cases print the same in %g and shortest form. It
// differs by design in the trailing EXTRA (always written), the problem-type word (C writes
// "other"), and the repeated-tuple cases above.
void CheckEmitAgainstReferenceEncoder(const std::string& file, const json& cases) {
  for (const json& test_case : cases) {
    const json& c = test_case.at("c_parser");
    if (c.at("decode_result") != 0 || c.at("problem_type") == "other" ||
        Deviations().contains({file, test_case.at("id").get<int>()})) {
      continue;
    }
    const std::string encoded = c.at("encoded");
    const ParseResult result = Parse(test_case.at("spec").get<std::string>());
    ASSERT_TRUE(std::holds_alternative<TaskSpec>(result)) << encoded;
    EXPECT_EQ(Emit(std::get<TaskSpec>(result)), c.at("extra").is_null() ? encoded + "EXTRA" : encoded);
  }
}

TEST(TaskSpecReferenceCases, EmitMatchesTheReferenceEncoderWhereItsOutputParses) {
  std::string cases_why_not;
  const std::optional<json> cases = LoadCases("taskspec_cases.json", cases_why_not);
  if (!cases) RLBRIDGE_SHARED_DATA_MISSING(cases_why_not);
  std::string probes_why_not;
  const std::optional<json> probes = LoadCases("probe_edge_cases.json", probes_why_not);
  if (!probes) RLBRIDGE_SHARED_DATA_MISSING(probes_why_not);
  CheckEmitAgainstReferenceEncoder("taskspec_cases.json", *cases);
  CheckEmitAgainstReferenceEncoder("probe_edge_cases.json", *probes);
}

// dotRL's TaskSpecStringEncoder writes no EXTRA when there is no extra text (COMPONENTS.md §6.4);
// we read its strings as specs without extra, and our canonical form is them plus " EXTRA".
TEST(TaskSpecReferenceCases, DotRlEncoderStringsParseWithoutTheExtraKeyword) {
  std::string why_not;
  const auto text = ReadShared("golden/taskspec_strings.txt", why_not);
  if (!text) RLBRIDGE_SHARED_DATA_MISSING(why_not);
  std::istringstream lines(*text);
  std::string line;
  int checked = 0;
  while (std::getline(lines, line)) {
    constexpr std::string_view kEnd = "|END";
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos || !line.ends_with(kEnd)) continue;  // EXCEPTION and parser-note lines
    const std::string spec_text = line.substr(colon + 2, line.size() - colon - 2 - kEnd.size());
    SCOPED_TRACE(line);
    const ParseResult parsed = Parse(spec_text);
    ASSERT_TRUE(std::holds_alternative<TaskSpec>(parsed));
    EXPECT_EQ(Parse(spec_text + " EXTRA"), parsed);
    const TaskSpec& spec = std::get<TaskSpec>(parsed);
    EXPECT_GT(spec.NumIntObservations() + spec.NumDoubleObservations(), 0u);
    EXPECT_EQ(spec.NumIntActions(), 1u);
    EXPECT_EQ(Emit(spec), spec_text + " EXTRA");
    ++checked;
  }
  EXPECT_EQ(checked, 5);  // CartPoleSwingUp, MountainCar, Grid(Simple), ContinuousLabyrinth, Pinball
}

}  // namespace
}  // namespace rlbridge::taskspec
