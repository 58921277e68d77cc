// Ceres Levenberg-Marquardt refinement of one model in the scaled internal form, and its
// parameter covariance (dense SVD, docs/method.md#fitting).
#pragma once

#include <vector>

namespace pb::fit {

struct RefinedFit {
  std::vector<double> t;           // refined internal parameters
  std::vector<double> covariance;  // (J^T W J)^{-1} in t, row-major k x k; empty if singular
  bool converged = false;
  int iterations = 0;
  const char* message = "";        // why it did not converge, or ""
};

RefinedFit refine(int model, std::vector<double> start, const std::vector<double>& xs,
                  const std::vector<double>& ys, const std::vector<double>& sqrt_w);

}  // namespace pb::fit
