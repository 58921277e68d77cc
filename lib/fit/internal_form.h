// The forms the fitter works in. Data are scaled (x~ = x/sx, y~ = y/sy) so that sigma given in
// metres (1e-7..1e-3) or millimetres conditions the problem equally, and the exponential and
// power models are written so that they stay finite as p3 -> 0 (docs/method.md#fitting):
//   M4: y~ = t0 + t1 E(t2, x~),      M5: y~ = t0 + t1 E(t2, ln x~),   E(c, u) = (e^{cu} - 1)/c,
// which tends to t0 + t1 u (a line) as c -> 0 instead of blowing up as p1 + p2 e^{p3 x} does.
// Polynomials and M6 are linear in t. to_public() maps t back to the paper's p1..pk, with the
// Jacobian used to carry the covariance over.
#pragma once

#include <cmath>
#include <vector>

#include "fit/models.h"

namespace pb::fit {

// E(c, u) = expm1(c u)/c, with its series where c u is tiny so that c = 0 is a regular point.
template <class T>
T exp_ratio(const T& c, const T& u) {
  using std::abs;
  using std::expm1;
  const T cu = c * u;
  if (abs(cu) < T(1e-5)) return u * (T(1) + cu * (T(0.5) + cu * T(1.0 / 6.0)));
  return expm1(cu) / c;
}

// y~ for scaled x~ (> 0 for M5/M6).
template <class T>
T internal_value(int model, const T* t, double xs) {
  using std::log;
  switch (model) {
    case 1: return t[0] + t[1] * xs;
    case 2: return t[0] + xs * (t[1] + xs * t[2]);
    case 3: return t[0] + xs * (t[1] + xs * (t[2] + xs * t[3]));
    case 4: return t[0] + t[1] * exp_ratio(t[2], T(xs));
    case 5: return t[0] + t[1] * exp_ratio(t[2], T(log(xs)));
    default: return t[0] + t[1] / xs;
  }
}

struct Scales {
  double x = 1;  // sx
  double y = 1;  // sy
};

// Public parameters p and dp/dt (row-major k x k). p may be infinite for M4/M5 at t2 = 0 exactly
// (the model is then a line and its public form does not exist).
void to_public(int model, const std::vector<double>& t, const Scales& s, std::vector<double>& p,
               std::vector<double>& jacobian);

}  // namespace pb::fit
