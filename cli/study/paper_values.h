// The published values of Sobieski & Lipinski (2019) that the study report sets next to a run:
// the fitted functions (Table 3, Eqs. 11-20), Table 4, Table 5, the porosity errors of section 3.4
// and the setup of section 3.1. Header-only (nothing to add to the build). Copied from
// tests/data/paper-published.json (which holds them as printed); tests/study/test_report.py checks
// the report's paper cells against that file. Parameters refer to sigma in mm and SI units.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace pb::cli::paper {

// Setup (section 3.1, 3.3).
constexpr double kDMeanMm = 6.072;                        // d_e
constexpr double kSigmaBaseMm = 0.05;                     // sigma_e, the base of the sensitivity indicator
constexpr double kPorosity = 0.413;                       // phi_e
constexpr long long kParticles = 10000;                   // N
constexpr int kFractions = 101;                           // n_f
constexpr double kTauAtZeroText = 1.208;                  // "if sigma = 0 then tau = 1.208" (Eq. 20 gives 1.214)
constexpr double kWangTau = 1.1975, kWangPorosity = 0.4;  // Wang's DEM-LBM hydraulic tau (sec. 3.5)
constexpr double kMeanDiameterDropMaxPct = 2.0;           // Fig. 6: "do not exceed 2 %"

// A published function y(sigma) of one of the Table-2 models.
struct Function {
  std::string quantity;  // study quantity key (docs/study.md), e.g. "porosity", "direct_Vs"
  std::string key;       // key in paper-published.json, e.g. "porosity_dem_eq11"
  std::string label;     // "Eq. 11" or "Table 3, no. 1"
  std::string figure;    // "Fig. 7" (empty for Table 3)
  int model;             // 1..6 (Table 2); p1 + p3 s^2 is model 2 with p2 = 0
  std::vector<double> params;
  std::string printed;  // the printed form, e.g. "0.4124 - 0.0005σ - 0.0013σ^2"
};

// Eqs. 11-20 (set A, indirect) and Table 3 (direct, the "hat" functions).
inline const std::vector<Function>& functions();
// The function for a study quantity, or nullptr.
inline const Function* function_for(const std::string& quantity);

// Table 4: mean and maximum relative error [%] between the indirect and the direct fit functions.
struct Table4Row {
  std::string quantity;  // Vs, Vp, V, Sp, S0_carman, S0_kozeny, lc
  double mean_pct, max_pct;
};
inline const std::vector<Table4Row>& table4();

// Table 5: sensitivity indicator |I| x 10^2 (the printed numbers) at sigma = 0.6 and 1.15 mm.
struct Table5Row {
  std::string quantity;  // Vs, Vp, V, Sp, S0_carman, S0_kozeny, tau
  double at_0_6, at_1_15;
};
inline const std::vector<Table5Row>& table5();
constexpr double kTable5Sigmas[2] = {0.6, 1.15};

// Section 3.4: min and max relative error [%] of the porosity against phi_e, per test.
struct PorosityError {
  std::string set;       // "A" or "B"
  std::string quantity;  // "porosity" (DEM, Fig. 7) or "porosity_bbox" (PathFinder, Fig. 9)
  double min_pct, max_pct;
};
inline const std::vector<PorosityError>& porosity_errors();

// Evaluates Table-2 model m (1..6) with parameters p at s; NaN when p is too short or non-finite.
inline double evaluate(int model, const std::vector<double>& p, double s);

// ---- definitions ----

inline const std::vector<Function>& functions() {
  // paper-published.json: "indirect_set_A" (Eqs. 11-20) and "table3_direct".
  static const std::vector<Function> list = {
      {"porosity",
       "porosity_dem_eq11",
       "Eq. 11",
       "Fig. 7",
       2,
       {0.4124, -0.0005, -0.0013},
       "0.4124 \u2212 0.0005\u03c3 \u2212 0.0013\u03c3^{2}"},
      {"lc", "lc_eq12", "Eq. 12", "Fig. 8", 2, {0.0998, 0.00008, 0.0025}, "0.0998 + 0.00008\u03c3 + 0.0025\u03c3^{2}"},
      {"porosity_bbox",
       "porosity_pathfinder_eq13",
       "Eq. 13",
       "Fig. 9",
       2,
       {0.4138, -0.0001, -0.0023},
       "0.4138 \u2212 0.0001\u03c3 \u2212 0.0023\u03c3^{2}"},
      {"Vs", "Vs_eq14", "Eq. 14", "Fig. 10", 2, {0.001166, 0.0, 0.0001}, "0.001166 + 0.0001\u03c3^{2}"},
      {"Vp", "Vp_eq15", "Eq. 15", "Fig. 11", 2, {0.000824, 0.0, 0.00006}, "0.000824 + 0.00006\u03c3^{2}"},
      {"V", "V_eq16", "Eq. 16", "Fig. 12", 2, {0.00199, 0.0, 0.00016}, "0.00199 + 0.00016\u03c3^{2}"},
      {"Sp",
       "Sp_eq17",
       "Eq. 17",
       "Fig. 13",
       3,
       {1.1556, -0.0085, 0.064, -0.0342},
       "1.1556 \u2212 0.0085\u03c3 + 0.064\u03c3^{2} \u2212 0.0342\u03c3^{3}"},
      {"S0_kozeny", "S0_kozeny_eq18", "Eq. 18", "Fig. 14", 4, {586.3, -5.29, 1.97}, "586.3 \u2212 5.29e^{1.97\u03c3}"},
      {"S0_carman", "S0_carman_eq19", "Eq. 19", "Fig. 15", 4, {1001.0, -9.6, 2.0}, "1001 \u2212 9.6e^{2\u03c3}"},
      {"tau", "tau_eq20", "Eq. 20", "Fig. 17", 4, {1.208, 0.006, 1.54}, "1.208 + 0.006e^{1.54\u03c3}"},
      {"direct_Vs",
       "Vs",
       "Table 3, no. 1",
       "",
       2,
       {0.001166, 0.0, 9.3e-05},
       "0.001166 + 9.3\u00d710^{\u22125}\u03c3^{2}"},
      {"direct_Vp",
       "Vp",
       "Table 3, no. 2",
       "",
       2,
       {0.00082, 0.0, 6.55e-05},
       "0.00082 + 6.55\u00d710^{\u22125}\u03c3^{2}"},
      {"direct_V", "V", "Table 3, no. 3", "", 2, {0.001987, 0.0, 0.00016}, "0.001987 + 0.00016\u03c3^{2}"},
      {"direct_lc",
       "lc",
       "Table 3, no. 4",
       "",
       2,
       {0.0998, 8.07e-05, 0.0025},
       "0.0998 + 8.07\u00d710^{\u22125}\u03c3 + 0.0025\u03c3^{2}"},
      {"direct_Sp",
       "Sp",
       "Table 3, no. 5",
       "",
       3,
       {1.153, -1.76e-09, 0.03, -1.13e-08},
       "1.153 \u2212 1.76\u00d710^{\u22129}\u03c3 + 0.03\u03c3^{2} \u2212 1.13\u00d710^{\u22128}\u03c3^{3}"},
      {"direct_S0_carman",
       "S0_carman",
       "Table 3, no. 6",
       "",
       4,
       {1002.89, -12.962, 1.58},
       "1002.89 \u2212 12.962e^{1.58\u03c3}"},
      {"direct_S0_kozeny",
       "S0_kozeny",
       "Table 3, no. 7",
       "",
       4,
       {588.7, -7.61, 1.58},
       "588.7 \u2212 7.61e^{1.58\u03c3}"},
  };
  return list;
}

inline const Function* function_for(const std::string& quantity) {
  for (const Function& f : functions())
    if (f.quantity == quantity) return &f;
  return nullptr;
}

inline const std::vector<Table4Row>& table4() {
  // paper-published.json "table4_rel_error_pct": [mean, max].
  static const std::vector<Table4Row> rows = {
      {"Vs", 0.18, 0.30},        {"Vp", 0.26, 0.43},        {"V", 0.17, 0.22},  {"Sp", 0.31, 1.23},
      {"S0_carman", 0.41, 2.17}, {"S0_kozeny", 0.24, 1.44}, {"lc", 0.02, 0.03},
  };
  return rows;
}

inline const std::vector<Table5Row>& table5() {
  // paper-published.json "table5_sensitivity_x1e-2": [sigma = 0.6, sigma = 1.15].
  static const std::vector<Table5Row> rows = {
      {"Vs", 0.28, 0.51},          {"Vp", 0.24, 0.44},          {"V", 0.26, 0.48},   {"Sp", 0.09, 0.09},
      {"S0_carman", -0.78, -0.39}, {"S0_kozeny", -0.18, -0.39}, {"tau", 0.28, 2.03},
  };
  return rows;
}

inline const std::vector<PorosityError>& porosity_errors() {
  // paper-published.json "porosity_relative_error_pct": "dem" (Fig. 7), "pathfinder" (Fig. 9).
  static const std::vector<PorosityError> rows = {
      {"A", "porosity", 0.06, 0.68},
      {"B", "porosity", 0.38, 2.63},
      {"A", "porosity_bbox", 0.23, 0.65},
      {"B", "porosity_bbox", 0.19, 1.82},
  };
  return rows;
}

inline double evaluate(int model, const std::vector<double>& p, double s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t need = model == 1 || model == 6 ? 2 : model == 3 ? 4 : 3;
  if (model < 1 || model > 6 || p.size() < need) return nan;
  for (std::size_t i = 0; i < need; ++i)
    if (!std::isfinite(p[i])) return nan;
  switch (model) {
    case 1:
      return p[0] + p[1] * s;
    case 2:
      return p[0] + p[1] * s + p[2] * s * s;
    case 3:
      return p[0] + p[1] * s + p[2] * s * s + p[3] * s * s * s;
    case 4:
      return p[0] + p[1] * std::exp(p[2] * s);
    case 5:
      return s > 0 ? p[0] + p[1] * std::pow(s, p[2]) : (s == 0 && p[2] > 0 ? p[0] : nan);
    case 6:
      return s > 0 ? p[0] + p[1] / s : nan;
  }
  return nan;
}

}  // namespace pb::cli::paper
