// Whiteness of residuals (docs/method.md#fitting; the paper's reference [25], Ljung): are the
// residuals of a fit, ordered by x, free of structure the model missed?
#pragma once

#include <vector>

namespace pb::fit {

enum class WhitenessVerdict {
  White,          // zeta <= chi^2_0.95(M)
  NotWhite,       // zeta > chi^2_0.95(M): the model misses a trend
  ExactFit,       // residuals are round-off: no verdict ("numerically exact fit")
  TooFewPoints,   // N < 5 gives M = 0 lags
};

struct WhitenessResult {
  WhitenessVerdict verdict = WhitenessVerdict::TooFewPoints;
  int lags = 0;                   // M = min(10, floor(N/5))
  double zeta = 0;                // N sum_{k=1..M} r_k^2
  double zeta_critical = 0;       // chi^2_0.95(M)
  double ljung_box_q = 0;         // N(N+2) sum r_k^2/(N-k)
  double ljung_box_p = 1;         // P(chi^2(M) > Q)
  double band = 0;                // 1.96/sqrt(N), the per-lag 95 % band for r_k
  int lags_outside_band = 0;      // how many |r_k| exceed the band
  std::vector<double> autocorrelation;  // r_1..r_M
};

// `residuals` in the order of increasing x; `exact_fit` says the fit is at round-off level.
WhitenessResult whiteness_test(const std::vector<double>& residuals, bool exact_fit);

}  // namespace pb::fit
