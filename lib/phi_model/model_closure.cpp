#include "phi_model/model_closure.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fit/models.h"
#include "phi_model/quantities.h"
#include "util/check.h"
#include "util/error.h"

namespace pb::phi {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool is_network(Law law) { return law == Law::NetworkErgun || law == Law::NetworkMacdonaldSmooth ||
                                  law == Law::NetworkMacdonaldRough; }

// The quantities a law reads: porosity and S0 (d32 = 6/S0) always - the network laws' inertial
// term needs them too -, tau for the paper's Kozeny-Carman, K for the network laws.
std::vector<int> needed_quantities(Law law) {
  std::vector<int> q = {kPorosity, kS0Carman};
  if (law == Law::KozenyCarmanPaper) q.push_back(kTau);
  if (is_network(law)) q.push_back(kPermeability);
  return q;
}

// The model's values a law reads at one x (tau = 1, K = NaN where the law does not read them).
struct BedValues {
  double porosity = kNaN, s0 = kNaN, tau = 1, K = kNaN;
};

// Whether the law is defined at these values (the fast test of domain_problem()).
bool domain_ok(Law law, const BedValues& v) {
  return v.porosity > 0 && v.porosity < 1 && v.s0 > 0 && std::isfinite(v.s0) &&
         (law != Law::KozenyCarmanPaper || v.tau >= 1) && (!is_network(law) || (v.K > 0 && std::isfinite(v.K)));
}

// Why the law is undefined at these values, or "" when it is defined.
std::string domain_problem(Law law, const BedValues& v) {
  if (!(v.porosity > 0 && v.porosity < 1)) return "porosity = " + format_number(v.porosity) + " is outside (0, 1)";
  if (!(v.s0 > 0) || !std::isfinite(v.s0)) return "S0_carman = " + format_number(v.s0) + " is not > 0";
  if (law == Law::KozenyCarmanPaper && !(v.tau >= 1) ) return "tau = " + format_number(v.tau) + " is below 1";
  if (is_network(law) && (!(v.K > 0) || !std::isfinite(v.K))) return "K = " + format_number(v.K) + " is not > 0";
  return "";
}

// The law's A and B at values inside its domain (closure/closure_laws.h's arithmetic; the same
// bits as its checked laws at the same porosity, d32 and tau).
LawTerms law_terms(Law law, const BedValues& v) {
  const double d32 = 6 / v.s0;
  switch (law) {
    case Law::Ergun: return ergun_terms(v.porosity, d32);
    case Law::MacdonaldSmooth: return macdonald_terms(v.porosity, d32, kMacdonaldSmooth);
    case Law::MacdonaldRough: return macdonald_terms(v.porosity, d32, kMacdonaldRough);
    case Law::KozenyCarman:
      return kozeny_carman_terms(v.porosity, v.s0, kKozenyCarmanK0, kKozenyCarmanTauFactor);
    case Law::KozenyCarmanPaper:
      return kozeny_carman_terms(v.porosity, v.s0, kKozenyCarmanPaperConstant, v.tau * v.tau);
    case Law::NetworkErgun: return {1 / v.K, ergun_terms(v.porosity, d32).B};
    case Law::NetworkMacdonaldSmooth: return {1 / v.K, macdonald_terms(v.porosity, d32, kMacdonaldSmooth).B};
    case Law::NetworkMacdonaldRough: return {1 / v.K, macdonald_terms(v.porosity, d32, kMacdonaldRough).B};
  }
  return {kNaN, kNaN};
}

// Coefficients too extreme for a double (A or 2B overflowing, A underflowing to 0).
bool terms_finite(const LawTerms& t) {
  return std::isfinite(t.A) && t.A > 0 && std::isfinite(2 * t.B) && t.B >= 0 && std::isfinite(1 / t.A);
}

// The functions a law reads, resolved once per call.
struct LawInputs {
  const Function* porosity;
  const Function* s0;
  const Function* tau = nullptr;
  const Function* K = nullptr;
  // x must lie in [lo, hi], the intersection of their ranges (each widened by the slack evaluate()
  // allows), and be > 0 when one of them is M5 or M6.
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool positive_x = false;
};

LawInputs inputs_of(const PhiModel& m, Law law) {
  require_law(m, law);
  LawInputs in{};
  const auto at = [&](int q) { return &*m.functions[static_cast<std::size_t>(q)]; };
  in.porosity = at(kPorosity);
  in.s0 = at(kS0Carman);
  if (law == Law::KozenyCarmanPaper) in.tau = at(kTau);
  if (is_network(law)) in.K = at(kPermeability);
  for (int q : needed_quantities(law)) {
    const Function& f = *at(q);
    const double slack = range_slack(f);
    in.lo = std::fmax(in.lo, f.x_min - slack);
    in.hi = std::fmin(in.hi, f.x_max + slack);
    in.positive_x |= fit::needs_positive_x(f.model);
  }
  return in;
}

bool inside(const LawInputs& in, double x) { return x >= in.lo && x <= in.hi; }

int power_of(int quantity) { return quantities()[static_cast<std::size_t>(quantity)].length_power; }

// The values at x for a cell of mean diameter d (S0 ~ 1/d, K ~ d^2), computed as evaluate() does.
BedValues values_at(const LawInputs& in, double x, double d) {
  BedValues v;
  v.porosity = function_value(*in.porosity, x);
  v.s0 = function_value(*in.s0, x) * length_power(d, power_of(kS0Carman));
  if (in.tau != nullptr) v.tau = function_value(*in.tau, x);
  if (in.K != nullptr) v.K = function_value(*in.K, x) * length_power(d, power_of(kPermeability));
  return v;
}

}  // namespace

const char* law_key(Law law) {
  static const char* const keys[kLawCount] = {"ergun",          "macdonald_smooth",        "macdonald_rough",
                                              "kozeny_carman",  "kozeny_carman_paper",     "network_ergun",
                                              "network_macdonald_smooth", "network_macdonald_rough"};
  return keys[static_cast<int>(law)];
}

void require_law(const PhiModel& m, Law law) {
  for (int q : needed_quantities(law))
    if (!m.functions[static_cast<std::size_t>(q)])
      throw Error(ErrorKind::Unsupported,
                  std::string("the model") + (m.get(Text::Name).empty() ? "" : " '" + m.get(Text::Name) + "'") +
                      " has no function for " + quantities()[static_cast<std::size_t>(q)].key + ", which the law " +
                      law_key(law) + " needs" +
                      (q == kPorosity && m.get(Text::Name) == "paper-B"
                           ? " (the paper found no function for set B's porosity)"
                           : ""));
}

CellClosure model_closure(const PhiModel& m, Law law, double d_mean, double sigma, bool extrapolate) {
  require_distribution(d_mean, sigma);
  const LawInputs in = inputs_of(m, law);
  CellClosure out;
  // evaluate() names the range a sigma is outside of and checks M5/M6 at sigma = 0.
  for (int q : needed_quantities(law))
    out.extrapolated |= evaluate(m, q, d_mean, sigma, extrapolate, false).extrapolated;
  const double x = sigma / d_mean;
  const BedValues v = values_at(in, x, d_mean);
  const std::string problem = domain_problem(law, v);
  if (!problem.empty())
    throw Error(ErrorKind::OutOfRange, std::string("the law ") + law_key(law) + " is undefined at sigma = " +
                                           format_number(sigma) + " m, d_mean = " + format_number(d_mean) +
                                           " m: the model's " + problem +
                                           (out.extrapolated ? " (extrapolated)" : ""));
  const LawTerms terms = law_terms(law, v);
  if (!terms_finite(terms))
    throw Error(ErrorKind::NumericalFailure, std::string("the law ") + law_key(law) + " at sigma = " +
                                                 format_number(sigma) + " m, d_mean = " + format_number(d_mean) +
                                                 " m gives coefficients that overflow a double");
  out.c = closure_from_coefficients(terms.A, terms.B);
  out.porosity = v.porosity;
  out.s0_carman = v.s0;
  out.d32 = 6 / v.s0;
  out.tau = v.tau;
  return out;
}

void closure_cells(const PhiModel& m, Law law, std::int64_t n, const double* d_mean, const double* sigma,
                   bool extrapolate, double* d, double* f, double* porosity, std::int32_t* flags) {
  const LawInputs in = inputs_of(m, law);
  // Pass 1: every input is checked before anything is written.
  for (std::int64_t i = 0; i < n; ++i) {
    const double dm = d_mean[i], s = sigma[i];
    if (!(std::isfinite(dm) && dm > 0) || !(std::isfinite(s) && s >= 0)) {
      const std::string at = "[" + std::to_string(i) + "]";
      require_distribution(dm, s, ("d_mean" + at).c_str(), ("sigma" + at).c_str());
    }
    const double x = s / dm;
    if ((!extrapolate && !inside(in, x)) || (in.positive_x && !(x > 0))) {
      for (int q : needed_quantities(law)) {  // the message of evaluate(), with the cell named
        try {
          evaluate(m, q, dm, s, extrapolate, false);
        } catch (const Error& e) {
          throw Error(e.kind(), "cell " + std::to_string(i) + ": " + e.what());
        }
      }
    }
  }
  // Pass 2: the values.
  std::int64_t first_invalid = -1;
  std::string problem;
  for (std::int64_t i = 0; i < n; ++i) {
    const double x = sigma[i] / d_mean[i];
    std::int32_t flag = extrapolate && !inside(in, x) ? kFlagExtrapolated : 0;
    const BedValues v = values_at(in, x, d_mean[i]);
    double d_value = kNaN, f_value = kNaN;
    const bool defined = domain_ok(law, v);
    const LawTerms terms = defined ? law_terms(law, v) : LawTerms{kNaN, kNaN};
    if (defined && terms_finite(terms)) {
      d_value = terms.A;
      f_value = 2 * terms.B;
    } else {
      flag |= kFlagInvalid;
      if (first_invalid < 0) {
        first_invalid = i;
        problem = defined ? "its coefficients overflow a double" : domain_problem(law, v);
      }
    }
    if (d != nullptr) d[i] = d_value;
    if (f != nullptr) f[i] = f_value;
    if (porosity != nullptr) porosity[i] = (flag & kFlagInvalid) != 0 ? kNaN : v.porosity;
    if (flags != nullptr) flags[i] = flag;
  }
  if (first_invalid >= 0)
    throw Error(ErrorKind::NumericalFailure, "cell " + std::to_string(first_invalid) + ": the law " + law_key(law) +
                                                 " is undefined at the model's values there: " + problem +
                                                 " (NaN and PB_PHI_VALUE_INVALID there; the other cells are written)");
}

}  // namespace pb::phi
