#include "closure/closure_laws.h"

#include <cmath>
#include <string>

#include "util/check.h"
#include "util/error.h"

namespace pb {
namespace {

// check.h has no "at least" or closed-interval rule; these keep its message form
// ("<name> = <value> is out of range; it must ...") for the two rules the laws need.
void require_at_least(const char* name, double value, double lo) {
  require_finite(name, value);
  if (!(value >= lo))
    throw Error(ErrorKind::OutOfRange, std::string(name) + " = " + format_number(value) +
                                           " is out of range; it must be >= " + format_number(lo));
}

void require_closed_interval(const char* name, double value, double lo, double hi) {
  require_finite(name, value);
  if (!(value >= lo && value <= hi))
    throw Error(ErrorKind::OutOfRange, std::string(name) + " = " + format_number(value) +
                                           " is out of range; it must lie in [" +
                                           format_number(lo) + ", " + format_number(hi) + "]");
}

// The laws multiply moderate numbers, so only extreme inputs (d ~ 1e-160 m, say) overflow;
// the finite check below turns that into an error naming the inputs.
ClosureCoefficients finish(LawTerms terms, const char* law) {
  const double A = terms.A, B = terms.B;
  if (!std::isfinite(A) || !std::isfinite(B) || !(A > 0))
    throw Error(ErrorKind::NumericalFailure,
                std::string(law) + ": A = " + format_number(A) + ", B = " + format_number(B) +
                    " is not a finite positive coefficient (inputs too extreme for a double)");
  return closure_from_coefficients(A, B);
}

}  // namespace

ClosureCoefficients closure_from_coefficients(double A, double B) {
  require_positive("A", A, "1/m^2");
  require_non_negative("B", B, "1/m");
  ClosureCoefficients c{};
  c.A = A;
  c.B = B;
  c.K = 1.0 / A;
  c.d = A;
  c.f = 2.0 * B;
  // A tiny A (or a huge B) can overflow K or f; report it instead of returning Inf.
  if (!std::isfinite(c.K) || !std::isfinite(c.f))
    throw Error(ErrorKind::NumericalFailure,
                "the permeability 1/A or the Forchheimer coefficient 2B overflows a double (A = " +
                    format_number(A) + ", B = " + format_number(B) + ")");
  return c;
}

ClosureCoefficients kozeny_carman(double porosity, double s0_carman, double k0, double tau_factor) {
  require_open_interval("porosity", porosity, 0.0, 1.0);
  require_positive("s0_carman", s0_carman, "1/m");
  require_positive("k0", k0, "dimensionless");
  // tau_f = tau^2 with tau = Lp/L0 >= 1, so a factor below 1 would be a path shorter than the bed.
  require_at_least("tau_factor", tau_factor, 1.0);
  return finish(kozeny_carman_terms(porosity, s0_carman, k0, tau_factor), "kozeny_carman");
}

ClosureCoefficients kozeny_carman_classic(double porosity, double s0_carman) {
  return kozeny_carman(porosity, s0_carman, kKozenyCarmanK0, kKozenyCarmanTauFactor);
}

ClosureCoefficients kozeny_carman_paper(double porosity, double s0_carman, double tortuosity) {
  require_at_least("tortuosity", tortuosity, 1.0);
  return kozeny_carman(porosity, s0_carman, kKozenyCarmanPaperConstant, tortuosity * tortuosity);
}

ClosureCoefficients ergun(double porosity, double d) {
  require_open_interval("porosity", porosity, 0.0, 1.0);
  require_positive("d", d, "m");
  return finish(ergun_terms(porosity, d), "ergun");
}

ClosureCoefficients macdonald(double porosity, double d, double roughness_b) {
  require_open_interval("porosity", porosity, 0.0, 1.0);
  require_positive("d", d, "m");
  require_closed_interval("roughness_b", roughness_b, kMacdonaldSmooth, kMacdonaldRough);
  return finish(macdonald_terms(porosity, d, roughness_b), "macdonald");
}

double pressure_gradient(const ClosureCoefficients& coefficients, double mu, double rho, double v) {
  require_positive("A", coefficients.A, "1/m^2");
  require_non_negative("B", coefficients.B, "1/m");
  require_positive("mu", mu, "Pa s");
  require_positive("rho", rho, "kg/m^3");
  require_finite("v", v);
  const double gradient = coefficients.A * mu * v + coefficients.B * rho * std::fabs(v) * v;
  if (!std::isfinite(gradient))
    throw Error(ErrorKind::NumericalFailure,
                "the pressure gradient overflows a double (v = " + format_number(v) + " m/s)");
  return gradient;
}

}  // namespace pb
