// pb_fit_* and pb_model_eval / pb_sensitivity through the C ABI, including the paper's Table 5.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace {

std::vector<double> grid(double lo, double hi, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = lo + (hi - lo) * i / (n - 1);
  return x;
}

// A quadratic with a small deterministic wiggle (no RNG: the ABI test must be reproducible
// across standard libraries).
std::vector<double> quadratic_data(const std::vector<double>& x) {
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i)
    y.push_back(1.0 + 0.5 * x[i] + 2.0 * x[i] * x[i] + 1e-3 * std::sin(37.0 * i));
  return y;
}

class FitApi : public ::testing::Test {
 protected:
  void SetUp() override {
    x_ = grid(0.05, 1.15, 25);
    y_ = quadratic_data(x_);
    ASSERT_EQ(pb_fit_models(25, x_.data(), y_.data(), nullptr, PB_MODEL_MASK_ALL, &fit_), PB_OK)
        << pb_last_error();
  }
  void TearDown() override { pb_fit_destroy(fit_); }
  std::vector<double> x_, y_;
  pb_fit* fit_ = nullptr;
};

TEST_F(FitApi, SelectsAndReportsTheQuadratic) {
  int32_t best = 0;
  ASSERT_EQ(pb_fit_best(fit_, &best), PB_OK);
  EXPECT_EQ(best, PB_MODEL_M2);
  int32_t status = -1, k = 0, converged = 0, white = -1, exact = -1;
  ASSERT_EQ(pb_fit_model_info(fit_, PB_MODEL_BEST, &status, &k, &converged, &white, &exact), PB_OK);
  EXPECT_EQ(status, PB_FIT_OK);
  EXPECT_EQ(k, 3);
  EXPECT_EQ(converged, 1);
  EXPECT_EQ(exact, 0);
  double p[3], se[3];
  ASSERT_EQ(pb_fit_params(fit_, PB_MODEL_M2, 3, p), PB_OK);
  ASSERT_EQ(pb_fit_stderrs(fit_, PB_MODEL_M2, 3, se), PB_OK);
  EXPECT_NEAR(p[0], 1.0, 3e-3);
  EXPECT_NEAR(p[2], 2.0, 1e-2);
  for (double s : se) EXPECT_GT(s, 0);
  std::vector<double> stats(PB_FIT_STAT_COUNT);
  ASSERT_EQ(pb_fit_statistics(fit_, PB_MODEL_M2, PB_FIT_STAT_COUNT, stats.data()), PB_OK);
  EXPECT_EQ(stats[PB_FIT_STAT_N_POINTS], 25);
  EXPECT_EQ(stats[PB_FIT_STAT_N_PARAMS], 3);
  EXPECT_NEAR(stats[PB_FIT_STAT_AIC], 25 * std::log(stats[PB_FIT_STAT_RSS] / 25) + 6, 1e-9);
  EXPECT_EQ(stats[PB_FIT_STAT_DELTA_AIC], 0);
  EXPECT_EQ(stats[PB_FIT_STAT_WHITENESS_LAGS], 5);
  EXPECT_NEAR(stats[PB_FIT_STAT_WHITENESS_CRITICAL], 11.0705, 1e-4);
  EXPECT_STREQ(pb_fit_statistic_key(PB_FIT_STAT_AIC), "aic");
  EXPECT_EQ(pb_fit_statistic_count(), PB_FIT_STAT_COUNT);
  // The linear model misses the curvature: its residuals are not white.
  ASSERT_EQ(pb_fit_model_info(fit_, PB_MODEL_M1, nullptr, nullptr, nullptr, &white, nullptr), PB_OK);
  EXPECT_EQ(white, PB_WHITENESS_NOT_WHITE);
}

TEST_F(FitApi, EvaluatesResidualsAndSensitivity) {
  std::vector<double> r(25), f(25);
  ASSERT_EQ(pb_fit_residuals(fit_, PB_MODEL_BEST, 25, r.data()), PB_OK);
  ASSERT_EQ(pb_fit_eval(fit_, PB_MODEL_BEST, 25, x_.data(), f.data()), PB_OK);
  for (int i = 0; i < 25; ++i) EXPECT_NEAR(f[i] + r[i], y_[i], 1e-12);
  const double xs[] = {0.6, 1.15};
  double ind[2], f2[2], fb;
  ASSERT_EQ(pb_fit_sensitivity(fit_, PB_MODEL_M2, 0.05, 2, xs, ind), PB_OK);
  ASSERT_EQ(pb_fit_eval(fit_, PB_MODEL_M2, 2, xs, f2), PB_OK);
  const double base = 0.05;
  ASSERT_EQ(pb_fit_eval(fit_, PB_MODEL_M2, 1, &base, &fb), PB_OK);
  EXPECT_NEAR(ind[0], ((f2[0] - fb) / fb) / ((0.6 - 0.05) / 0.05), 1e-14);
}

TEST_F(FitApi, BadArguments) {
  double p[4];
  EXPECT_EQ(pb_fit_params(fit_, 7, 4, p), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("model"), std::string::npos);
  EXPECT_EQ(pb_fit_params(fit_, PB_MODEL_M3, 3, p), PB_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(pb_fit_params(nullptr, PB_MODEL_M3, 4, p), PB_ERR_NULL_POINTER);
  EXPECT_EQ(pb_fit_model_note(fit_, 9), nullptr);
  EXPECT_STREQ(pb_fit_model_note(fit_, PB_MODEL_M2), "");
  const double nan_x = NAN;
  double out;
  EXPECT_EQ(pb_fit_eval(fit_, PB_MODEL_M2, 1, &nan_x, &out), PB_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pb_last_error()).find("x[0]"), std::string::npos);
  int32_t best;
  EXPECT_EQ(pb_fit_best(fit_, &best), PB_OK);  // the handle is still usable
}

TEST(FitApiInput, DegenerateDataGiveAStatusOrAFlag) {
  pb_fit* fit = nullptr;
  const double x[] = {1, 2, 3, 4, 5}, y[] = {1, 2, 3, 4, 5.5}, same[] = {2, 2, 2, 2, 2};
  const double bad[] = {1, NAN, 3, 4, 5}, zero_w[] = {1, 1, 0, 1, 1};
  EXPECT_EQ(pb_fit_models(2, x, y, nullptr, 63, &fit), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("n = 2"), std::string::npos);
  EXPECT_EQ(pb_fit_models(5, same, y, nullptr, 63, &fit), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("distinct"), std::string::npos);
  EXPECT_EQ(pb_fit_models(5, x, bad, nullptr, 63, &fit), PB_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pb_last_error()).find("y[1]"), std::string::npos);
  EXPECT_EQ(pb_fit_models(5, x, y, zero_w, 63, &fit), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("weights[2]"), std::string::npos);
  EXPECT_EQ(pb_fit_models(5, x, y, nullptr, 0, &fit), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_fit_models(5, nullptr, y, nullptr, 63, &fit), PB_ERR_NULL_POINTER);
  EXPECT_EQ(pb_fit_models(5, x, y, nullptr, 63, nullptr), PB_ERR_NULL_POINTER);
  EXPECT_EQ(fit, nullptr);
  // x <= 0 excludes M5/M6 with a flag, the others still fit.
  const double x0[] = {0, 1, 2, 3, 4, 5};
  const double y0[] = {1, 3, 5, 7, 9, 11.5};
  ASSERT_EQ(pb_fit_models(6, x0, y0, nullptr, 63, &fit), PB_OK);
  int32_t status = -1;
  pb_fit_model_info(fit, PB_MODEL_M6, &status, nullptr, nullptr, nullptr, nullptr);
  EXPECT_EQ(status, PB_FIT_NOT_APPLICABLE);
  EXPECT_NE(std::string(pb_fit_model_note(fit, PB_MODEL_M6)).find("x > 0"), std::string::npos);
  double p[2];
  EXPECT_EQ(pb_fit_params(fit, PB_MODEL_M6, 2, p), PB_ERR_OUT_OF_RANGE);
  pb_fit_destroy(fit);
  pb_fit_destroy(nullptr);
}

TEST(FitApiInput, TheLibraryNeverPrints) {
  // Ceres writes some failures to the host's log; porebed must keep them off stderr.
  testing::internal::CaptureStderr();
  const auto x = grid(0.01, 1.0, 30);
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back((i % 2 ? 1.0 : -1.0) * 1e6 * x[i]);
  pb_fit* fit = nullptr;
  ASSERT_EQ(pb_fit_models(30, x.data(), y.data(), nullptr, 63, &fit), PB_OK);
  pb_fit_destroy(fit);
  for (double& v : y) v = 3.0;  // constant data: every model is an exact fit
  ASSERT_EQ(pb_fit_models(30, x.data(), y.data(), nullptr, 63, &fit), PB_OK);
  int32_t best = 0, white = -1;
  ASSERT_EQ(pb_fit_best(fit, &best), PB_OK);
  EXPECT_EQ(best, PB_MODEL_M1);
  pb_fit_model_info(fit, best, nullptr, nullptr, nullptr, &white, nullptr);
  EXPECT_EQ(white, PB_WHITENESS_EXACT_FIT);
  pb_fit_destroy(fit);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(ModelEval, FormulasAndParameterCounts) {
  EXPECT_STREQ(pb_model_formula(PB_MODEL_M4), "p1 + p2*exp(p3*x)");
  EXPECT_EQ(pb_model_param_count(PB_MODEL_M3), 4);
  EXPECT_EQ(pb_model_param_count(0), 0);
  EXPECT_EQ(pb_model_formula(7), nullptr);
  const double p[] = {1002.89, -12.962, 1.58}, x[] = {0.0, 1.0};
  double y[2];
  ASSERT_EQ(pb_model_eval(PB_MODEL_M4, 3, p, 2, x, y), PB_OK);
  EXPECT_DOUBLE_EQ(y[0], 1002.89 - 12.962);
  EXPECT_DOUBLE_EQ(y[1], 1002.89 - 12.962 * std::exp(1.58));
  EXPECT_EQ(pb_model_eval(PB_MODEL_M4, 2, p, 2, x, y), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_model_eval(PB_MODEL_M6, 2, p, 2, x, y), PB_ERR_OUT_OF_RANGE);  // x = 0
  EXPECT_NE(std::string(pb_last_error()).find("x[0]"), std::string::npos);
}

// Table 5 of the paper (normalised sensitivity x 1e-2 at sigma = 0.6 and 1.15 mm, base
// sigma_e = 0.05 mm), recomputed from the paper's own fitted functions for test set A, Eqs. 14-20
// (the printed entries match these, not Table 3's). docs/method.md#paper-typos lists the slips: the
// S0,Carman entry at 0.6 (printed -0.78; Eq. 19 gives -0.20) and the S0,Kozeny entry at 1.15
// (printed -0.39, Carman's value repeated; Eq. 18 gives -0.35). The tortuosity row (printed
// 0.28, 2.03) does not follow from Eq. 20 either, which gives 0.06 and 0.11: a third slip,
// tested here against the formula.
TEST(Sensitivity, PaperTable5FromItsFittedFunctions) {
  struct Row {
    const char* name;
    int model;
    std::vector<double> params;
    double at_06, at_115;  // expected x 1e-2
    bool printed;          // true: the printed Table 5 value; false: corrected from the formula
  };
  const Row rows[] = {
      {"Vs (Eq. 14)", PB_MODEL_M2, {0.001166, 0.0, 0.0001}, 0.28, 0.51, true},
      {"Vp (Eq. 15)", PB_MODEL_M2, {0.000824, 0.0, 0.00006}, 0.24, 0.44, true},
      {"V (Eq. 16)", PB_MODEL_M2, {0.00199, 0.0, 0.00016}, 0.26, 0.48, true},
      {"Sp (Eq. 17)", PB_MODEL_M3, {1.1556, -0.0085, 0.064, -0.0342}, 0.09, 0.09, true},
      {"S0,Carman (Eq. 19) at 1.15", PB_MODEL_M4, {1001.0, -9.6, 2.0}, -0.20, -0.39, true},
      {"S0,Kozeny (Eq. 18) at 0.6", PB_MODEL_M4, {586.3, -5.29, 1.97}, -0.18, -0.35, true},
      {"tau (Eq. 20)", PB_MODEL_M4, {1.208, 0.006, 1.54}, 0.06, 0.11, false},
  };
  const double sigma[] = {0.6, 1.15}, base = 0.05;
  for (const Row& row : rows) {
    double y[2], yb, ind[2];
    ASSERT_EQ(pb_model_eval(row.model, static_cast<int32_t>(row.params.size()), row.params.data(), 2, sigma, y), PB_OK);
    ASSERT_EQ(pb_model_eval(row.model, static_cast<int32_t>(row.params.size()), row.params.data(), 1, &base, &yb), PB_OK);
    ASSERT_EQ(pb_sensitivity(base, yb, 2, sigma, y, ind), PB_OK);
    // Table 5 prints two decimals of I x 100: within 0.02e-2 where the paper is consistent.
    EXPECT_NEAR(ind[0] * 100, row.at_06, 0.02) << row.name;
    EXPECT_NEAR(ind[1] * 100, row.at_115, 0.02) << row.name;
  }
  double ind;
  const double x = 0.05, y = 2;
  EXPECT_EQ(pb_sensitivity(0.05, 1.0, 1, &x, &y, &ind), PB_ERR_OUT_OF_RANGE);  // x == x_base
  EXPECT_EQ(pb_sensitivity(0.0, 1.0, 1, &x, &y, &ind), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("x_base"), std::string::npos);
}

}  // namespace
