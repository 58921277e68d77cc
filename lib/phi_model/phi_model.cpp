#include "phi_model/phi_model.h"

#include <ceres/jet.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "fit/models.h"
#include "phi_model/quantities.h"
#include "util/check.h"
#include "util/error.h"

namespace pb::phi {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t index(int k, int i, int j) { return static_cast<std::size_t>(i * k + j); }

// M * C * M^T for k x k row-major matrices.
std::vector<double> congruence(const std::vector<double>& M, const std::vector<double>& C, int k) {
  std::vector<double> out(static_cast<std::size_t>(k * k), 0.0);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      double v = 0;
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) v += M[index(k, a, i)] * C[index(k, i, j)] * M[index(k, b, j)];
      out[index(k, a, b)] = v;
    }
  return out;
}

// The internal parameters of a printed function with unit scales, and dt/dp (row-major):
// M1-M3, M6 t = p; M4 p1 + p2 e^{p3 x} = (p1 + p2) + p2 p3 E(p3, x), M5 the same with ln x.
void internal_of_printed(int model, const std::vector<double>& p, std::vector<double>& t,
                         std::vector<double>& jacobian) {
  const int k = fit::param_count(model);
  t = p;
  jacobian.assign(static_cast<std::size_t>(k * k), 0.0);
  for (int i = 0; i < k; ++i) jacobian[index(k, i, i)] = 1;
  if (model == 4 || model == 5) {
    t[0] = p[0] + p[1];
    t[1] = p[1] * p[2];
    t[2] = p[2];
    jacobian[index(k, 0, 1)] = 1;
    jacobian[index(k, 1, 1)] = p[2];
    jacobian[index(k, 1, 2)] = p[1];
  }
}

std::string range_text(double lo, double hi) { return "[" + format_number(lo) + ", " + format_number(hi) + "]"; }

}  // namespace

double length_power(double d_mean, int power) {
  double r = 1;
  for (int i = 0; i < std::abs(power); ++i) r *= d_mean;
  return power >= 0 ? r : 1 / r;
}

double function_value(const Function& f, double x) {
  return f.scales.y * fit::internal_value(f.model, f.t.data(), x / f.scales.x);
}

double function_value(const Function& f, double x, double& sd) {
  const int k = fit::param_count(f.model);
  if (f.covariance.empty()) {
    sd = kNaN;
    return function_value(f, x);
  }
  using Jet = ceres::Jet<double, fit::kMaxParams>;
  Jet t[fit::kMaxParams];
  for (int j = 0; j < k; ++j) t[j] = Jet(f.t[static_cast<std::size_t>(j)], j);
  const Jet y = fit::internal_value(f.model, t, x / f.scales.x);
  double variance = 0;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) variance += y.v[i] * f.covariance[index(k, i, j)] * y.v[j];
  sd = f.scales.y * std::sqrt(std::fmax(variance, 0.0));
  return f.scales.y * y.a;
}

std::vector<double> printed_params(const Function& f) {
  std::vector<double> p, jacobian;
  fit::to_public(f.model, f.t, f.scales, p, jacobian);
  return p;
}

std::vector<double> printed_covariance(const Function& f) {
  if (f.covariance.empty()) return {};
  std::vector<double> p, jacobian;
  fit::to_public(f.model, f.t, f.scales, p, jacobian);
  return congruence(jacobian, f.covariance, fit::param_count(f.model));
}

void require_covariance(const std::vector<double>& c, int k, ErrorKind kind, const std::string& what) {
  if (c.size() != static_cast<std::size_t>(k * k))
    throw Error(kind, what + " has " + std::to_string(c.size()) + " values; it must have " +
                          std::to_string(k * k) + " (k x k for k = " + std::to_string(k) + " parameters)");
  Eigen::MatrixXd m(k, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double v = c[index(k, i, j)];
      if (!std::isfinite(v))
        throw Error(kind, what + "[" + std::to_string(i) + "][" + std::to_string(j) + "] = " + format_number(v) +
                              " is not a finite number");
      m(i, j) = v;
    }
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < i; ++j)
      if (std::fabs(m(i, j) - m(j, i)) > 1e-9 * (std::fabs(m(i, j)) + std::fabs(m(j, i))) + 1e-300)
        throw Error(kind, what + " is not symmetric: [" + std::to_string(i) + "][" + std::to_string(j) +
                              "] = " + format_number(m(i, j)) + " but [" + std::to_string(j) + "][" +
                              std::to_string(i) + "] = " + format_number(m(j, i)));
  const Eigen::LLT<Eigen::MatrixXd> llt(m);
  bool positive = llt.info() == Eigen::Success;
  for (int i = 0; positive && i < k; ++i) positive = m(i, i) > 0;
  if (!positive) throw Error(kind, what + " is not positive definite (a covariance must be)");
}

Function function_from_fit(const fit::FitResult& r, int model, double x_unit, double d_ref, int power) {
  fit::require_model(model);
  require_positive("x_unit", x_unit, "metres");
  require_positive("d_mean", d_ref, "metres");
  const fit::ModelFit& m = r.models[static_cast<std::size_t>(model - 1)];
  if (m.status != fit::ModelStatus::Ok)
    throw Error(ErrorKind::OutOfRange, "fit_model = M" + std::to_string(model) +
                                           (m.status == fit::ModelStatus::Degenerate
                                                ? " is degenerate (its printed form does not exist)"
                                                : " was not fitted") +
                                           (m.note.empty() ? std::string() : ": " + m.note));
  Function f;
  f.model = model;
  f.t = m.internal;
  f.covariance = m.internal_covariance;
  // x_fit = sigma/x_unit = x d_ref/x_unit, y = y_fit/d_ref^p.
  f.scales.x = r.scales.x * x_unit / d_ref;
  f.scales.y = r.scales.y / length_power(d_ref, power);
  f.x_min = r.x_min * x_unit / d_ref;
  f.x_max = r.x_max * x_unit / d_ref;
  f.n_points = static_cast<long long>(r.n);
  switch (m.whiteness.verdict) {
    case fit::WhitenessVerdict::White: f.whiteness = "white"; break;
    case fit::WhitenessVerdict::NotWhite: f.whiteness = "not white"; break;
    case fit::WhitenessVerdict::ExactFit: f.whiteness = "exact fit"; break;
    case fit::WhitenessVerdict::TooFewPoints: f.whiteness = "too few points"; break;
  }
  if (!std::isfinite(f.scales.x) || !std::isfinite(f.scales.y) || !(f.scales.x > 0) || !(f.scales.y > 0))
    throw Error(ErrorKind::NumericalFailure, "the fit's scales overflow when made dimensionless (x_unit = " +
                                                 format_number(x_unit) + ", d_mean = " + format_number(d_ref) + ")");
  return f;
}

Function function_from_printed(int model, const std::vector<double>& params, const std::vector<double>& covariance,
                               double x_unit, double d_ref, int power, double x_min, double x_max,
                               long long n_points) {
  fit::require_model(model);
  const int k = fit::param_count(model);
  require_positive("x_unit", x_unit, "metres");
  require_positive("d_mean", d_ref, "metres");
  if (params.size() != static_cast<std::size_t>(k))
    throw Error(ErrorKind::OutOfRange, "n_params = " + std::to_string(params.size()) + " is out of range; M" +
                                           std::to_string(model) + " has " + std::to_string(k) + " parameters");
  for (int i = 0; i < k; ++i) require_finite(("params[" + std::to_string(i) + "]").c_str(), params[static_cast<std::size_t>(i)]);
  if ((model == 4 || model == 5) && params[2] == 0)
    throw Error(ErrorKind::InvalidArgument, "params[2] = 0: M" + std::to_string(model) +
                                                " with p3 = 0 is a constant; give it as M1 with p2 = 0");
  if (!covariance.empty()) require_covariance(covariance, k, ErrorKind::InvalidArgument, "covariance");
  require_finite("x_min", x_min);
  require_finite("x_max", x_max);
  if (!(x_min <= x_max))
    throw Error(ErrorKind::OutOfRange, "x_min = " + format_number(x_min) + " is out of range; it must be <= x_max = " +
                                           format_number(x_max));
  if (fit::needs_positive_x(model) && !(x_min > 0))
    throw Error(ErrorKind::OutOfRange, "x_min = " + format_number(x_min) + " is out of range; M" +
                                           std::to_string(model) + " is defined only for x > 0");
  if (n_points < 0)
    throw Error(ErrorKind::OutOfRange, "n_points = " + std::to_string(n_points) + " is out of range; it must be >= 0");
  Function f;
  f.model = model;
  std::vector<double> jacobian;
  internal_of_printed(model, params, f.t, jacobian);
  if (!covariance.empty()) f.covariance = congruence(jacobian, covariance, k);
  f.scales.x = x_unit / d_ref;
  f.scales.y = 1 / length_power(d_ref, power);
  f.x_min = x_min * f.scales.x;
  f.x_max = x_max * f.scales.x;
  f.n_points = n_points;
  for (double v : f.t)
    if (!std::isfinite(v)) throw Error(ErrorKind::NumericalFailure, "the parameters overflow a double (p2 p3)");
  for (double v : f.covariance)
    if (!std::isfinite(v))
      throw Error(ErrorKind::NumericalFailure, "the covariance overflows a double in the internal form");
  return f;
}

PhiModel::PhiModel(double d_mean) : functions(quantities().size()) {
  require_positive("d_mean", d_mean, "metres");
  setup.fill(kNaN);
  setup[0] = d_mean;
}

int PhiModel::quantity_count() const {
  int n = 0;
  for (const auto& f : functions) n += f.has_value() ? 1 : 0;
  return n;
}

bool PhiModel::common_range(double& x_min, double& x_max) const {
  bool any = false;
  for (const auto& f : functions)
    if (f) {
      x_min = any ? std::fmax(x_min, f->x_min) : f->x_min;
      x_max = any ? std::fmin(x_max, f->x_max) : f->x_max;
      any = true;
    }
  return any;
}

void set_text(PhiModel& m, Text field, const std::string& value) {
  if (field == Text::Origin)
    throw Error(ErrorKind::OutOfRange, "field = PB_PHI_FIELD_ORIGIN is read-only (it says where a model came from)");
  if (value.size() > 4096)
    throw Error(ErrorKind::OutOfRange, "value has " + std::to_string(value.size()) +
                                           " bytes; a text field holds at most 4096");
  for (unsigned char c : value)
    if (c < 0x20 || c == 0x7f)
      throw Error(ErrorKind::InvalidArgument, "value contains a control character (code " + std::to_string(c) + ")");
  if (field == Text::SourceSha256 && !value.empty()) {
    bool hex = value.size() == 64;
    for (char c : value) hex = hex && std::isxdigit(static_cast<unsigned char>(c));
    if (!hex) throw Error(ErrorKind::InvalidArgument, "value = '" + value + "' is not a SHA-256: 64 hexadecimal digits");
  }
  m.text[static_cast<std::size_t>(field)] = value;
}

void set_setup(PhiModel& m, SetupValue index, double value) {
  const auto at = static_cast<std::size_t>(index);
  if (index == SetupValue::DMean)
    throw Error(ErrorKind::OutOfRange, "index = PB_PHI_SETUP_D_MEAN is fixed when the model is created "
                                       "(the functions are made dimensionless with it)");
  if (std::isnan(value)) {
    m.setup[at] = value;
    return;
  }
  switch (index) {
    case SetupValue::Porosity:
    case SetupValue::ExpansionFactor: require_open_interval("value", value, 0.0, 1.0); break;
    default:
      require_finite("value", value);
      if (!(value >= 1 && value <= 1e15 && std::floor(value) == value))
        throw Error(ErrorKind::OutOfRange, "value = " + format_number(value) +
                                               " is out of range; a count must be a whole number in 1..1e15");
  }
  m.setup[at] = value;
}

void require_distribution(double d_mean, double sigma, const char* d_name, const char* s_name) {
  require_positive(d_name, d_mean, "metres");
  require_non_negative(s_name, sigma, "metres");
}

Evaluation evaluate(const PhiModel& m, int quantity, double d_mean, double sigma, bool extrapolate, bool want_sd) {
  const Function& f = *m.functions[static_cast<std::size_t>(quantity)];
  const QuantityInfo& info = quantities()[static_cast<std::size_t>(quantity)];
  const double x = sigma / d_mean;
  const double slack = range_slack(f);
  Evaluation e;
  e.extrapolated = !(x >= f.x_min - slack && x <= f.x_max + slack);
  if (e.extrapolated && !extrapolate)
    throw Error(ErrorKind::OutOfRange,
                "sigma = " + format_number(sigma) + " m at d_mean = " + format_number(d_mean) + " m (sigma/d_mean = " +
                    format_number(x) + ") is outside the fitted range of the model's " + info.key +
                    ", sigma/d_mean in " + range_text(f.x_min, f.x_max) + " (sigma in " +
                    range_text(f.x_min * d_mean, f.x_max * d_mean) +
                    " m at this d_mean); pass PB_PHI_EXTRAPOLATE to evaluate it anyway");
  if (fit::needs_positive_x(f.model) && !(x > 0))
    throw Error(ErrorKind::OutOfRange, "sigma = " + format_number(sigma) + " is out of range for the model's " +
                                           info.key + ": its function M" + std::to_string(f.model) +
                                           " is defined only for sigma > 0");
  const double scale = length_power(d_mean, info.length_power);
  double sd = kNaN;
  const double y = want_sd ? function_value(f, x, sd) : function_value(f, x);
  e.value = y * scale;
  e.sd = sd * scale;
  if (!std::isfinite(e.value))
    throw Error(ErrorKind::NumericalFailure, std::string("the model's ") + info.key + " at sigma/d_mean = " +
                                                 format_number(x) + " is not a finite number (" +
                                                 format_number(e.value) + ")");
  return e;
}

}  // namespace pb::phi
