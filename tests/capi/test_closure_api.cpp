// pb_closure_* and the tortuosity correlations through the C ABI.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace {

constexpr double kD = 6.072e-3, kPhi = 0.413;

TEST(ClosureApi, ErgunForThePapersBed) {
  // Issue 5 acceptance: Ergun for d = 6.072 mm, phi = 0.413 gives d ~ 1.99e7 1/m^2 and
  // f ~ 4.80e3 1/m. By hand: (1-phi)^2 = 0.344569, phi^3 = 0.070444997, d^2 = 3.6869184e-5 m^2,
  // A = 150 * 0.344569 / (0.070444997 * 3.6869184e-5) = 1.99000e7; B = 1.75 * 0.587 /
  // (0.070444997 * 6.072e-3) = 2401.56, f = 2B = 4803.13.
  double A = 0, B = 0;
  ASSERT_EQ(pb_closure_coefficients(PB_LAW_ERGUN, kPhi, kD, 1, &A, &B), PB_OK);
  const double phi3 = kPhi * kPhi * kPhi;
  EXPECT_NEAR(A / (150 * (1 - kPhi) * (1 - kPhi) / (phi3 * kD * kD)), 1, 1e-12);
  EXPECT_NEAR(B / (1.75 * (1 - kPhi) / (phi3 * kD)), 1, 1e-12);
  EXPECT_NEAR(A / 1.99e7, 1, 0.005);
  EXPECT_NEAR(2 * B / 4.80e3, 1, 0.005);
}

TEST(ClosureApi, LawsAgreeWhereTheyShouldAndTheRuntimeCallMatches) {
  double kc = 0, b = 0, mac = 0, mb = 0, custom = 0;
  ASSERT_EQ(pb_closure_coefficients(PB_LAW_KOZENY_CARMAN, kPhi, kD, 1, &kc, &b), PB_OK);
  ASSERT_EQ(pb_closure_coefficients(PB_LAW_MACDONALD_SMOOTH, kPhi, kD, 1, &mac, &mb), PB_OK);
  EXPECT_NEAR(kc / mac, 1, 1e-14);  // k0 tau_f = 5 with S0 = 6/d is Macdonald's 180
  EXPECT_EQ(b, 0);
  ASSERT_EQ(pb_closure_kozeny_carman(kPhi, 6 / kD, 2.5, 2.0, &custom), PB_OK);
  EXPECT_DOUBLE_EQ(custom, kc);
  double paper = 0;
  ASSERT_EQ(pb_closure_coefficients(PB_LAW_KOZENY_CARMAN_PAPER, kPhi, kD, 1.208, &paper, &b), PB_OK);
  EXPECT_NEAR(paper / kc, 1.208 * 1.208, 1e-12);  // 5 tau^2 against 5 (which already holds tau_f ~ 2)

  std::vector<double> v(PB_CLOSURE_COUNT);
  ASSERT_EQ(pb_closure_runtime(PB_LAW_ERGUN, kD, 0.0, kPhi, 0, 1e-3, 998.2, 0.01, PB_CLOSURE_COUNT, v.data()), PB_OK);
  double A = 0, B = 0, dpdx = 0;
  pb_closure_coefficients(PB_LAW_ERGUN, kPhi, kD, 1, &A, &B);
  EXPECT_NEAR(v[PB_CLOSURE_A] / A, 1, 1e-12);
  EXPECT_NEAR(v[PB_CLOSURE_D] / A, 1, 1e-12);
  EXPECT_NEAR(v[PB_CLOSURE_F] / (2 * B), 1, 1e-12);
  EXPECT_NEAR(v[PB_CLOSURE_K] * A, 1, 1e-12);
  ASSERT_EQ(pb_closure_pressure_gradient(A, B, 1e-3, 998.2, 0.01, &dpdx), PB_OK);
  EXPECT_NEAR(v[PB_CLOSURE_PRESSURE_GRAD], dpdx, 1e-9);
  EXPECT_NEAR(dpdx, A * 1e-3 * 0.01 + B * 998.2 * 1e-4, 1e-9);
  EXPECT_NEAR(v[PB_CLOSURE_REYNOLDS], 998.2 * 0.01 * kD / (1e-3 * (1 - kPhi)), 1e-9);

  // sigma > 0 raises d32 above d_e (large spheres carry more volume than surface).
  ASSERT_EQ(pb_closure_runtime(PB_LAW_KOZENY_CARMAN_PAPER, kD, 0.6e-3, kPhi, 0, 1e-3, 998.2, 0.01,
                               PB_CLOSURE_COUNT, v.data()), PB_OK);
  EXPECT_GT(v[PB_CLOSURE_D32], kD);
  EXPECT_NEAR(v[PB_CLOSURE_TAU], 1.208 + 0.006 * std::exp(1.54 * 0.6), 1e-12);  // paper Eq. 20
  EXPECT_STREQ(pb_closure_value_key(PB_CLOSURE_F), "f");
  EXPECT_STREQ(pb_closure_value_unit(PB_CLOSURE_A), "1/m^2");
  EXPECT_EQ(pb_closure_value_key(PB_CLOSURE_COUNT), nullptr);
  EXPECT_EQ(pb_closure_value_count(), PB_CLOSURE_COUNT);
}

TEST(ClosureApi, OpenFoamEntryIsAQueryThenFillDictionary) {
  double A = 0, B = 0;
  pb_closure_coefficients(PB_LAW_ERGUN, kPhi, kD, 1, &A, &B);
  int64_t length = 0;
  ASSERT_EQ(pb_closure_openfoam_entry(A, B, "bed", "packedBed", 0, nullptr, &length), PB_OK);
  ASSERT_GT(length, 100);
  std::string small(10, '\0');
  EXPECT_EQ(pb_closure_openfoam_entry(A, B, "bed", "packedBed", 10, small.data(), &length),
            PB_ERR_BUFFER_TOO_SMALL);
  std::vector<char> text(static_cast<std::size_t>(length));
  ASSERT_EQ(pb_closure_openfoam_entry(A, B, "bed", "packedBed", length, text.data(), &length), PB_OK);
  const std::string s(text.data());
  EXPECT_EQ(static_cast<int64_t>(s.size()) + 1, length);
  EXPECT_TRUE(std::regex_search(s, std::regex("type\\s+DarcyForchheimer;")));
  EXPECT_TRUE(std::regex_search(s, std::regex("cellZone\\s+packedBed;")));
  int depth = 0;
  for (char c : s) {
    depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    ASSERT_GE(depth, 0);
  }
  EXPECT_EQ(depth, 0);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(s, m, std::regex("\\bd\\s+\\(([^ ]+) ([^ ]+) ([^ )]+)\\);")));
  EXPECT_EQ(std::stod(m[1]), A);
  EXPECT_EQ(std::stod(m[3]), A);
  ASSERT_TRUE(std::regex_search(s, m, std::regex("\\bf\\s+\\(([^ ]+) ([^ ]+) ([^ )]+)\\);")));
  EXPECT_EQ(std::stod(m[2]), 2 * B);
  EXPECT_EQ(pb_closure_openfoam_entry(-A, B, "bed", "z", 0, nullptr, &length), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_closure_openfoam_entry(A, B, "a b", "z", 0, nullptr, &length), PB_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pb_last_error()).find("zone_name"), std::string::npos) << pb_last_error();
}

TEST(ClosureApi, BadArguments) {
  double A, B, v[PB_CLOSURE_COUNT];
  EXPECT_EQ(pb_closure_coefficients(9, kPhi, kD, 1, &A, &B), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("law"), std::string::npos);
  EXPECT_EQ(pb_closure_coefficients(PB_LAW_ERGUN, 1.2, kD, 1, &A, &B), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("porosity"), std::string::npos);
  EXPECT_EQ(pb_closure_coefficients(PB_LAW_ERGUN, kPhi, -kD, 1, &A, &B), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_closure_coefficients(PB_LAW_KOZENY_CARMAN_PAPER, kPhi, kD, NAN, &A, &B), PB_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(pb_closure_coefficients(PB_LAW_ERGUN, kPhi, kD, NAN, &A, &B), PB_OK);  // tau unused
  EXPECT_EQ(pb_closure_coefficients(PB_LAW_ERGUN, kPhi, kD, 1, nullptr, &B), PB_ERR_NULL_POINTER);
  EXPECT_EQ(pb_closure_runtime(PB_LAW_ERGUN, kD, 2e-3, kPhi, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, v),
            PB_ERR_OUT_OF_RANGE);  // the Gaussian reaches d <= 0
  EXPECT_EQ(pb_closure_runtime(PB_LAW_ERGUN, kD, 0, kPhi, 0, -1e-3, 998, 0.01, PB_CLOSURE_COUNT, v),
            PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("mu"), std::string::npos);
  EXPECT_EQ(pb_closure_runtime(PB_LAW_KOZENY_CARMAN_PAPER, kD, 0, kPhi, 0.5, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, v),
            PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("tau"), std::string::npos);
  EXPECT_EQ(pb_closure_runtime(PB_LAW_ERGUN, kD, 0, kPhi, 0, 1e-3, 998, 0.01, 3, v), PB_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(pb_closure_for_distribution(nullptr, PB_LAW_ERGUN, kPhi, 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, v),
            PB_ERR_NULL_POINTER);
}

TEST(TortuosityCorrelations, EveryEntryIsDescribedAndAtLeastOne) {
  const int32_t n = pb_tortuosity_correlation_count();
  ASSERT_GE(n, 13);  // the docs/method.md#correlations list
  for (int32_t i = 0; i < n; ++i) {
    const std::string key = pb_tortuosity_correlation_text(i, PB_CORRELATION_KEY);
    for (int32_t f = PB_CORRELATION_KEY; f <= PB_CORRELATION_CONFIRMATION; ++f)
      ASSERT_NE(pb_tortuosity_correlation_text(i, f), nullptr) << key << " field " << f;
    const std::string kind = pb_tortuosity_correlation_text(i, PB_CORRELATION_KIND);
    EXPECT_TRUE(kind == "geometric" || kind == "hydraulic" || kind == "diffusive" || kind == "electrical") << kind;
    double lo = 0, hi = 0;
    ASSERT_EQ(pb_tortuosity_correlation_range(i, &lo, &hi, nullptr, nullptr, nullptr), PB_OK);
    if (lo < 0.4 && 0.4 < hi) {
      double tau = 0;
      ASSERT_EQ(pb_tortuosity_correlation_eval(key.c_str(), 0.4, &tau), PB_OK) << pb_last_error();
      EXPECT_GE(tau, 1.0) << key;
    }
  }
  EXPECT_EQ(pb_tortuosity_correlation_text(n, PB_CORRELATION_KEY), nullptr);
  EXPECT_EQ(pb_tortuosity_correlation_text(0, 99), nullptr);
  double tau = 0;
  ASSERT_EQ(pb_tortuosity_correlation_eval("weissberg", 0.4, &tau), PB_OK);
  EXPECT_NEAR(tau, std::sqrt(1 - 0.5 * std::log(0.4)), 1e-14);  // published as tau^2
  ASSERT_EQ(pb_tortuosity_correlation_eval_with("comiti_renaud", 0.4, 0.5, &tau), PB_OK);
  EXPECT_NEAR(tau, 1 + 0.5 * std::log(1 / 0.4), 1e-14);
  EXPECT_EQ(pb_tortuosity_correlation_eval("no_such", 0.4, &tau), PB_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pb_last_error()).find("weissberg"), std::string::npos);  // lists the keys
  EXPECT_EQ(pb_tortuosity_correlation_eval("weissberg", 1.5, &tau), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_tortuosity_correlation_eval(nullptr, 0.4, &tau), PB_ERR_NULL_POINTER);
  EXPECT_EQ(pb_tortuosity_correlation_range(-1, nullptr, nullptr, nullptr, nullptr, nullptr), PB_ERR_OUT_OF_RANGE);
}

}  // namespace
