// Published tortuosity-porosity correlations, for comparison with the measured geometric
// tortuosity (paper section 3.5, Fig. 19; docs/method.md#correlations).
//
// The literature mixes two quantities under the name "tortuosity": the path-length ratio
// tau = Lp/L0 (what the Path Tracking Method measures) and the tortuosity factor tau^2 that
// appears in transport laws (Kozeny-Carman's tau_f; the diffusive/electrical factor
// phi D/D_eff = phi F). Following Epstein (1989, Chem. Eng. Sci. 44:777) and the paper's
// Table 1 (tau_f = tau^2), every entry records which of the two its source publishes, and
// evaluate_tortuosity() always returns tau, taking the square root of a published tau^2.
// Each entry also says how far its formula and convention were checked (`confirmation`).
#pragma once

#include <string>
#include <vector>

namespace pb {

enum class TortuosityKind { Geometric, Hydraulic, Diffusive, Electrical };

// What the published formula gives: tau itself, or the tortuosity factor tau^2.
enum class PublishedQuantity { Tau, TauSquared };

struct TortuosityCorrelation {
  const char* key;           // stable identifier, e.g. "weissberg"
  const char* name;          // display name
  const char* reference;     // authors, year, journal
  const char* formula;       // the published formula, in the source's own quantity
  TortuosityKind kind;
  PublishedQuantity published;
  const char* parameter_name;  // the constant the formula needs, or nullptr
  double parameter;            // its default value (NaN when there is none)
  double parameter_min;        // allowed range of the constant (closed), for evaluate overrides
  double parameter_max;
  double phi_min;              // evaluate accepts porosity in the open interval (phi_min, phi_max)
  double phi_max;
  const char* confirmation;    // what was checked against literature text, and what was not
  // The published quantity (tau or tau^2, per `published`) at porosity phi with constant p.
  double (*published_value)(double phi, double p);
};

// All correlations, in a fixed order (the order listed in docs/method.md#correlations).
const std::vector<TortuosityCorrelation>& tortuosity_correlations();

// The entry with this key; pb::Error (InvalidArgument) naming the known keys otherwise.
const TortuosityCorrelation& tortuosity_correlation(const std::string& key);

// tau (>= 1) from the correlation `key` at `porosity`, which must lie in the entry's
// (phi_min, phi_max); the entry's default constant is used.
double evaluate_tortuosity(const std::string& key, double porosity);

// As above with the constant overridden (Comiti-Renaud's p, Archie's m, ...); the value must lie
// in [parameter_min, parameter_max]. Fails for an entry that has no constant.
double evaluate_tortuosity(const std::string& key, double porosity, double parameter);

const char* to_string(TortuosityKind kind);
const char* to_string(PublishedQuantity quantity);

}  // namespace pb
