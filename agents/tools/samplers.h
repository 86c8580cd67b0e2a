// Random draws the agents share (dotRL's ASampler and its actor-critics' action draws,
// COMPONENTS.md §3.3, §5.3, §5.4), on a component's bound Rng.
#pragma once

#include <span>

#include "core/rng.h"

namespace rlbridge {

// Box–Muller as dotRL's ASampler.SampleFromNormal: z = −ln(1 − U1), α = U2·π·2 with U1 drawn before
// U2, result mean + √(2z)·cos α · std_dev. Two draws per sample, the second of the pair is not kept,
// so a scripted stream gives dotRL's numbers.
double SampleFromNormal(Rng& rng, double mean, double std_dev);

// One draw D = U·Σw, then the first index i with D ≤ w_0 + … + w_i (dotRL's actor-critic policies);
// the last index if rounding left the cumulative sum short of D. `total` is Σw as the caller summed
// it. The weights must be non-negative and at least one long.
int SampleIndexByWeights(std::span<const double> weights, double total, Rng& rng);

}  // namespace rlbridge
