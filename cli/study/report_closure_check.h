// The closure check of a study (docs/study.md): every packed bed's pore-network permeability K
// (pb_permeability, docs/method.md#pore-network) against the permeability 1/A each closure predicts with
// the bed's own porosity, Sauter diameter d32 = 6/S0,Carman and PTM tau (pb_closure_coefficients,
// docs/method.md#closures). The per-bed values feed results.csv and fits.json (study_results.cpp);
// the report's "Closure check" section and its shortest-path tau figure are drawn here from
// results.csv and the fits (study_report.cpp gathers them).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pb::cli::closure_check {

// A closure whose viscous term is checked: K_closure = 1/A of pb_closure_coefficients(law).
struct Closure {
  std::string key;           // "ergun": results.csv columns K_<key>, K_over_<key>
  int32_t law;               // a pb_closure_law
  std::string label;         // label markup, e.g. "Kozeny\u2013Carman (180)"
  std::string form;          // HTML: the law's A
  std::string constant_key;  // results.csv / fits.json: the constant that would make K_closure = K
  double constant;           // the law's own value of that constant (150, 180, 5)
};

// Ergun (150, d32), Kozeny-Carman (180 form, k0 tau_f = 5) and the paper's literal Kozeny-Carman
// (C = 5 with tau_f = tau^2, tau the bed's PTM mean). Macdonald's viscous term is the same 180 as
// Kozeny-Carman's, so its ratio would repeat that one and is left out.
const std::vector<Closure>& closures();

// results.csv columns of the check, in order: the pore summary's K, K_interior, K_core, K_wall,
// tau_shortest, tau_shortest_sd, porosity (as pore_porosity) and d32, then K_<closure> for each
// closure, then K_over_<closure>, then the constants.
const std::vector<std::string>& columns();

// The columns' values for one bed's record.json (NaN where the record has no permeability, e.g. a
// bed REM could not pack, "permeability": false, or a network that did not percolate).
std::vector<double> values(const nlohmann::json& record);

// The fits.json quantities of the check (all in columns()) and whether the sensitivity table
// lists them (the permeabilities and tau_shortest do; ratios and constants do not).
struct Quantity {
  std::string column;
  bool sensitivity;
};
const std::vector<Quantity>& quantities();

// What the report knows of the run, gathered by study_report.cpp.
struct Row {
  std::string set;
  double sigma_mm = 0;
  std::map<std::string, double> v;  // results.csv: columns() and tau_mean; NaN where empty
};
struct Curve {  // the AIC-selected model of a quantity in a set (fits.json)
  std::string set, quantity, model;  // model "M1".."M6"
  int number = 0;
  std::vector<double> params;
  double lo = 0, hi = 0;  // sigma range of its points [mm]
};
struct Input {
  std::vector<std::string> sets;            // in study order
  std::vector<Row> rows;                    // the beds of results.csv
  std::vector<Curve> curves;
  bool permeability = true;                 // the description's "permeability"
  std::vector<std::string> pore_failures;  // "id (status: message)" of beds without K
  int ptm_nx = 0, ptm_ny = 0;
};

// The whole <section id="sec-closure-check"> with its figure (fig-closure-check) and table
// (tab-closure-check) and a sentence naming the closure closest to the beds.
std::string section(const Input& input, const std::string& heading);

// Shortest-path tau of the pore network next to the PTM tau against sigma (fig-tau-shortest).
std::string tau_shortest_figure(const Input& input);

}  // namespace pb::cli::closure_check
