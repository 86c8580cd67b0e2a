// What a network's inputs are normalised by (COMPONENTS.md §3.1, §8 #27): the description's average
// and standard deviation of each state dimension, as dotRL did. dotRL threw on a description without
// them (ContinuousLabyrinth, every RL-Glue-fed task: a task spec carries bounds only); here such a
// dimension falls back to its bounds, average (min + max)/2 and "standard deviation" (max − min)/2,
// which maps the described range onto [−1, 1], where atan units are neither flat nor saturated.
// Only a dimension with neither statistics nor two finite, distinct bounds is an error.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace rlbridge {

struct InputNormalisation {
  std::vector<double> average;
  std::vector<double> standard_deviation;
};

// Throws std::runtime_error naming `who`, the dimension and what it lacks.
InputNormalisation NormalisationFor(const SpaceDescription<double>& space, const std::string& who);

}  // namespace rlbridge
