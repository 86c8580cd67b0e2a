#include "agents/tools/input_normalisation.h"

#include <cmath>
#include <stdexcept>

namespace rlbridge {

namespace {
std::string Text(const std::optional<double>& value) { return value ? std::to_string(*value) : "none"; }
}  // namespace

InputNormalisation NormalisationFor(const SpaceDescription<double>& space, const std::string& who) {
  InputNormalisation normalisation;
  for (std::size_t i = 0; i < space.Dimensionality(); ++i) {
    const DimensionDescription<double>& d = space.dimensions[i];
    if (d.average && d.standard_deviation && *d.standard_deviation > 0 && std::isfinite(*d.standard_deviation) &&
        std::isfinite(*d.average)) {
      normalisation.average.push_back(*d.average);
      normalisation.standard_deviation.push_back(*d.standard_deviation);
    } else if (d.min && d.max && std::isfinite(*d.min) && std::isfinite(*d.max) && *d.max > *d.min) {
      normalisation.average.push_back(0.5 * (*d.max + *d.min));
      normalisation.standard_deviation.push_back(0.5 * (*d.max - *d.min));
    } else {
      throw std::runtime_error(who + " normalises its network inputs by each state dimension's average and standard "
                                     "deviation (or else by finite bounds); dimension " + std::to_string(i) +
                               " has average " + Text(d.average) + ", standard deviation " +
                               Text(d.standard_deviation) + ", bounds [" + Text(d.min) + ", " + Text(d.max) +
                               "]; describe one of the two for that dimension");
    }
  }
  return normalisation;
}

}  // namespace rlbridge
