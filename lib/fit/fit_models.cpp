#include "fit/fit_models.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <string>

#include "fit/levenberg_marquardt.h"
#include "fit/model_selection.h"
#include "fit/starting_values.h"
#include "util/check.h"
#include "util/error.h"

namespace pb::fit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void validate(const std::vector<double>& x, const std::vector<double>& y,
              const std::vector<double>& w, int mask) {
  if (x.size() != y.size())
    throw Error(ErrorKind::InvalidArgument, "x and y differ in length");
  if (x.size() < 2)
    throw Error(ErrorKind::OutOfRange, "n = " + std::to_string(x.size()) +
                                           " is out of range; fitting needs at least 3 points");
  if (!w.empty() && w.size() != x.size())
    throw Error(ErrorKind::InvalidArgument, "weights and x differ in length");
  if (mask < 1 || mask > kAllModels)
    throw Error(ErrorKind::OutOfRange, "model_mask = " + std::to_string(mask) +
                                           " is out of range; it must be 1..63 (bit m-1 = model m)");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) require_finite(("x[" + std::to_string(i) + "]").c_str(), x[i]);
    if (!std::isfinite(y[i])) require_finite(("y[" + std::to_string(i) + "]").c_str(), y[i]);
    if (!w.empty() && !(std::isfinite(w[i]) && w[i] > 0))
      require_positive(("weights[" + std::to_string(i) + "]").c_str(), w[i], "1/variance");
  }
}

// Why `model` cannot be fitted to these data, or "" if it can.
std::string applicability(int model, const std::vector<double>& x, std::size_t distinct) {
  const auto k = static_cast<std::size_t>(param_count(model));
  if (x.size() < k + 1)
    return "needs at least " + std::to_string(k + 1) + " points for " + std::to_string(k) +
           " parameters, got " + std::to_string(x.size());
  if (distinct < k)
    return "needs at least " + std::to_string(k) + " distinct x values, got " + std::to_string(distinct);
  if (needs_positive_x(model))
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!(x[i] > 0))
        return "is defined only for x > 0, but x[" + std::to_string(i) + "] = " + format_number(x[i]);
  return "";
}

// The covariances of a converged fit (both empty when Ceres found J^T W J singular): of the
// internal parameters, C s2 with s2 = RSS/(n - k) in the scaled problem, and of the printed ones,
// J C J^T s2 with J = dp/dt.
void covariances(ModelFit& m, const RefinedFit& refined, const std::vector<double>& jacobian, double scaled_rss,
                 std::size_t n) {
  const int k = param_count(m.model);
  const auto kk = static_cast<std::size_t>(k * k);
  m.stderrs.assign(static_cast<std::size_t>(k), kNaN);
  m.internal_covariance.clear();
  m.covariance.clear();
  if (refined.covariance.empty()) return;
  const double s2 = scaled_rss / static_cast<double>(n - static_cast<std::size_t>(k));
  m.internal_covariance.resize(kk);
  for (std::size_t i = 0; i < kk; ++i) m.internal_covariance[i] = refined.covariance[i] * s2;
  m.covariance.assign(kk, 0.0);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      double v = 0;
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) v += jacobian[a * k + i] * refined.covariance[i * k + j] * jacobian[b * k + j];
      m.covariance[static_cast<std::size_t>(a * k + b)] = v * s2;
    }
  for (int a = 0; a < k; ++a) m.stderrs[static_cast<std::size_t>(a)] =
      std::sqrt(std::fmax(m.covariance[static_cast<std::size_t>(a * k + a)], 0.0));
}

void fit_one(ModelFit& m, const FitResult& r, const std::vector<double>& x,
             const std::vector<double>& y, const std::vector<double>& sqrt_w) {
  std::vector<double> xs(x.size()), ys(y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    xs[i] = x[i] / r.scales.x;
    ys[i] = y[i] / r.scales.y;
  }
  RefinedFit refined = refine(m.model, starting_values(m.model, xs, ys, sqrt_w), xs, ys, sqrt_w);
  m.internal = refined.t;
  m.converged = refined.converged;
  m.iterations = refined.iterations;
  if (!refined.converged) {
    m.status = ModelStatus::Failed;
    m.note = refined.message;
    return;
  }
  std::vector<double> jacobian;
  to_public(m.model, m.internal, r.scales, m.params, jacobian);
  m.residuals.resize(x.size());
  double rss = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    m.residuals[i] = y[i] - r.scales.y * internal_value(m.model, m.internal.data(), xs[i]);
    rss += sqrt_w[i] * sqrt_w[i] * m.residuals[i] * m.residuals[i];
  }
  m.rss = rss;
  covariances(m, refined, jacobian, rss / (r.scales.y * r.scales.y), x.size());
  m.exact_fit = rss <= r.rss_floor;
  m.status = ModelStatus::Ok;
  for (double p : m.params)
    if (!std::isfinite(p)) {
      m.status = ModelStatus::Degenerate;
      // M4/M5 with p3 = 0, or data so large or small that the printed form overflows (a cubic
      // in x ~ 1e-8 with y ~ 1e300): either way the fit itself is fine for pb_fit_eval.
      m.note = (m.model == 4 || m.model == 5) && m.internal[2] == 0
                   ? "p3 = 0: the model reduces to a line and its printed form does not exist"
                   : "the printed parameters overflow a double (x or y too large or too small for the printed "
                     "form); pb_fit_eval evaluates the fit in its internal form";
    }
  if (m.status == ModelStatus::Ok && refined.covariance.empty())
    m.note = "the Jacobian is rank deficient: standard errors are undefined (NaN)";
  // Whiteness on the weighted residuals ordered by x (a stable order for ties).
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> ordered;
  for (std::size_t i : order) ordered.push_back(sqrt_w[i] * m.residuals[i]);
  m.whiteness = whiteness_test(ordered, m.exact_fit);
}

}  // namespace

double evaluate_fit(const FitResult& result, int model, double x) {
  require_model(model);
  const ModelFit& m = result.models[static_cast<std::size_t>(model - 1)];
  if (m.status != ModelStatus::Ok && m.status != ModelStatus::Degenerate)
    throw Error(ErrorKind::OutOfRange, "model = M" + std::to_string(model) + " was not fitted" +
                                           (m.note.empty() ? "" : ": " + m.note));
  if (needs_positive_x(model) && !(x > 0))
    throw Error(ErrorKind::OutOfRange, "x = " + format_number(x) + " is out of range; M" +
                                           std::to_string(model) + " needs x > 0");
  return result.scales.y * internal_value(model, m.internal.data(), x / result.scales.x);
}

FitResult fit_models(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& weights, int mask) {
  validate(x, y, weights, mask);
  FitResult r;
  r.n = x.size();
  std::vector<double> sqrt_w(x.size(), 1.0);
  for (std::size_t i = 0; i < weights.size(); ++i) sqrt_w[i] = std::sqrt(weights[i]);
  double max_x = 0, max_y = 0, sum_wy2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    max_x = std::fmax(max_x, std::fabs(x[i]));
    max_y = std::fmax(max_y, std::fabs(y[i]));
    sum_wy2 += sqrt_w[i] * sqrt_w[i] * y[i] * y[i];
  }
  r.x_min = *std::min_element(x.begin(), x.end());
  r.x_max = *std::max_element(x.begin(), x.end());
  r.scales.x = max_x > 0 ? max_x : 1.0;
  r.scales.y = max_y > 0 ? max_y : 1.0;
  const double eps = std::numeric_limits<double>::epsilon();
  const double floor_rms = 100 * eps * std::sqrt(sum_wy2 / static_cast<double>(r.n));
  r.rss_floor = static_cast<double>(r.n) * floor_rms * floor_rms;
  const std::size_t distinct = std::set<double>(x.begin(), x.end()).size();

  std::string reasons;
  r.models.resize(kModelCount);
  for (int model = 1; model <= kModelCount; ++model) {
    ModelFit& m = r.models[static_cast<std::size_t>(model - 1)];
    m.model = model;
    if ((mask & (1 << (model - 1))) == 0) continue;
    const std::string why = applicability(model, x, distinct);
    if (!why.empty()) {
      m.status = ModelStatus::NotApplicable;
      m.note = "M" + std::to_string(model) + " " + why;
      reasons += (reasons.empty() ? "" : "; ") + m.note;
      continue;
    }
    fit_one(m, r, x, y, sqrt_w);
  }
  bool any_attempted = false;
  for (const ModelFit& m : r.models)
    any_attempted |= m.status != ModelStatus::NotRequested && m.status != ModelStatus::NotApplicable;
  if (!any_attempted)
    throw Error(ErrorKind::OutOfRange, "no selected model can be fitted to these data: " + reasons);
  rank_models(r);
  return r;
}

}  // namespace pb::fit
