#include "fit/whiteness.h"

#include <algorithm>
#include <cmath>

#include "fit/chi_square.h"

namespace pb::fit {

WhitenessResult whiteness_test(const std::vector<double>& e, bool exact_fit) {
  WhitenessResult w;
  const int n = static_cast<int>(e.size());
  w.lags = std::min(10, n / 5);
  w.band = n > 0 ? 1.96 / std::sqrt(static_cast<double>(n)) : 0;
  if (exact_fit) {
    w.verdict = WhitenessVerdict::ExactFit;
    return w;
  }
  if (w.lags < 1) return w;
  // c_k = (1/N) sum_{t} e_t e_{t+k}; r_k = c_k / c_0 (docs/method.md#fitting).
  auto c = [&](int k) {
    double s = 0;
    for (int t = 0; t + k < n; ++t) s += e[t] * e[t + k];
    return s / n;
  };
  const double c0 = c(0);
  if (!(c0 > 0)) {
    w.verdict = WhitenessVerdict::ExactFit;
    return w;
  }
  double sum_r2 = 0, sum_lb = 0;
  for (int k = 1; k <= w.lags; ++k) {
    const double r = c(k) / c0;
    w.autocorrelation.push_back(r);
    sum_r2 += r * r;
    sum_lb += r * r / (n - k);
    if (std::fabs(r) > w.band) ++w.lags_outside_band;
  }
  w.zeta = n * sum_r2;
  w.zeta_critical = chi_square_quantile(0.95, w.lags);
  w.ljung_box_q = static_cast<double>(n) * (n + 2) * sum_lb;
  w.ljung_box_p = chi_square_survival(w.ljung_box_q, w.lags);
  w.verdict = w.zeta <= w.zeta_critical ? WhitenessVerdict::White : WhitenessVerdict::NotWhite;
  return w;
}

}  // namespace pb::fit
