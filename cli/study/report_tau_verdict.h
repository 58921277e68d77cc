// The report's plain statement on tortuosity (docs/method.md#tortuosity-decision): porebed
// reports S0's whole-bed mean tau (the paper's measure) and tau_core side by side, measures how
// each changes over this run's sigma range, and says that the paper's rise of tau with sigma is
// not an acceptance criterion. Neither measure is chosen for its trend.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace pb::cli::tau_verdict {

// How a measure changes with sigma over the beds: the least-squares straight line's slope and
// its standard error, and the change over [sigma_min, sigma_max] with twice that error.
struct Trend {
  int beds = 0;             // finite (sigma, tau) pairs used
  double sigma_min = 0, sigma_max = 0;  // [mm]
  double slope = 0, slope_se = 0;       // [1/mm]; se NaN with fewer than 3 beds or one sigma
  double change() const { return slope * (sigma_max - sigma_min); }
  double change_2se() const { return 2 * slope_se * (sigma_max - sigma_min); }
  // "rises", "falls" (|slope| > 2 se) or "shows no trend beyond the bed-to-bed scatter"; "cannot
  // be judged" without a standard error.
  std::string word() const;
};

Trend trend(const std::vector<double>& sigma_mm, const std::vector<double>& tau);

struct Input {
  std::string set;          // the set shown (A if the run has it)
  std::string ptm_variant;  // the study's PTM rule set, e.g. S0
  std::vector<double> sigma_mm, tau_mean, tau_core;  // one entry per bed of the set
  // The paper's Eq. 20 as a function of sigma [mm] (empty when there is none), evaluated at the
  // ends of the sigma range that the tau-bar trend covers.
  std::function<double(double)> paper_tau;
};

// The paragraph <p id="tau-verdict"> for section 3 of report.html.
std::string paragraph(const Input& in);

}  // namespace pb::cli::tau_verdict
