// Issue 5 acceptance: fitting the paper's named families to porebed's direct data (issue 2)
// reproduces the coefficients printed in Table 3 of Sobieski & Lipinski (2019).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fit/fit_models.h"
#include "props/direct_properties.h"
#include "psd/gaussian.h"

namespace {

// The paper's 25 standard deviations in mm (section 3.1).
const std::vector<double> kSigmaMm = {0.0001, 0.001, 0.01, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35,
                                      0.40,   0.45,  0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80,
                                      0.85,   0.90,  0.95, 1.00, 1.05, 1.10, 1.15};

std::vector<pb::DirectProperties> direct_data() {
  std::vector<pb::DirectProperties> out;
  for (double s : kSigmaMm) {
    pb::GaussianSpec spec;
    spec.d_mean = 6.072e-3;
    spec.sigma = s * 1e-3;
    spec.n_fractions = 101;
    spec.n_particles = 10000;
    out.push_back(pb::direct_properties(pb::make_gaussian(spec), 0.413));
  }
  return out;
}

template <class Get>
std::vector<double> column(const std::vector<pb::DirectProperties>& rows, Get get) {
  std::vector<double> y;
  for (const auto& r : rows) y.push_back(get(r));
  return y;
}

double rel(double got, double want) { return std::fabs(got / want - 1); }

TEST(FitPaperTable3, CarmanSpecificSurfaceExponentialFamily) {
  // Table 3, row 6: S0,Carman = 1002.89 - 12.962 e^{1.58 sigma} (sigma in mm).
  const auto y = column(direct_data(), [](const auto& r) { return r.S0_carman; });
  const auto fit = pb::fit::fit_models(kSigmaMm, y, {}, 1 << 3);
  const auto& m4 = fit.models[3];
  ASSERT_EQ(m4.status, pb::fit::ModelStatus::Ok) << m4.note;
  EXPECT_LT(rel(m4.params[0], 1002.89), 0.0005) << m4.params[0];
  EXPECT_LT(rel(m4.params[1], -12.962), 0.005) << m4.params[1];
  EXPECT_LT(rel(m4.params[2], 1.58), 0.01) << m4.params[2];
}

TEST(FitPaperTable3, KozenySpecificSurfaceExponentialFamily) {
  // Table 3, row 7: S0,Kozeny = 588.7 - 7.61 e^{1.58 sigma}.
  const auto y = column(direct_data(), [](const auto& r) { return r.S0_kozeny; });
  const auto fit = pb::fit::fit_models(kSigmaMm, y, {}, 1 << 3);
  const auto& m4 = fit.models[3];
  ASSERT_EQ(m4.status, pb::fit::ModelStatus::Ok) << m4.note;
  EXPECT_LT(rel(m4.params[0], 588.7), 0.0005) << m4.params[0];
  EXPECT_LT(rel(m4.params[1], -7.61), 0.005) << m4.params[1];
  EXPECT_LT(rel(m4.params[2], 1.58), 0.01) << m4.params[2];
}

TEST(FitPaperTable3, CharacteristicLengthQuadratic) {
  // Table 3, row 4: l_c = 0.0998 + 8.07e-5 sigma + 0.0025 sigma^2, each coefficient within 0.5 %.
  const auto y = column(direct_data(), [](const auto& r) { return r.lc; });
  const auto fit = pb::fit::fit_models(kSigmaMm, y, {}, 1 << 1);
  const auto& m2 = fit.models[1];
  ASSERT_EQ(m2.status, pb::fit::ModelStatus::Ok);
  EXPECT_LT(rel(m2.params[0], 0.0998), 0.005) << m2.params[0];
  EXPECT_LT(rel(m2.params[1], 8.07e-5), 0.005) << m2.params[1];
  EXPECT_LT(rel(m2.params[2], 0.0025), 0.005) << m2.params[2];
}

TEST(FitPaperTable3, VolumesQuadraticWithoutLinearTerm) {
  // Table 3, rows 1-3 print p1 + p3 sigma^2: the quadratic's p2 is zero at the printed digits.
  const auto rows = direct_data();
  struct Row { double (*get)(const pb::DirectProperties&); double p1, p3; };
  const Row table[] = {{[](const pb::DirectProperties& r) { return r.Vs; }, 0.001166, 9.3e-5},
                       {[](const pb::DirectProperties& r) { return r.Vp; }, 0.00082, 6.55e-5},
                       {[](const pb::DirectProperties& r) { return r.V; }, 0.001987, 0.00016}};
  for (const Row& row : table) {
    const auto fit = pb::fit::fit_models(kSigmaMm, column(rows, row.get), {}, 1 << 1);
    const auto& m2 = fit.models[1];
    EXPECT_LT(rel(m2.params[0], row.p1), 0.005) << m2.params[0];
    EXPECT_LT(std::fabs(m2.params[1]), 1e-6 * row.p1);
    EXPECT_LT(rel(m2.params[2], row.p3), 0.02) << m2.params[2];
  }
}

TEST(FitPaperTable3, AicPrefersTheCubicOnDirectData) {
  // docs/method.md#fitting: on the direct data the paper's own choices for l_c (M2) and S0 (M4)
  // are not what AIC picks; the cubic wins clearly.
  const auto rows = direct_data();
  const auto lc = pb::fit::fit_models(kSigmaMm, column(rows, [](const auto& r) { return r.lc; }), {}, 63);
  const auto s0 = pb::fit::fit_models(kSigmaMm, column(rows, [](const auto& r) { return r.S0_carman; }), {}, 63);
  EXPECT_EQ(lc.best, 3);
  EXPECT_EQ(s0.best, 3);
}

}  // namespace
