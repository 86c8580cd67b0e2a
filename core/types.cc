#include "core/types.h"

#include <stdexcept>

namespace rlbridge {

namespace {
const char* ElementName(ElementType type) { return type == ElementType::kInt ? "int" : "double"; }
}  // namespace

std::string ProblemType::Name() const {
  return std::string("(") + ElementName(state) + " state, " + ElementName(action) + " action)";
}

std::string ProblemType::FlagName() const { return std::string(ElementName(state)) + "-" + ElementName(action); }

ProblemType ParseProblemType(std::string_view flag_name) {
  for (const ProblemType type : {ProblemTypeOf<int, int>(), ProblemTypeOf<double, int>(), ProblemTypeOf<double, double>()})
    if (type.FlagName() == flag_name) return type;
  throw std::invalid_argument("--problem-type " + std::string(flag_name) + ": expected int-int, double-int or double-double");
}

}  // namespace rlbridge
