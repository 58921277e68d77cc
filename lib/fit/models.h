// The six approximation functions of the paper's Table 2 (docs/method.md#fitting), in their public
// form y = f(x; p1..pk), as the paper prints them.
#pragma once

#include <cstdint>
#include <vector>

namespace pb::fit {

constexpr int kModelCount = 6;
constexpr int kMaxParams = 4;

// M1 p1 + p2 x; M2 quadratic; M3 cubic; M4 p1 + p2 e^{p3 x}; M5 p1 + p2 x^{p3}; M6 p1 + p2/x.
int param_count(int model);
const char* formula(int model);
// M5 and M6 are defined only for x > 0.
bool needs_positive_x(int model);
// Throws OutOfRange unless 1 <= model <= 6.
void require_model(int model);

// y = f(x; p) in the public parametrisation (e.g. to evaluate the paper's printed functions).
double evaluate_public(int model, const std::vector<double>& p, double x);

}  // namespace pb::fit
