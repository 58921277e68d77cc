#include "closure/tortuosity_correlations.h"

#include <cmath>
#include <limits>
#include <string>

#include "util/check.h"
#include "util/error.h"

namespace pb {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// The published quantities. Each takes the constant p even when it has none, so that the table
// can hold one function-pointer type.
double weissberg(double phi, double) { return 1.0 - 0.5 * std::log(phi); }
double bruggeman(double phi, double) { return std::pow(phi, -0.5); }
double maxwell(double phi, double) { return 1.0 + 0.5 * (1.0 - phi); }
double du_plessis_masliyah(double phi, double) {
  return phi / (1.0 - std::pow(1.0 - phi, 2.0 / 3.0));
}
double comiti_renaud(double phi, double p) { return 1.0 - p * std::log(phi); }
double mota(double phi, double) { return std::pow(phi, -0.4); }
double iversen_jorgensen(double phi, double n) { return 1.0 + n * (1.0 - phi); }
double boudreau(double phi, double) { return 1.0 - std::log(phi * phi); }
double millington(double phi, double) { return std::pow(phi, -1.0 / 3.0); }
double archie(double phi, double m) { return std::pow(phi, 1.0 - m); }
double koponen(double phi, double) { return 1.0 + 0.8 * (1.0 - phi); }
double matyka(double phi, double p) { return 1.0 - p * std::log(phi); }
double beeckman(double phi, double) { return phi / (1.0 - std::cbrt(1.0 - phi)); }
double carman(double, double) { return std::sqrt(2.0); }

std::vector<TortuosityCorrelation> make_table() {
  using K = TortuosityKind;
  using Q = PublishedQuantity;
  // Entries whose source gives D_eff/D (diffusion) or the formation factor F (conduction)
  // publish the tortuosity factor phi D/D_eff = phi F, which is tau^2 (Epstein 1989).
  return {
      {"weissberg", "Weissberg",
       "H. L. Weissberg, 1963, J. Appl. Phys. 34(9), 2636-2639 (effective diffusion coefficient "
       "in porous media, bed of overlapping spheres)",
       "tau^2 = 1 - 0.5 ln(phi)", K::Diffusive, Q::TauSquared, nullptr, kNone, kNone, kNone, 0.0,
       1.0,
       "Form 1 - p ln(phi) with Weissberg's bound p = 0.5, and that it is a diffusive tortuosity "
       "factor (D_eff = phi D / tau_f), seen in Oil & Gas Sci. Technol. 72 (2017), article "
       "ogst160145, Fig. 9 caption. Weissberg's own text not seen. Granular-bed reviews often "
       "plot 1 - 0.5 ln(phi) directly as tau; this entry takes it as tau^2.",
       weissberg},
      {"bruggeman", "Bruggeman",
       "D. A. G. Bruggeman, 1935, Ann. Phys. (Leipzig) 416(7), 636-664 (effective-medium "
       "conductivity of a suspension of spheres)",
       "tau^2 = phi^(-1/2)  (from D_eff/D = sigma_eff/sigma = phi^(3/2))", K::Electrical,
       Q::TauSquared, nullptr, kNone, kNone, kNone, 0.0, 1.0,
       "The Bruggeman exponent 3/2 (D_eff/D = phi^1.5) seen in PyBaMM and Cantera tortuosity "
       "code; the factor phi D/D_eff = phi^(-1/2) follows. Bruggeman's own text not seen. Some "
       "reviews list phi^(-1/2) as tau.",
       bruggeman},
      {"maxwell", "Maxwell",
       "J. C. Maxwell, 1873, A Treatise on Electricity and Magnetism, vol. 1, Clarendon Press "
       "(conductivity of a dilute suspension of non-conducting spheres)",
       "tau^2 = 1 + 0.5 (1 - phi)  (from sigma_eff/sigma = 2 phi/(3 - phi))", K::Electrical,
       Q::TauSquared, nullptr, kNone, kNone, kNone, 0.0, 1.0,
       "UNCONFIRMED: formula and convention from memory, not checked against text. Derived for "
       "dilute suspensions (phi near 1).",
       maxwell},
      {"du_plessis_masliyah", "Du Plessis-Masliyah",
       "J. P. du Plessis, J. H. Masliyah, 1991, Transp. Porous Media 6(3), 207-221 (flow through "
       "isotropic granular porous media; representative unit cell)",
       "tau = phi / (1 - (1 - phi)^(2/3))", K::Geometric, Q::Tau, nullptr, kNone, kNone, kNone,
       0.0, 1.0,
       "UNCONFIRMED: formula from memory, not checked against text. A geometric unit-cell "
       "tortuosity derived for the flow model (so also quoted as hydraulic).",
       du_plessis_masliyah},
      {"comiti_renaud", "Comiti-Renaud",
       "J. Comiti, M. Renaud, 1989, Chem. Eng. Sci. 44(7), 1539-1545 (mean structure parameters "
       "of fixed beds from pressure-drop measurements)",
       "tau = 1 + p ln(1/phi)", K::Hydraulic, Q::Tau, "p", 0.41, 0.0, 10.0, 0.0, 1.0,
       "UNCONFIRMED: form and the value p = 0.41 for beds of spheres from the brief and memory, "
       "not checked against text.",
       comiti_renaud},
      {"mota", "Mota et al.",
       "M. Mota, J. A. Teixeira, W. R. Bowen, A. Yelshin, 2001, Trans. Filtr. Soc. 1, 101-106 "
       "(binary spherical-particle mixed beds: porosity and permeability)",
       "tau = phi^(-0.4)", K::Electrical, Q::Tau, nullptr, kNone, kNone, kNone, 0.0, 1.0,
       "UNCONFIRMED: exponent, the electrical-conductivity origin and whether it gives tau or "
       "tau^2 are from memory; taken as tau.",
       mota},
      {"iversen_jorgensen", "Iversen-Jorgensen",
       "N. Iversen, B. B. Jorgensen, 1993, Geochim. Cosmochim. Acta 57(3), 571-578 (diffusion "
       "coefficients of sulfate and methane in marine sediments)",
       "tau^2 = 1 + n (1 - phi)", K::Diffusive, Q::TauSquared, "n", 3.0, 0.0, 10.0, 0.0, 1.0,
       "UNCONFIRMED: n = 3 and the tau^2 (theta^2) convention from memory, not checked against "
       "text; the source may give different n for sandy and for clay-silt sediments.",
       iversen_jorgensen},
      {"boudreau", "Boudreau",
       "B. P. Boudreau, 1996, Geochim. Cosmochim. Acta 60(16), 3139-3142 (the diffusive "
       "tortuosity of fine-grained unlithified sediments)",
       "tau^2 = 1 - ln(phi^2)", K::Diffusive, Q::TauSquared, nullptr, kNone, kNone, kNone, 0.0,
       1.0,
       "UNCONFIRMED: formula and theta^2 convention from memory, not checked against text.",
       boudreau},
      {"millington", "Millington",
       "R. J. Millington, 1959, Science 130(3367), 100-102 (gas diffusion in porous media)",
       "tau^2 = phi^(-1/3)  (from D_eff/D = phi^(4/3))", K::Diffusive, Q::TauSquared, nullptr,
       kNone, kNone, kNone, 0.0, 1.0,
       "Millington-Quirk D_eff/D = theta^(10/3)/phi^2 seen (R package ConFluxPro docs, citing "
       "Millington & Quirk 1961); at saturation (theta = phi) it is phi^(4/3), whose factor "
       "phi D/D_eff is phi^(-1/3). Millington 1959 itself not seen.",
       millington},
      {"archie", "Archie",
       "G. E. Archie, 1942, Trans. AIME 146, 54-62 (the electrical resistivity log as an aid in "
       "determining some reservoir characteristics)",
       "tau^2 = F phi = phi^(1 - m),  F = phi^(-m)", K::Electrical, Q::TauSquared, "m", 1.3, 1.0,
       5.0, 0.0, 1.0,
       "UNCONFIRMED: F = phi^(-m), tau^2 = F phi and the default cementation exponent m = 1.3 "
       "(unconsolidated sands) from memory; m = 1.5 reproduces Bruggeman for spheres.",
       archie},
      {"koponen", "Koponen et al.",
       "A. Koponen, M. Kataja, J. Timonen, 1996, Phys. Rev. E 54(1), 406-410 (tortuous flow in "
       "porous media; lattice-gas simulation, 2D random rectangles)",
       "tau = 1 + 0.8 (1 - phi)", K::Hydraulic, Q::Tau, nullptr, kNone, kNone, kNone, 0.0, 1.0,
       "UNCONFIRMED: formula from memory, not checked against text. Fitted on 2D media.",
       koponen},
      {"matyka", "Matyka et al.",
       "M. Matyka, A. Khalili, Z. Koza, 2008, Phys. Rev. E 78, 026306 (tortuosity-porosity "
       "relation in porous media flow; 2D freely overlapping squares)",
       "tau = 1 - p ln(phi),  phi > phi_c = 0.33", K::Hydraulic, Q::Tau, "p", 0.77, 0.0, 10.0,
       0.33, 1.0,
       "The form tau - 1 proportional to ln(phi) for hydraulic tortuosity seen in the abstract "
       "(arXiv:0801.3316). p = 0.77 and the lower limit phi_c ~ 0.33 (void percolation threshold "
       "of overlapping squares, below which the fit does not apply) from memory.",
       matyka},
      {"beeckman", "Beeckman",
       "J. W. Beeckman, 1990, Chem. Eng. Sci. 45(8), 2603-2610 (mathematical description of "
       "heterogeneous materials)",
       "tau^2 = phi / (1 - (1 - phi)^(1/3))", K::Diffusive, Q::TauSquared, nullptr, kNone, kNone,
       kNone, 0.0, 1.0,
       "UNCONFIRMED: formula from memory; reading it as a diffusion tortuosity factor (tau^2) is "
       "an assumption, not checked against text.",
       beeckman},
      {"carman", "Carman",
       "P. C. Carman, 1937, Trans. Inst. Chem. Eng. 15, 150-166 (fluid flow through granular "
       "beds; reprinted 1997, the paper's ref. [6])",
       "tau = sqrt(2)  (streamlines at 45 degrees; tau_f = 2)", K::Hydraulic, Q::Tau, nullptr,
       kNone, kNone, kNone, 0.0, 1.0,
       "UNCONFIRMED text; the constant is the tau_f ~ 2 inside the Kozeny-Carman constant 5 "
       "(docs/method.md#closures). Independent of porosity.",
       carman},
  };
}

const char* known_keys_text() {
  static const std::string text = [] {
    std::string s;
    for (const auto& c : tortuosity_correlations())
      s += (s.empty() ? "" : ", ") + std::string(c.key);
    return s;
  }();
  return text.c_str();
}

double tau_from(const TortuosityCorrelation& c, double porosity, double parameter) {
  require_open_interval("porosity", porosity, c.phi_min, c.phi_max);
  const double q = c.published_value(porosity, parameter);
  const double tau = c.published == PublishedQuantity::TauSquared ? std::sqrt(q) : q;
  if (!std::isfinite(tau))
    throw Error(ErrorKind::NumericalFailure, std::string(c.key) + ": tortuosity at porosity = " +
                                                 format_number(porosity) + " is not finite");
  return tau;
}

}  // namespace

const std::vector<TortuosityCorrelation>& tortuosity_correlations() {
  static const std::vector<TortuosityCorrelation> table = make_table();
  return table;
}

const TortuosityCorrelation& tortuosity_correlation(const std::string& key) {
  for (const auto& c : tortuosity_correlations())
    if (key == c.key) return c;
  throw Error(ErrorKind::InvalidArgument, "key = \"" + key +
                                              "\" is not a known tortuosity correlation; it must "
                                              "be one of " +
                                              known_keys_text());
}

double evaluate_tortuosity(const std::string& key, double porosity) {
  const TortuosityCorrelation& c = tortuosity_correlation(key);
  return tau_from(c, porosity, c.parameter);
}

double evaluate_tortuosity(const std::string& key, double porosity, double parameter) {
  const TortuosityCorrelation& c = tortuosity_correlation(key);
  if (c.parameter_name == nullptr)
    throw Error(ErrorKind::InvalidArgument, "parameter = " + format_number(parameter) +
                                                " is not accepted; the correlation \"" + key +
                                                "\" has no adjustable constant");
  const std::string name = std::string("parameter (") + c.parameter_name + ")";
  require_finite(name.c_str(), parameter);
  if (!(parameter >= c.parameter_min && parameter <= c.parameter_max))
    throw Error(ErrorKind::OutOfRange, name + " = " + format_number(parameter) +
                                           " is out of range; it must lie in [" +
                                           format_number(c.parameter_min) + ", " +
                                           format_number(c.parameter_max) + "]");
  return tau_from(c, porosity, parameter);
}

const char* to_string(TortuosityKind kind) {
  switch (kind) {
    case TortuosityKind::Geometric: return "geometric";
    case TortuosityKind::Hydraulic: return "hydraulic";
    case TortuosityKind::Diffusive: return "diffusive";
    case TortuosityKind::Electrical: return "electrical";
  }
  return "unknown";
}

const char* to_string(PublishedQuantity quantity) {
  return quantity == PublishedQuantity::Tau ? "tau" : "tau^2";
}

}  // namespace pb
