#include "core/types.h"

namespace rlbridge {

namespace {
const char* ElementName(ElementType type) { return type == ElementType::kInt ? "int" : "double"; }
}  // namespace

std::string ProblemType::Name() const {
  return std::string("(") + ElementName(state) + " state, " + ElementName(action) + " action)";
}

}  // namespace rlbridge
