// A Phi model (docs/runtime.md): a study's fitted functions of sigma, made dimensionless so that a
// solver can evaluate them at run time for any mean diameter. Each quantity Q of dimension
// length^p (quantities.h) is one function y(x) with x = sigma/d_mean and y = Q/d_mean^p, kept in
// the fitter's internal form (fit/internal_form.h: scaled data, exponentials that stay finite as
// p3 -> 0) with the covariance of its internal parameters, so that a model made from a fit gives
// that fit's values and the delta-method uncertainty is that of the fit itself.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fit/fit_result.h"
#include "fit/internal_form.h"
#include "util/error.h"

namespace pb::phi {

// The file format version this library writes and the newest it reads (docs/runtime.md).
inline constexpr int kFormatVersion = 1;

// One quantity's function: y = scales.y * F_model(t, x / scales.x).
struct Function {
  int model = 0;                   // 1..6 (Table 2)
  std::vector<double> t;           // internal parameters
  fit::Scales scales;              // of x = sigma/d_mean and of y = Q/d_mean^p
  std::vector<double> covariance;  // of t, row-major k x k; empty when unknown
  double x_min = 0, x_max = 0;     // range of x it was fitted on
  long long n_points = 0;          // points it was fitted to; 0 when unknown
  std::string whiteness;           // the fit's residual verdict ("white", ...); "" when unknown
};

// y(x); x > 0 for M5/M6 (checked by the callers that take x from a user).
double function_value(const Function& f, double x);
// y(x) and its delta-method standard deviation sqrt(g^T C g), g = dy/dt (NaN without covariance).
double function_value(const Function& f, double x, double& sd);

// The printed parameters p of Table 2 in the model's variables (y = f(x; p)) and their covariance
// J C J^T (empty when the function has none). p may hold Inf for a near-degenerate M4/M5.
std::vector<double> printed_params(const Function& f);
std::vector<double> printed_covariance(const Function& f);

// Model `model` of a fit whose x is sigma in units of `x_unit` metres and whose y is Q [SI] at
// the mean diameter `d_ref`, for a quantity of length power `power`: the same internal
// parameters and covariance, with the scales carried over to x = sigma/d_ref, y = Q/d_ref^power.
// Throws OutOfRange for a model that was not fitted (or is degenerate).
Function function_from_fit(const fit::FitResult& r, int model, double x_unit, double d_ref, int power);

// A function given by printed parameters: y_user = f(x_user; params) with x_user = sigma/x_unit
// and y_user = Q [SI] at d_ref; `covariance` empty or k x k of the params; [x_min, x_max] in
// x_user. Throws for bad values (non-finite, a covariance that is not symmetric positive definite,
// an empty range, x_min <= 0 for M5/M6).
Function function_from_printed(int model, const std::vector<double>& params,
                               const std::vector<double>& covariance, double x_unit, double d_ref, int power,
                               double x_min, double x_max, long long n_points);

// Checks that `c` is k x k, finite, symmetric and positive definite; throws pb::Error of `kind`
// (Parse for the reader, InvalidArgument for the builder) with `what` naming it.
void require_covariance(const std::vector<double>& c, int k, ErrorKind kind, const std::string& what);

enum class Text { Name, Description, Producer, Source, SourceSha256, Set, Container, PtmVariant, PoreWalls, Origin };
inline constexpr int kTextCount = 10;
// The setup values, in the C API's order (capi/lists/phi_setup.txt).
enum class SetupValue { DMean, Porosity, NParticles, NFractions, ExpansionFactor, Seeds, Beds };
inline constexpr int kSetupCount = 7;

struct PhiModel {
  int format_version = kFormatVersion;
  std::array<std::string, kTextCount> text;
  std::array<double, kSetupCount> setup;                 // NaN where unknown
  std::vector<std::optional<Function>> functions;        // one slot per quantities() entry

  explicit PhiModel(double d_mean);                      // empty; d_mean finite > 0
  double d_mean() const { return setup[0]; }
  const std::string& get(Text t) const { return text[static_cast<std::size_t>(t)]; }
  int quantity_count() const;                            // functions present
  // The intersection of the functions' ranges; false when there is none.
  bool common_range(double& x_min, double& x_max) const;
};

// Builder checks shared by the C API and the reader (throw pb::Error naming the field).
void set_text(PhiModel& m, Text field, const std::string& value);
void set_setup(PhiModel& m, SetupValue index, double value);

// One quantity at (d_mean, sigma): Q [SI], its sd, whether x was outside the function's range.
struct Evaluation {
  double value = 0, sd = 0;
  bool extrapolated = false;
};
// Checks d_mean (finite > 0) and sigma (finite >= 0); names them `d_name` / `s_name` in messages.
void require_distribution(double d_mean, double sigma, const char* d_name = "d_mean",
                          const char* s_name = "sigma");
// Throws OutOfRange (outside the range without `extrapolate`, naming it; x <= 0 for M5/M6) and
// NumericalFailure (a non-finite value).
Evaluation evaluate(const PhiModel& m, int quantity, double d_mean, double sigma, bool extrapolate, bool want_sd);

// How far outside its fitted range a function still counts as inside: 1e-12 of the range's
// magnitude, so that the range's own ends (sigma = 1.15 mm at the model's d_mean) are in.
inline double range_slack(const Function& f) { return 1e-12 * std::fmax(std::fabs(f.x_min), std::fabs(f.x_max)); }

// d_mean^power for a small integer power, by multiplication (deterministic, and exact for the
// powers 0 and 1).
double length_power(double d_mean, int power);

}  // namespace pb::phi
