// Acceptance of issue 2: the direct values for the paper's setup reproduce the fitted functions
// of Sobieski & Lipinski (2019), Table 3, at all 25 sigma values: within 0.3 % for V_s, V_p, V,
// l_c, S_p and 0.5 % for S0 (Kozeny, Carman). The published functions are read from
// tests/data/paper-published.json (the values as printed; sigma in mm,
// geometry in SI). The residual differences are the paper's rounding of its coefficients.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace {

nlohmann::json paper() {
  std::ifstream in(PB_PAPER_JSON);
  return nlohmann::json::parse(in);
}

// Evaluates a Table 3 entry: "p1 + p3*s^2" and M2/M3 are polynomials with params in rising
// powers of sigma; M4 is p1 + p2 exp(p3 sigma) (Table 2).
double published(const nlohmann::json& entry, double sigma_mm) {
  const std::vector<double> p = entry["params"].get<std::vector<double>>();
  if (entry["model"] == "M4") return p[0] + p[1] * std::exp(p[2] * sigma_mm);
  double y = 0, power = 1;
  for (double c : p) {
    y += c * power;
    power *= sigma_mm;
  }
  return y;
}

struct Quantity {
  const char* key;   // key in table3_direct
  int index;         // PB_DIRECT_*
  double tolerance;  // relative, from the acceptance
};

TEST(PaperTable3, DirectValuesMatchTheFittedFunctions) {
  const nlohmann::json data = paper();
  const auto& setup = data["setup"];
  const std::vector<double> sigmas = setup["sigma_mm"].get<std::vector<double>>();
  ASSERT_EQ(sigmas.size(), 25u);
  const Quantity quantities[] = {{"Vs", PB_DIRECT_VS, 0.003},         {"Vp", PB_DIRECT_VP, 0.003},
                                 {"V", PB_DIRECT_V, 0.003},           {"lc", PB_DIRECT_LC, 0.003},
                                 {"Sp", PB_DIRECT_SP, 0.003},         {"S0_carman", PB_DIRECT_S0_CARMAN, 0.005},
                                 {"S0_kozeny", PB_DIRECT_S0_KOZENY, 0.005}};
  std::vector<double> first_counts;
  for (double sigma_mm : sigmas) {
    pb_psd* psd = nullptr;
    ASSERT_EQ(pb_psd_create_gaussian(setup["d_e_mm"].get<double>() * 1e-3, sigma_mm * 1e-3,
                                     setup["n_f"], setup["N"], PB_COUNTS_FLOOR, 0, &psd), PB_OK);
    double v[PB_DIRECT_COUNT];
    ASSERT_EQ(pb_direct_properties(psd, setup["phi_e"], PB_DIRECT_COUNT, v), PB_OK);
    for (const Quantity& q : quantities) {
      const double want = published(data["table3_direct"][q.key], sigma_mm);
      EXPECT_NEAR(v[q.index] / want - 1, 0, q.tolerance)
          << q.key << " at sigma = " << sigma_mm << " mm: porebed " << v[q.index] << ", Table 3 " << want;
    }
    // The counts do not depend on sigma (docs/method.md#psd) and their true total is reported.
    std::vector<double> counts(101);
    ASSERT_EQ(pb_psd_get_counts(psd, 101, counts.data()), PB_OK);
    if (first_counts.empty()) first_counts = counts;
    EXPECT_EQ(counts, first_counts) << "sigma = " << sigma_mm;
    EXPECT_EQ(v[PB_DIRECT_N_PARTICLES], 9951);
    pb_psd_destroy(psd);
  }
}

}  // namespace
