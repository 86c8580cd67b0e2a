// The Student-t quantile behind the 95 % confidence intervals of aggregated runs.
#pragma once

namespace rlbridge {

// The p-quantile of Student's t with `degrees_of_freedom` (>= 1) degrees of freedom, 0 < p < 1,
// computed (not tabulated) to about 1e-10: t(0.975, 1) = 12.7062..., t(0.975, 30) = 2.0423...
double StudentTQuantile(double p, double degrees_of_freedom);

}  // namespace rlbridge
