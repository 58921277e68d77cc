// What fitting the six models to one data set gives (docs/method.md#fitting).
#pragma once

#include <string>
#include <vector>

#include "fit/internal_form.h"
#include "fit/whiteness.h"

namespace pb::fit {

enum class ModelStatus {
  Ok,             // fitted; eligible for selection
  NotRequested,   // not in the model mask
  NotApplicable,  // too few points or distinct x, or x <= 0 for M5/M6 (see note)
  Failed,         // the solver did not converge or produced non-finite values (see note)
  Degenerate,     // fitted, but the public form does not exist (M4/M5 with p3 = 0: a line)
};

struct ModelFit {
  int model = 0;
  ModelStatus status = ModelStatus::NotRequested;
  std::string note;              // why it is not Ok, or remarks (covariance singular, ...)
  std::vector<double> internal;  // t in the scaled internal form
  std::vector<double> params;    // p1..pk as printed in Table 2
  std::vector<double> stderrs;   // standard errors of p (NaN when the covariance is singular)
  // Parameter covariances scaled by RSS/(n - k), row-major k x k; empty when the Jacobian is rank
  // deficient. `internal_covariance` is that of `internal` (what the fit itself determines, and
  // what a Phi model keeps), `covariance` that of the printed `params` (J C J^T).
  std::vector<double> internal_covariance;
  std::vector<double> covariance;
  std::vector<double> residuals; // y - f(x), in input order
  double rss = 0;                // sum w (y - f)^2
  double rss_floored = 0;        // max(rss, floor) as used by AIC
  double aic = 0, aicc = 0, delta_aic = 0, akaike_weight = 0;
  bool exact_fit = false;        // rss below the round-off floor
  bool converged = false;
  int iterations = 0;
  WhitenessResult whiteness;
};

struct FitResult {
  std::vector<ModelFit> models;  // index model - 1, all six
  int best = 0;                  // selected model, 0 when none is Ok
  Scales scales;
  std::size_t n = 0;
  double x_min = 0, x_max = 0;   // range of the data's x
  double rss_floor = 0;          // n (100 eps rms(y))^2
};

// f(x) of a fitted model, evaluated in the internal form (accurate also near p3 = 0).
double evaluate_fit(const FitResult& result, int model, double x);

}  // namespace pb::fit
