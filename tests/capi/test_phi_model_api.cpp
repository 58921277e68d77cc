// pb_phi_model_* through the C ABI (docs/runtime.md): the built-in paper models against the
// printed equations, a model built from fits against the fits themselves, geometric similarity,
// the delta-method uncertainty against Monte Carlo sampling of the covariance, the range policy,
// closures for one cell and for many (also from 8 threads), and the reader's refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "porebed/porebed.h"

namespace {

constexpr double kD = 6.072e-3;  // the paper's d_e [m]
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Model {
  pb_phi_model* m = nullptr;
  ~Model() { pb_phi_model_destroy(m); }
};
struct Fit {
  pb_fit* f = nullptr;
  ~Fit() { pb_fit_destroy(f); }
};

nlohmann::json paper() {
  std::ifstream in(PB_PAPER_JSON);
  return nlohmann::json::parse(in);
}

std::vector<double> paper_sigmas_mm() { return paper()["setup"]["sigma_mm"].get<std::vector<double>>(); }

// Printed paper functions: "p1 + p3*s^2" is M2 with p2 = 0.
int model_number(const std::string& model) { return model[0] == 'M' ? model[1] - '0' : 2; }

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "porebed_phi_" + std::to_string(::getpid()) + "_" + name;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> eval(const pb_phi_model* m, double d, double sigma, int32_t flags = 0,
                         std::vector<double>* sd = nullptr, std::vector<int32_t>* value_flags = nullptr) {
  std::vector<double> v(PB_PHI_COUNT, -1);
  if (sd != nullptr) sd->assign(PB_PHI_COUNT, -1);
  if (value_flags != nullptr) value_flags->assign(PB_PHI_COUNT, -1);
  EXPECT_EQ(pb_phi_model_eval(m, d, sigma, flags, PB_PHI_COUNT, v.data(), sd ? sd->data() : nullptr,
                              value_flags ? value_flags->data() : nullptr),
            PB_OK)
      << pb_last_error();
  return v;
}

TEST(PhiModelApi, PaperAReproducesEquations11To20AtEverySigma) {
  Model a;
  ASSERT_EQ(pb_phi_model_builtin("paper-A", &a.m), PB_OK) << pb_last_error();
  const nlohmann::json published = paper()["indirect_set_A"];
  // Eq. 11 .. 20 -> the model's quantity.
  const std::vector<std::pair<std::string, int32_t>> equations = {
      {"porosity_dem_eq11", PB_PHI_POROSITY}, {"lc_eq12", PB_PHI_LC},       {"porosity_pathfinder_eq13", PB_PHI_POROSITY_BBOX},
      {"Vs_eq14", PB_PHI_VS},                 {"Vp_eq15", PB_PHI_VP},       {"V_eq16", PB_PHI_V},
      {"Sp_eq17", PB_PHI_SP},                 {"S0_kozeny_eq18", PB_PHI_S0_KOZENY}, {"S0_carman_eq19", PB_PHI_S0_CARMAN},
      {"tau_eq20", PB_PHI_TAU}};
  for (double s_mm : paper_sigmas_mm()) {
    const std::vector<double> v = eval(a.m, kD, s_mm * 1e-3);
    for (const auto& [key, quantity] : equations) {
      const std::vector<double> p = published[key]["params"].get<std::vector<double>>();
      const int model = model_number(published[key]["model"].get<std::string>());
      double expected = 0;
      ASSERT_EQ(pb_model_eval(model, static_cast<int32_t>(p.size()), p.data(), 1, &s_mm, &expected), PB_OK);
      EXPECT_NEAR(v[quantity] / expected, 1, 1e-12) << key << " at sigma = " << s_mm << " mm";
    }
  }
  // Table 3's direct functions too.
  const nlohmann::json table3 = paper()["table3_direct"];
  const std::vector<std::pair<std::string, int32_t>> direct = {
      {"Vs", PB_PHI_DIRECT_VS}, {"Vp", PB_PHI_DIRECT_VP}, {"V", PB_PHI_DIRECT_V}, {"lc", PB_PHI_DIRECT_LC},
      {"Sp", PB_PHI_DIRECT_SP}, {"S0_carman", PB_PHI_DIRECT_S0_CARMAN}, {"S0_kozeny", PB_PHI_DIRECT_S0_KOZENY}};
  for (double s_mm : paper_sigmas_mm()) {
    const std::vector<double> v = eval(a.m, kD, s_mm * 1e-3);
    for (const auto& [key, quantity] : direct) {
      const std::vector<double> p = table3[key]["params"].get<std::vector<double>>();
      double expected = 0;
      ASSERT_EQ(pb_model_eval(model_number(table3[key]["model"].get<std::string>()), static_cast<int32_t>(p.size()),
                              p.data(), 1, &s_mm, &expected), PB_OK);
      EXPECT_NEAR(v[quantity] / expected, 1, 1e-12) << key << " at sigma = " << s_mm << " mm";
    }
  }
}

TEST(PhiModelApi, BuiltinsDescribeThemselvesAndPaperBHasNoPorosity) {
  ASSERT_EQ(pb_phi_model_builtin_count(), 2);
  EXPECT_STREQ(pb_phi_model_builtin_name(0), "paper-A");
  EXPECT_STREQ(pb_phi_model_builtin_name(1), "paper-B");
  EXPECT_EQ(pb_phi_model_builtin_name(2), nullptr);
  Model b;
  ASSERT_EQ(pb_phi_model_builtin("paper-B", &b.m), PB_OK);
  EXPECT_STREQ(pb_phi_model_text(b.m, PB_PHI_FIELD_SET), "B");
  EXPECT_STREQ(pb_phi_model_text(b.m, PB_PHI_FIELD_ORIGIN), "builtin:paper-B");
  std::vector<double> setup(PB_PHI_SETUP_COUNT);
  ASSERT_EQ(pb_phi_model_get_setup(b.m, PB_PHI_SETUP_COUNT, setup.data()), PB_OK);
  EXPECT_EQ(setup[PB_PHI_SETUP_D_MEAN], kD);
  EXPECT_EQ(setup[PB_PHI_SETUP_EXPANSION_FACTOR], 1e-3);
  std::vector<int32_t> flags;
  std::vector<double> sd;
  const std::vector<double> v = eval(b.m, kD, 0.6e-3, 0, &sd, &flags);
  EXPECT_TRUE(std::isnan(v[PB_PHI_POROSITY]));
  EXPECT_EQ(flags[PB_PHI_POROSITY], PB_PHI_VALUE_ABSENT);
  EXPECT_NEAR(v[PB_PHI_TAU], 1.208 + 0.006 * std::exp(1.54 * 0.6), 1e-12);  // Eq. 20, "proper for the B set"
  EXPECT_EQ(flags[PB_PHI_TAU], PB_PHI_VALUE_NO_UNCERTAINTY);
  EXPECT_TRUE(std::isnan(sd[PB_PHI_TAU]));
  std::vector<double> c(PB_CLOSURE_COUNT);
  EXPECT_EQ(pb_phi_model_closure(b.m, PB_LAW_ERGUN, kD, 0.6e-3, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, c.data(),
                                 nullptr),
            PB_ERR_UNSUPPORTED);
  EXPECT_NE(std::string(pb_last_error()).find("porosity"), std::string::npos) << pb_last_error();
  Model a;
  ASSERT_EQ(pb_phi_model_builtin("paper-A", &a.m), PB_OK);
  EXPECT_EQ(pb_phi_model_closure(a.m, PB_LAW_NETWORK_ERGUN, kD, 0.6e-3, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT,
                                 c.data(), nullptr),
            PB_ERR_UNSUPPORTED);
  EXPECT_NE(std::string(pb_last_error()).find("no function for K"), std::string::npos) << pb_last_error();
  pb_phi_model* none = reinterpret_cast<pb_phi_model*>(1);
  EXPECT_EQ(pb_phi_model_builtin("paper-C", &none), PB_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(none, reinterpret_cast<pb_phi_model*>(1));  // out-pointers are written only on success
  EXPECT_NE(std::string(pb_last_error()).find("paper-A"), std::string::npos);
}

TEST(PhiModelApi, PaperAClosuresAreTheLawsAtTheEquations) {
  Model a;
  ASSERT_EQ(pb_phi_model_builtin("paper-A", &a.m), PB_OK);
  for (double s_mm : {0.1, 0.6, 1.15}) {
    const double phi = 0.4124 - 0.0005 * s_mm - 0.0013 * s_mm * s_mm;       // Eq. 11
    const double s0 = 1001 - 9.6 * std::exp(2 * s_mm);                        // Eq. 19
    const double tau = 1.208 + 0.006 * std::exp(1.54 * s_mm);                 // Eq. 20
    for (int32_t law : {PB_LAW_ERGUN, PB_LAW_MACDONALD_SMOOTH, PB_LAW_MACDONALD_ROUGH, PB_LAW_KOZENY_CARMAN,
                        PB_LAW_KOZENY_CARMAN_PAPER}) {
      std::vector<double> c(PB_CLOSURE_COUNT);
      int32_t flag = -1;
      ASSERT_EQ(pb_phi_model_closure(a.m, law, kD, s_mm * 1e-3, 0, 1e-3, 998.2, 0.01, PB_CLOSURE_COUNT, c.data(),
                                     &flag), PB_OK) << pb_last_error();
      EXPECT_EQ(flag, 0);
      double A = 0, B = 0;
      ASSERT_EQ(pb_closure_coefficients(law, phi, 6 / s0, tau, &A, &B), PB_OK);
      EXPECT_NEAR(c[PB_CLOSURE_A] / A, 1, 1e-12) << law;
      if (B > 0) EXPECT_NEAR(c[PB_CLOSURE_B] / B, 1, 1e-12) << law;
      EXPECT_EQ(c[PB_CLOSURE_D], c[PB_CLOSURE_A]);
      EXPECT_EQ(c[PB_CLOSURE_F], 2 * c[PB_CLOSURE_B]);
      EXPECT_NEAR(c[PB_CLOSURE_POROSITY], phi, 1e-15);
      EXPECT_NEAR(c[PB_CLOSURE_D32] * s0 / 6, 1, 1e-12);
      EXPECT_EQ(c[PB_CLOSURE_TAU], law == PB_LAW_KOZENY_CARMAN_PAPER ? c[PB_CLOSURE_TAU] : 1.0);
    }
  }
}

// A fit of synthetic data that look like a study's: y = f(sigma in mm) + noise.
void synthetic_fit(int model_mask, double (*f)(double), double noise, unsigned seed, Fit& fit,
                   std::vector<double>& x_mm) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  x_mm = paper_sigmas_mm();
  std::vector<double> y;
  for (double x : x_mm) y.push_back(f(x) * (1 + noise * n(rng)));
  ASSERT_EQ(pb_fit_models(static_cast<int64_t>(x_mm.size()), x_mm.data(), y.data(), nullptr, model_mask, &fit.f),
            PB_OK);
}

double porosity_like(double s) { return 0.413 - 0.004 * s + 0.006 * s * s; }
double s0_like(double s) { return 1000 - 12 * std::exp(1.5 * s); }
double k_like(double s) { return 6.5e-9 * (1 + 0.05 * s); }

// A model of three fitted quantities at the paper's d_e, written and read back.
void study_like_model(Model& model, Fit& phi, Fit& s0, Fit& k) {
  std::vector<double> x;
  synthetic_fit(PB_MODEL_MASK_ALL, porosity_like, 2e-3, 1, phi, x);
  // M4 only, as the paper's S0; the noise of a study's S0 (a few 1e-4: the beds' surface is nearly
  // the distribution's). The delta method is first order: with ten times this noise M4's p3 is known
  // to only ~6 % and Monte Carlo gives a 10-30 % larger sd (docs/runtime.md).
  synthetic_fit(1 << 3, s0_like, 2e-4, 2, s0, x);
  synthetic_fit(PB_MODEL_MASK_ALL, k_like, 1e-2, 3, k, x);
  pb_phi_model* built = nullptr;
  ASSERT_EQ(pb_phi_model_create(kD, &built), PB_OK);
  Model b{built};
  ASSERT_EQ(pb_phi_model_add_fit(b.m, PB_PHI_POROSITY, phi.f, PB_MODEL_BEST, 1e-3), PB_OK) << pb_last_error();
  ASSERT_EQ(pb_phi_model_add_fit(b.m, PB_PHI_S0_CARMAN, s0.f, PB_MODEL_M4, 1e-3), PB_OK) << pb_last_error();
  ASSERT_EQ(pb_phi_model_add_fit(b.m, PB_PHI_K, k.f, PB_MODEL_BEST, 1e-3), PB_OK) << pb_last_error();
  ASSERT_EQ(pb_phi_model_set_text(b.m, PB_PHI_FIELD_NAME, "synthetic"), PB_OK);
  ASSERT_EQ(pb_phi_model_set_text(b.m, PB_PHI_FIELD_SOURCE_SHA256, std::string(64, 'a').c_str()), PB_OK);
  ASSERT_EQ(pb_phi_model_set_setup(b.m, PB_PHI_SETUP_N_PARTICLES, 10000), PB_OK);
  const std::string path = temp_path("study_like.json");
  ASSERT_EQ(pb_phi_model_write(b.m, path.c_str()), PB_OK) << pb_last_error();
  ASSERT_EQ(pb_phi_model_load(path.c_str(), &model.m), PB_OK) << pb_last_error();
  std::remove(path.c_str());
}

TEST(PhiModelApi, AModelFromFitsGivesTheFitsValuesAndParameters) {
  Model m;
  Fit phi, s0, k;
  study_like_model(m, phi, s0, k);
  EXPECT_STREQ(pb_phi_model_text(m.m, PB_PHI_FIELD_NAME), "synthetic");
  EXPECT_EQ(std::string(pb_phi_model_text(m.m, PB_PHI_FIELD_PRODUCER)), std::string("porebed ") + pb_version_string());
  int32_t version = 0, n = 0;
  double lo = 0, hi = 0;
  ASSERT_EQ(pb_phi_model_info(m.m, &version, &n, &lo, &hi), PB_OK);
  EXPECT_EQ(version, 1);
  EXPECT_EQ(n, 3);
  EXPECT_NEAR(lo, 0.0001e-3 / kD, 1e-20);
  EXPECT_NEAR(hi, 1.15e-3 / kD, 1e-15);
  for (double s_mm : paper_sigmas_mm()) {
    const std::vector<double> v = eval(m.m, kD, s_mm * 1e-3);
    double f_phi = 0, f_s0 = 0, f_k = 0;
    ASSERT_EQ(pb_fit_eval(phi.f, PB_MODEL_BEST, 1, &s_mm, &f_phi), PB_OK);
    ASSERT_EQ(pb_fit_eval(s0.f, PB_MODEL_M4, 1, &s_mm, &f_s0), PB_OK);
    ASSERT_EQ(pb_fit_eval(k.f, PB_MODEL_BEST, 1, &s_mm, &f_k), PB_OK);
    EXPECT_NEAR(v[PB_PHI_POROSITY] / f_phi, 1, 1e-12) << s_mm;
    EXPECT_NEAR(v[PB_PHI_S0_CARMAN] / f_s0, 1, 1e-12) << s_mm;
    EXPECT_NEAR(v[PB_PHI_K] / f_k, 1, 1e-12) << s_mm;
    EXPECT_TRUE(std::isnan(v[PB_PHI_TAU]));
  }
  // The printed parameters in x = sigma/d_e are the fit's (x in mm) rescaled: M4's p3 by d_e [mm].
  int32_t present = 0, model = 0, k_params = 0;
  int64_t points = 0;
  ASSERT_EQ(pb_phi_model_quantity(m.m, PB_PHI_S0_CARMAN, &present, &model, &k_params, nullptr, nullptr, &points),
            PB_OK);
  EXPECT_EQ(present, 1);
  EXPECT_EQ(model, PB_MODEL_M4);
  EXPECT_EQ(k_params, 3);
  EXPECT_EQ(points, 25);
  std::vector<double> p(3), c(9), fp(3), fc(9);
  ASSERT_EQ(pb_phi_model_params(m.m, PB_PHI_S0_CARMAN, 3, p.data(), 9, c.data()), PB_OK);
  ASSERT_EQ(pb_fit_params(s0.f, PB_MODEL_M4, 3, fp.data()), PB_OK);
  ASSERT_EQ(pb_fit_covariance(s0.f, PB_MODEL_M4, 9, fc.data()), PB_OK);
  const double dmm = kD * 1e3;
  const double s = kD;  // y = S0 d_e (S0 ~ 1/length)
  EXPECT_NEAR(p[0] / (fp[0] * s), 1, 1e-10);
  EXPECT_NEAR(p[1] / (fp[1] * s), 1, 1e-10);
  EXPECT_NEAR(p[2] / (fp[2] * dmm), 1, 1e-10);
  const double scale[3] = {s, s, dmm};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(c[i * 3 + j] / (fc[i * 3 + j] * scale[i] * scale[j]), 1, 1e-8) << i << j;
  std::vector<double> se(3);
  ASSERT_EQ(pb_fit_stderrs(s0.f, PB_MODEL_M4, 3, se.data()), PB_OK);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(fc[i * 3 + i]) / se[i], 1, 1e-14);
}

TEST(PhiModelApi, GeometricSimilarityScalesEachQuantityByItsLengthPower) {
  Model m;
  Fit phi, s0, k;
  study_like_model(m, phi, s0, k);
  int32_t power = 99;
  ASSERT_EQ(pb_phi_quantity_length_power(PB_PHI_K, &power), PB_OK);
  EXPECT_EQ(power, 2);
  for (int32_t q = 0; q < pb_phi_quantity_count(); ++q)
    EXPECT_EQ(pb_phi_quantity_length_power(q, &power), PB_OK) << pb_phi_quantity_key(q) << ": " << pb_last_error();
  const double s = 2e-3 / kD;  // the same bed made of 2 mm spheres
  for (double s_mm : {0.1, 0.5, 1.0}) {
    std::vector<double> sd_ref, sd;
    const std::vector<double> ref = eval(m.m, kD, s_mm * 1e-3, 0, &sd_ref);
    const std::vector<double> v = eval(m.m, kD * s, s_mm * 1e-3 * s, 0, &sd);
    EXPECT_NEAR(v[PB_PHI_POROSITY] / ref[PB_PHI_POROSITY], 1, 1e-14);
    EXPECT_NEAR(v[PB_PHI_S0_CARMAN] * s / ref[PB_PHI_S0_CARMAN], 1, 1e-14);
    EXPECT_NEAR(v[PB_PHI_K] / (s * s) / ref[PB_PHI_K], 1, 1e-14);
    EXPECT_NEAR(sd[PB_PHI_K] / (s * s) / sd_ref[PB_PHI_K], 1, 1e-12);
  }
}

// Monte Carlo check of the delta method: draw the printed parameters from N(p, C) and take the sd
// of the printed function (pb_model_eval) over the draws.
double monte_carlo_sd(int32_t model, const std::vector<double>& p, const std::vector<double>& c, double x,
                      int draws) {
  const int k = static_cast<int>(p.size());
  std::vector<double> L(static_cast<std::size_t>(k * k), 0.0);  // Cholesky factor of C
  for (int i = 0; i < k; ++i)
    for (int j = 0; j <= i; ++j) {
      double v = c[static_cast<std::size_t>(i * k + j)];
      for (int l = 0; l < j; ++l) v -= L[static_cast<std::size_t>(i * k + l)] * L[static_cast<std::size_t>(j * k + l)];
      L[static_cast<std::size_t>(i * k + j)] = i == j ? std::sqrt(v) : v / L[static_cast<std::size_t>(j * k + j)];
    }
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, 1);
  double sum = 0, sum2 = 0;
  for (int d = 0; d < draws; ++d) {
    std::vector<double> z(static_cast<std::size_t>(k)), q = p;
    for (double& v : z) v = n(rng);
    for (int i = 0; i < k; ++i)
      for (int j = 0; j <= i; ++j) q[static_cast<std::size_t>(i)] += L[static_cast<std::size_t>(i * k + j)] * z[static_cast<std::size_t>(j)];
    double y = 0;
    pb_model_eval(model, k, q.data(), 1, &x, &y);
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / draws;
  return std::sqrt((sum2 / draws - mean * mean) * draws / (draws - 1));
}

TEST(PhiModelApi, DeltaMethodAgreesWithMonteCarloSamplingOfTheCovariance) {
  Model m;
  Fit phi, s0, k;
  study_like_model(m, phi, s0, k);
  for (int32_t quantity : {PB_PHI_POROSITY, PB_PHI_S0_CARMAN, PB_PHI_K}) {
    int32_t model = 0, n_params = 0;
    ASSERT_EQ(pb_phi_model_quantity(m.m, quantity, nullptr, &model, &n_params, nullptr, nullptr, nullptr), PB_OK);
    std::vector<double> p(static_cast<std::size_t>(n_params)), c(static_cast<std::size_t>(n_params * n_params));
    ASSERT_EQ(pb_phi_model_params(m.m, quantity, n_params, p.data(), n_params * n_params, c.data()), PB_OK);
    int32_t power = 0;
    pb_phi_quantity_length_power(quantity, &power);
    for (double s_mm : {0.05, 0.4, 0.8, 1.15}) {
      std::vector<double> sd;
      std::vector<int32_t> flags;
      eval(m.m, kD, s_mm * 1e-3, 0, &sd, &flags);
      EXPECT_EQ(flags[quantity], 0);
      const double mc = monte_carlo_sd(model, p, c, s_mm / (kD * 1e3), 40000) * std::pow(kD, power);
      EXPECT_NEAR(sd[quantity] / mc, 1, 0.05) << pb_phi_quantity_key(quantity) << " M" << model << " at " << s_mm;
    }
  }
}

TEST(PhiModelApi, OutsideTheFittedRangeIsRefusedOrFlagged) {
  Model a;
  ASSERT_EQ(pb_phi_model_builtin("paper-A", &a.m), PB_OK);
  std::vector<double> v(PB_PHI_COUNT, 7.0);
  EXPECT_EQ(pb_phi_model_eval(a.m, kD, 1.5e-3, 0, PB_PHI_COUNT, v.data(), nullptr, nullptr), PB_ERR_OUT_OF_RANGE);
  const std::string message = pb_last_error();
  EXPECT_NE(message.find("PB_PHI_EXTRAPOLATE"), std::string::npos) << message;
  EXPECT_NE(message.find("0.00115"), std::string::npos) << message;  // the range in sigma at this d_mean
  EXPECT_EQ(v[0], 7.0);                                               // nothing written
  std::vector<int32_t> flags;
  const std::vector<double> x = eval(a.m, kD, 1.5e-3, PB_PHI_EXTRAPOLATE, nullptr, &flags);
  EXPECT_EQ(flags[PB_PHI_POROSITY], PB_PHI_VALUE_EXTRAPOLATED | PB_PHI_VALUE_NO_UNCERTAINTY);
  EXPECT_NEAR(x[PB_PHI_POROSITY], 0.4124 - 0.0005 * 1.5 - 0.0013 * 2.25, 1e-12);
  // The range is in sigma/d_mean: 1.5 mm is inside it at a d_mean twice the paper's.
  eval(a.m, 2 * kD, 1.5e-3, 0, nullptr, &flags);
  EXPECT_EQ(flags[PB_PHI_POROSITY], PB_PHI_VALUE_NO_UNCERTAINTY);
  // Both ends are inside, as fitted.
  eval(a.m, kD, 1.15e-3);
  eval(a.m, kD, 0.0001e-3);
  std::vector<double> c(PB_CLOSURE_COUNT);
  int32_t flag = 0;
  EXPECT_EQ(pb_phi_model_closure(a.m, PB_LAW_ERGUN, kD, 2e-3, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, c.data(), &flag),
            PB_ERR_OUT_OF_RANGE);
  ASSERT_EQ(pb_phi_model_closure(a.m, PB_LAW_ERGUN, kD, 2e-3, PB_PHI_EXTRAPOLATE, 1e-3, 998, 0.01, PB_CLOSURE_COUNT,
                                 c.data(), &flag), PB_OK);
  EXPECT_EQ(flag, PB_PHI_VALUE_EXTRAPOLATED);
}

TEST(PhiModelApi, CellsGiveTheSingleCellClosureBitForBit) {
  Model m;
  Fit phi, s0, k;
  study_like_model(m, phi, s0, k);
  const int n = 1000;
  std::vector<double> d(n), s(n);
  for (int i = 0; i < n; ++i) {
    d[i] = 1e-3 + 9e-3 * i / n;                       // 1 .. 10 mm
    s[i] = d[i] * (0.0001e-3 + (1.15e-3 - 0.0001e-3) * (i % 97) / 96.0) / kD;  // across the fitted sigma/d_e
  }
  for (int32_t law : {PB_LAW_ERGUN, PB_LAW_KOZENY_CARMAN, PB_LAW_NETWORK_ERGUN, PB_LAW_NETWORK_MACDONALD_ROUGH}) {
    std::vector<double> cd(n), cf(n), cp(n);
    std::vector<int32_t> fl(n, -1);
    ASSERT_EQ(pb_phi_model_closure_cells(m.m, law, n, d.data(), s.data(), 0, cd.data(), cf.data(), cp.data(),
                                         fl.data()), PB_OK) << pb_last_error();
    for (int i = 0; i < n; i += 37) {
      std::vector<double> c(PB_CLOSURE_COUNT);
      ASSERT_EQ(pb_phi_model_closure(m.m, law, d[i], s[i], 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, c.data(), nullptr),
                PB_OK);
      EXPECT_EQ(cd[i], c[PB_CLOSURE_D]);
      EXPECT_EQ(cf[i], c[PB_CLOSURE_F]);
      EXPECT_EQ(cp[i], c[PB_CLOSURE_POROSITY]);
      EXPECT_EQ(fl[i], 0);
    }
  }
  // The network law: A = 1/K of the model, B Ergun's at its porosity and d32.
  std::vector<double> c(PB_CLOSURE_COUNT), v = eval(m.m, 3e-3, 0.2e-3);
  ASSERT_EQ(pb_phi_model_closure(m.m, PB_LAW_NETWORK_ERGUN, 3e-3, 0.2e-3, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT,
                                 c.data(), nullptr), PB_OK);
  double A = 0, B = 0;
  pb_closure_coefficients(PB_LAW_ERGUN, v[PB_PHI_POROSITY], 6 / v[PB_PHI_S0_CARMAN], 1, &A, &B);
  EXPECT_NEAR(c[PB_CLOSURE_K] / v[PB_PHI_K], 1, 1e-15);
  EXPECT_NEAR(c[PB_CLOSURE_B] / B, 1, 1e-14);
}

TEST(PhiModelApi, CellsFrom8ThreadsGiveTheSerialBits) {
  Model m;
  Fit phi, s0, k;
  study_like_model(m, phi, s0, k);
  const int n = 200000;
  std::vector<double> d(n), s(n);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    d[i] = 1e-3 + 1e-2 * u(rng);
    s[i] = d[i] * (0.0001e-3 + (1.15e-3 - 0.0001e-3) * u(rng)) / kD;
  }
  std::vector<double> serial_d(n), serial_f(n), serial_p(n);
  ASSERT_EQ(pb_phi_model_closure_cells(m.m, PB_LAW_ERGUN, n, d.data(), s.data(), 0, serial_d.data(), serial_f.data(),
                                       serial_p.data(), nullptr), PB_OK);
  std::vector<double> td(n), tf(n), tp(n);
  std::vector<std::thread> threads;
  std::vector<pb_status> status(8, PB_ERR_INTERNAL);
  const int chunk = n / 8;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      const int lo = t * chunk;
      status[static_cast<std::size_t>(t)] = pb_phi_model_closure_cells(
          m.m, PB_LAW_ERGUN, chunk, d.data() + lo, s.data() + lo, 0, td.data() + lo, tf.data() + lo, tp.data() + lo,
          nullptr);
    });
  for (auto& t : threads) t.join();
  for (pb_status st : status) EXPECT_EQ(st, PB_OK);
  EXPECT_EQ(std::memcmp(td.data(), serial_d.data(), sizeof(double) * n), 0);
  EXPECT_EQ(std::memcmp(tf.data(), serial_f.data(), sizeof(double) * n), 0);
  EXPECT_EQ(std::memcmp(tp.data(), serial_p.data(), sizeof(double) * n), 0);
}

TEST(PhiModelApi, CellsNameTheFirstBadCellAndWriteNothing) {
  Model a;
  ASSERT_EQ(pb_phi_model_builtin("paper-A", &a.m), PB_OK);
  std::vector<double> d = {kD, kD, kD}, s = {0.1e-3, 3e-3, 0.2e-3}, out(3, 5.0);
  EXPECT_EQ(pb_phi_model_closure_cells(a.m, PB_LAW_ERGUN, 3, d.data(), s.data(), 0, out.data(), nullptr, nullptr,
                                       nullptr), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("cell 1"), std::string::npos) << pb_last_error();
  EXPECT_EQ(out[0], 5.0);
  s[1] = -1;
  EXPECT_EQ(pb_phi_model_closure_cells(a.m, PB_LAW_ERGUN, 3, d.data(), s.data(), 0, out.data(), nullptr, nullptr,
                                       nullptr), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("sigma[1]"), std::string::npos) << pb_last_error();
  s[1] = NAN;
  EXPECT_EQ(pb_phi_model_closure_cells(a.m, PB_LAW_ERGUN, 3, d.data(), s.data(), 0, out.data(), nullptr, nullptr,
                                       nullptr), PB_ERR_INVALID_ARGUMENT);
  // Extrapolated far enough, the porosity of Eq. 11 leaves (0, 1): NaN and flagged, the rest written.
  s[1] = 30e-3;
  std::vector<int32_t> flags(3, -1);
  EXPECT_EQ(pb_phi_model_closure_cells(a.m, PB_LAW_ERGUN, 3, d.data(), s.data(), PB_PHI_EXTRAPOLATE, out.data(),
                                       nullptr, nullptr, flags.data()), PB_ERR_NUMERICAL);
  EXPECT_NE(std::string(pb_last_error()).find("cell 1"), std::string::npos) << pb_last_error();
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_EQ(flags[1], PB_PHI_VALUE_EXTRAPOLATED | PB_PHI_VALUE_INVALID);
  EXPECT_EQ(flags[0], 0);
  EXPECT_GT(out[0], 0);
  EXPECT_EQ(pb_phi_model_closure_cells(a.m, PB_LAW_ERGUN, 3, d.data(), s.data(), 0, nullptr, nullptr, nullptr,
                                       nullptr), PB_ERR_NULL_POINTER);
  EXPECT_EQ(pb_phi_model_closure_cells(a.m, PB_LAW_ERGUN, 0, nullptr, nullptr, 0, nullptr, nullptr, nullptr, nullptr),
            PB_OK);
}

// ---- the reader --------------------------------------------------------------------------

// A valid hand-written model (printed parameters only), to be broken one key at a time.
nlohmann::json hand_written() {
  return nlohmann::json::parse(R"({
    "format": "porebed-phi-model", "format_version": 1, "name": "hand",
    "setup": {"d_mean": 0.002, "porosity": 0.4},
    "quantities": {
      "porosity": {"unit": "1", "length_power": 0, "model": "M2", "params": [0.41, -0.01, 0.02],
                   "covariance": [[1e-6, 0, 0], [0, 1e-6, 0], [0, 0, 1e-6]], "range": [0.0, 0.2]},
      "S0_carman": {"unit": "1/m", "length_power": -1, "model": "M4", "params": [6.1, -0.07, 9.6],
                    "range": [0.0, 0.2]}}})");
}

pb_status load_text(const std::string& text, pb_phi_model** out) {
  const std::string path = temp_path("reader.json");
  write_text(path, text);
  const pb_status s = pb_phi_model_load(path.c_str(), out);
  std::remove(path.c_str());
  return s;
}

void expect_refused(const nlohmann::json& j, pb_status status, const std::string& needle) {
  pb_phi_model* m = reinterpret_cast<pb_phi_model*>(1);
  EXPECT_EQ(load_text(j.dump(), &m), status) << j.dump();
  EXPECT_EQ(m, reinterpret_cast<pb_phi_model*>(1));
  EXPECT_NE(std::string(pb_last_error()).find(needle), std::string::npos) << pb_last_error() << "\n" << j.dump();
}

TEST(PhiModelApi, AHandWrittenModelReadsAndEvaluates) {
  pb_phi_model* raw = nullptr;
  ASSERT_EQ(load_text(hand_written().dump(), &raw), PB_OK) << pb_last_error();
  Model m{raw};
  const std::vector<double> v = eval(m.m, 0.002, 0.1 * 0.002);
  EXPECT_NEAR(v[PB_PHI_POROSITY], 0.41 - 0.001 + 0.0002, 1e-15);
  EXPECT_NEAR(v[PB_PHI_S0_CARMAN], (6.1 - 0.07 * std::exp(0.96)) / 0.002, 1e-9);
  std::vector<double> c(PB_CLOSURE_COUNT);
  ASSERT_EQ(pb_phi_model_closure(m.m, PB_LAW_ERGUN, 0.002, 0.0002, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, c.data(),
                                 nullptr), PB_OK);
}

TEST(PhiModelApi, TheReaderRefusesEveryKindOfBrokenFile) {
  // Not JSON at all, or cut short.
  pb_phi_model* m = nullptr;
  const std::string text = hand_written().dump();
  EXPECT_EQ(load_text(text.substr(0, text.size() / 2), &m), PB_ERR_PARSE);
  EXPECT_NE(std::string(pb_last_error()).find("not valid JSON"), std::string::npos) << pb_last_error();
  EXPECT_EQ(load_text("", &m), PB_ERR_PARSE);
  EXPECT_EQ(load_text(std::string("\0\1\2", 3), &m), PB_ERR_PARSE);
  EXPECT_EQ(pb_phi_model_load("/nonexistent/model.json", &m), PB_ERR_IO);
  EXPECT_EQ(pb_phi_model_load(::testing::TempDir().c_str(), &m), PB_ERR_IO);

  auto with = [](auto change) {
    nlohmann::json j = hand_written();
    change(j);
    return j;
  };
  expect_refused(with([](nlohmann::json& j) { j["format"] = "other"; }), PB_ERR_PARSE, "not a porebed Phi model");
  expect_refused(with([](nlohmann::json& j) { j.erase("format_version"); }), PB_ERR_PARSE, "format_version");
  expect_refused(with([](nlohmann::json& j) { j["format_version"] = 2; }), PB_ERR_UNSUPPORTED, "newer");
  expect_refused(with([](nlohmann::json& j) { j["format_version"] = 0; }), PB_ERR_PARSE, "format_version");
  expect_refused(with([](nlohmann::json& j) { j["format_version"] = "1"; }), PB_ERR_PARSE, "format_version");
  expect_refused(with([](nlohmann::json& j) { j["format_version"] = 1.5; }), PB_ERR_PARSE, "whole number");
  expect_refused(with([](nlohmann::json& j) { j.erase("setup"); }), PB_ERR_PARSE, "\"setup\" is missing");
  expect_refused(with([](nlohmann::json& j) { j["setup"].erase("d_mean"); }), PB_ERR_PARSE, "d_mean");
  expect_refused(with([](nlohmann::json& j) { j["setup"]["d_mean"] = -1; }), PB_ERR_PARSE, "d_mean");
  expect_refused(with([](nlohmann::json& j) { j["setup"]["porosity"] = 1.5; }), PB_ERR_PARSE, "setup.porosity");
  expect_refused(with([](nlohmann::json& j) { j.erase("quantities"); }), PB_ERR_PARSE, "quantities");
  expect_refused(with([](nlohmann::json& j) { j["quantities"] = nlohmann::json::object(); }), PB_ERR_PARSE,
                 "no quantity");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["model"] = "M7"; }), PB_ERR_PARSE,
                 "\"M7\" is not a model name");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"].erase("params"); }), PB_ERR_PARSE,
                 "quantities.porosity: the key \"params\" is missing");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["params"] = {0.4, 0.1}; }), PB_ERR_PARSE,
                 "array of 3 numbers");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["params"][1] = nullptr; }), PB_ERR_PARSE,
                 "params[1]");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["length_power"] = 1; }), PB_ERR_PARSE,
                 "length_power");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["unit"] = "m"; }), PB_ERR_PARSE, "unit");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["range"] = {0.2, 0.1}; }), PB_ERR_PARSE,
                 "empty");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["covariance"][0][0] = -1e-6; }),
                 PB_ERR_PARSE, "not positive definite");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["covariance"][0][1] = 1e-7; }),
                 PB_ERR_PARSE, "not symmetric");
  expect_refused(with([](nlohmann::json& j) {
                   j["quantities"]["porosity"]["covariance"] = {{1, 2, 0}, {2, 1, 0}, {0, 0, 1}};
                 }),
                 PB_ERR_PARSE, "not positive definite");
  expect_refused(with([](nlohmann::json& j) { j["quantities"]["porosity"]["covariance"] = {{1, 0}, {0, 1}}; }),
                 PB_ERR_PARSE, "covariance");
  expect_refused(with([](nlohmann::json& j) {
                   j["quantities"]["S0_carman"]["model"] = "M6";
                   j["quantities"]["S0_carman"]["params"] = {1, 2};
                 }),
                 PB_ERR_PARSE, "x > 0");
  // Numbers JSON cannot hold: NaN is not JSON, 1e999 overflows.
  std::string nan_text = text;
  nan_text.replace(nan_text.find("0.41"), 4, "NaN");
  EXPECT_EQ(load_text(nan_text, &m), PB_ERR_PARSE);
  std::string inf_text = text;
  inf_text.replace(inf_text.find("0.41"), 4, "1e999");
  EXPECT_EQ(load_text(inf_text, &m), PB_ERR_PARSE);
  EXPECT_EQ(load_text(text + "x", &m), PB_ERR_PARSE);  // trailing content
}

TEST(PhiModelApi, TheInternalFormMustAgreeWithThePrintedOne) {
  Model m;
  Fit phi, s0, k;
  study_like_model(m, phi, s0, k);
  const std::string path = temp_path("agree.json");
  ASSERT_EQ(pb_phi_model_write(m.m, path.c_str()), PB_OK);
  const nlohmann::json written = nlohmann::json::parse(read_text(path));
  std::remove(path.c_str());
  EXPECT_EQ(written["format_version"], 1);
  EXPECT_EQ(written["source"]["sha256"], std::string(64, 'a'));
  ASSERT_TRUE(written["quantities"]["K"].contains("internal"));
  // Reads back to the same bits.
  pb_phi_model* again = nullptr;
  ASSERT_EQ(load_text(written.dump(), &again), PB_OK) << pb_last_error();
  Model b{again};
  const std::vector<double> v1 = eval(m.m, 3e-3, 0.3e-3), v2 = eval(b.m, 3e-3, 0.3e-3);
  EXPECT_EQ(std::memcmp(v1.data(), v2.data(), sizeof(double) * PB_PHI_COUNT), 0);
  nlohmann::json edited = written;
  edited["quantities"]["K"]["params"][0] = edited["quantities"]["K"]["params"][0].get<double>() * 1.01;
  expect_refused(edited, PB_ERR_PARSE, "disagrees with the internal form");
  edited = written;
  edited["quantities"]["K"]["covariance"] = nullptr;
  expect_refused(edited, PB_ERR_PARSE, "only one of");
  // A quantity of a newer porebed is skipped with a warning, the rest kept.
  edited = written;
  edited["quantities"]["future_quantity"] = written["quantities"]["K"];
  struct Log {
    std::string text;
  } log;
  pb_set_log_callback([](void* user, int32_t, const char* message) { static_cast<Log*>(user)->text += message; },
                      &log, PB_LOG_WARNING);
  pb_phi_model* skipped = nullptr;
  EXPECT_EQ(load_text(edited.dump(), &skipped), PB_OK) << pb_last_error();
  pb_set_log_callback(nullptr, nullptr, PB_LOG_DEBUG);
  pb_phi_model_destroy(skipped);
  EXPECT_NE(log.text.find("future_quantity"), std::string::npos) << log.text;
}

TEST(PhiModelApi, BuilderChecksItsArguments) {
  pb_phi_model* raw = nullptr;
  EXPECT_EQ(pb_phi_model_create(0, &raw), PB_ERR_OUT_OF_RANGE);
  ASSERT_EQ(pb_phi_model_create(kD, &raw), PB_OK);
  Model m{raw};
  const std::string path = temp_path("empty.json");
  EXPECT_EQ(pb_phi_model_write(m.m, path.c_str()), PB_ERR_OUT_OF_RANGE);  // no function yet
  EXPECT_EQ(pb_phi_model_set_text(m.m, PB_PHI_FIELD_ORIGIN, "x"), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_phi_model_set_text(m.m, PB_PHI_FIELD_SOURCE_SHA256, "abc"), PB_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(pb_phi_model_set_text(m.m, PB_PHI_FIELD_NAME, "a\nb"), PB_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(pb_phi_model_set_setup(m.m, PB_PHI_SETUP_D_MEAN, 1e-3), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_phi_model_set_setup(m.m, PB_PHI_SETUP_SEEDS, 2.5), PB_ERR_OUT_OF_RANGE);
  const double p[3] = {1001, -9.6, 2}, bad_c[9] = {1, 0, 0, 0, -1, 0, 0, 0, 1};
  EXPECT_EQ(pb_phi_model_add_function(m.m, PB_PHI_S0_CARMAN, 4, 2, p, nullptr, 1e-3, 0, 1.15, 0), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_phi_model_add_function(m.m, PB_PHI_S0_CARMAN, 4, 3, p, bad_c, 1e-3, 0, 1.15, 0),
            PB_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(pb_phi_model_add_function(m.m, PB_PHI_S0_CARMAN, 4, 3, p, nullptr, 1e-3, 1.15, 0, 0), PB_ERR_OUT_OF_RANGE);
  ASSERT_EQ(pb_phi_model_add_function(m.m, PB_PHI_S0_CARMAN, 4, 3, p, nullptr, 1e-3, 0, 1.15, 0), PB_OK);
  ASSERT_EQ(pb_phi_model_write(m.m, path.c_str()), PB_OK);
  std::remove(path.c_str());
  Fit fit;
  const double x[4] = {1, 2, 3, 4}, y[4] = {1, 2, 3, 4.5};
  ASSERT_EQ(pb_fit_models(4, x, y, nullptr, 1, &fit.f), PB_OK);
  EXPECT_EQ(pb_phi_model_add_fit(m.m, PB_PHI_POROSITY, fit.f, PB_MODEL_M2, 1e-3), PB_ERR_OUT_OF_RANGE);  // not fitted
  EXPECT_EQ(pb_phi_model_add_fit(m.m, PB_PHI_COUNT, fit.f, PB_MODEL_BEST, 1e-3), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_phi_model_add_fit(m.m, PB_PHI_POROSITY, fit.f, PB_MODEL_BEST, 0), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_phi_model_add_fit(m.m, PB_PHI_POROSITY, fit.f, PB_MODEL_BEST, 1e-3), PB_OK);
}

TEST(PhiModelApi, KeysAndUnitsComeFromTheLists) {
  EXPECT_EQ(pb_phi_quantity_count(), PB_PHI_COUNT);
  EXPECT_STREQ(pb_phi_quantity_key(PB_PHI_S0_CARMAN), "S0_carman");
  EXPECT_STREQ(pb_phi_quantity_unit(PB_PHI_K), "m^2");
  EXPECT_EQ(pb_phi_quantity_key(-1), nullptr);
  EXPECT_EQ(pb_phi_quantity_unit(PB_PHI_COUNT), nullptr);
  EXPECT_EQ(pb_phi_setup_value_count(), PB_PHI_SETUP_COUNT);
  EXPECT_STREQ(pb_phi_setup_key(PB_PHI_SETUP_D_MEAN), "d_mean");
  EXPECT_STREQ(pb_phi_setup_unit(PB_PHI_SETUP_D_MEAN), "m");
  EXPECT_EQ(pb_phi_setup_key(PB_PHI_SETUP_COUNT), nullptr);
  int32_t power = 0;
  EXPECT_EQ(pb_phi_quantity_length_power(PB_PHI_COUNT, &power), PB_ERR_OUT_OF_RANGE);
  const std::vector<std::pair<int32_t, int32_t>> powers = {
      {PB_PHI_POROSITY, 0}, {PB_PHI_VS, 3}, {PB_PHI_LC, 1}, {PB_PHI_SP, 2}, {PB_PHI_S0_KOZENY, -1},
      {PB_PHI_D32, 1},      {PB_PHI_TAU, 0}, {PB_PHI_K_CORE, 2}, {PB_PHI_DIRECT_S0_CARMAN, -1}, {PB_PHI_ERGUN_CONSTANT, 0}};
  for (const auto& [q, p] : powers) {
    ASSERT_EQ(pb_phi_quantity_length_power(q, &power), PB_OK);
    EXPECT_EQ(power, p) << pb_phi_quantity_key(q);
  }
}

}  // namespace
