// Tortuosity-porosity correlations (docs/method.md#correlations, paper Fig. 19): values at phi = 0.4
// by hand, tau >= 1, the tau^2 conversion, the table's completeness and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "closure/tortuosity_correlations.h"
#include "util/error.h"

namespace {

void expect_rel(double actual, double expected, double tolerance) {
  EXPECT_NEAR(actual, expected, tolerance * std::fabs(expected)) << "expected " << expected;
}

TEST(TortuosityCorrelations, EachAtPorosityPointFourByHand) {
  // ln 0.4 = -0.916290731874155. Published quantity -> tau:
  const std::map<std::string, double> expected = {
      // tau^2 = 1 - 0.5 ln 0.4 = 1.458145365937 -> tau = 1.207536900445
      {"weissberg", 1.2075369004453145},
      // tau^2 = 0.4^-0.5 = 1.581138830084 -> tau = 0.4^-0.25 = 1.257433429683
      {"bruggeman", 1.2574334296829355},
      // tau^2 = 1 + 0.5 * 0.6 = 1.3 -> tau = 1.140175425099
      {"maxwell", 1.140175425099138},
      // 0.6^(2/3) = 0.711378660898; tau = 0.4 / 0.288621339102 = 1.385898912549
      {"du_plessis_masliyah", 1.385898912549414},
      // tau = 1 + 0.41 * 0.916290731874 = 1.375679200068
      {"comiti_renaud", 1.3756792000684035},
      // tau = 0.4^-0.4 = exp(0.366516292750) = 1.442699905907
      {"mota", 1.4426999059072136},
      // tau^2 = 1 + 3 * 0.6 = 2.8 -> tau = 1.673320053068
      {"iversen_jorgensen", 1.6733200530681511},
      // tau^2 = 1 - ln 0.16 = 1 + 1.832581463748 = 2.832581463748 -> tau = 1.683027469695
      {"boudreau", 1.6830274696951057},
      // tau^2 = 0.4^(-1/3) = 1.357208808297 -> tau = 0.4^(-1/6) = 1.164993050751
      {"millington", 1.164993050750713},
      // m = 1.3: tau^2 = 0.4^(-0.3) = 1.316382...; tau = 0.4^(-0.15) = 1.147337005563
      {"archie", 1.1473370055629852},
      // tau = 1 + 0.8 * 0.6 = 1.48
      {"koponen", 1.48},
      // tau = 1 + 0.77 * 0.916290731874 = 1.705543863543
      {"matyka", 1.7055438635430993},
      // 0.6^(1/3) = 0.843432665302; tau^2 = 0.4 / 0.156567334698 = 2.554791...; tau = 1.598377717
      {"beeckman", 1.5983777169992583},
      // tau = sqrt(2), independent of porosity
      {"carman", 1.4142135623730951},
  };
  EXPECT_EQ(expected.size(), pb::tortuosity_correlations().size());
  for (const auto& c : pb::tortuosity_correlations()) {
    ASSERT_TRUE(expected.count(c.key)) << "no hand value for " << c.key;
    expect_rel(pb::evaluate_tortuosity(c.key, 0.4), expected.at(c.key), 1e-12);
  }
}

TEST(TortuosityCorrelations, AtLeastOneOverTheirValidRange) {
  for (const auto& c : pb::tortuosity_correlations()) {
    const int n = 1000;
    for (int i = 1; i < n; ++i) {
      const double phi = c.phi_min + (c.phi_max - c.phi_min) * i / n;
      EXPECT_GE(pb::evaluate_tortuosity(c.key, phi), 1.0) << c.key << " at " << phi;
    }
    // And close to the ends of the range.
    EXPECT_GE(pb::evaluate_tortuosity(c.key, std::nextafter(c.phi_max, 0.0)), 1.0) << c.key;
    EXPECT_GE(pb::evaluate_tortuosity(c.key, c.phi_min + 1e-9), 1.0) << c.key;
  }
}

TEST(TortuosityCorrelations, PublishedTauSquaredIsConvertedToTau) {
  int squared = 0;
  for (const auto& c : pb::tortuosity_correlations()) {
    for (double phi : {0.35, 0.4, 0.413, 0.7}) {
      const double published = c.published_value(phi, c.parameter);
      const double tau = pb::evaluate_tortuosity(c.key, phi);
      if (c.published == pb::PublishedQuantity::TauSquared)
        expect_rel(tau * tau, published, 1e-14);
      else
        EXPECT_EQ(tau, published) << c.key;
    }
    squared += c.published == pb::PublishedQuantity::TauSquared;
  }
  EXPECT_GE(squared, 5);  // the diffusive/electrical factors
  // Two entries by hand: Boudreau publishes tau^2 = 1 - ln(phi^2), Koponen tau itself.
  EXPECT_DOUBLE_EQ(pb::evaluate_tortuosity("boudreau", 0.5), std::sqrt(1.0 - std::log(0.25)));
  EXPECT_DOUBLE_EQ(pb::evaluate_tortuosity("koponen", 0.5), 1.4);
}

TEST(TortuosityCorrelations, TableIsCompleteAndKeysAreUnique) {
  std::set<std::string> keys;
  for (const auto& c : pb::tortuosity_correlations()) {
    EXPECT_TRUE(keys.insert(c.key).second) << "duplicate " << c.key;
    EXPECT_NE(std::string(c.name), "");
    EXPECT_TRUE(std::regex_search(std::string(c.reference), std::regex("\\b(18|19|20)[0-9]{2}\\b")))
        << c.key << " has no year";
    EXPECT_NE(std::string(c.formula), "");
    EXPECT_NE(std::string(c.confirmation), "");
    EXPECT_NE(c.published_value, nullptr);
    EXPECT_LT(c.phi_min, c.phi_max);
    EXPECT_GE(c.phi_min, 0.0);
    EXPECT_LE(c.phi_max, 1.0);
    if (c.parameter_name) {
      EXPECT_GE(c.parameter, c.parameter_min) << c.key;
      EXPECT_LE(c.parameter, c.parameter_max) << c.key;
    } else {
      EXPECT_TRUE(std::isnan(c.parameter)) << c.key;
    }
    EXPECT_EQ(&pb::tortuosity_correlation(c.key), &c);
  }
  for (const char* required : {"weissberg", "bruggeman", "maxwell", "du_plessis_masliyah",
                               "comiti_renaud", "mota", "iversen_jorgensen", "boudreau",
                               "millington", "archie", "koponen", "matyka", "beeckman"})
    EXPECT_TRUE(keys.count(required)) << required;
  EXPECT_STREQ(pb::to_string(pb::tortuosity_correlation("weissberg").kind), "diffusive");
  EXPECT_STREQ(pb::to_string(pb::tortuosity_correlation("matyka").kind), "hydraulic");
  EXPECT_STREQ(pb::to_string(pb::tortuosity_correlation("archie").kind), "electrical");
  EXPECT_STREQ(pb::to_string(pb::tortuosity_correlation("du_plessis_masliyah").kind), "geometric");
  EXPECT_STREQ(pb::to_string(pb::PublishedQuantity::TauSquared), "tau^2");
  EXPECT_STREQ(pb::to_string(pb::PublishedQuantity::Tau), "tau");
}

TEST(TortuosityCorrelations, ConstantsCanBeOverridden) {
  // Comiti-Renaud with p = 0.5: 1 + 0.5 ln 2.5 = 1.458145365937.
  expect_rel(pb::evaluate_tortuosity("comiti_renaud", 0.4, 0.5), 1.4581453659370776, 1e-12);
  // Archie with m = 1.5 is Bruggeman: tau^2 = phi^(1 - 1.5) = phi^(-1/2).
  expect_rel(pb::evaluate_tortuosity("archie", 0.4, 1.5), pb::evaluate_tortuosity("bruggeman", 0.4),
             1e-14);
  // Iversen-Jorgensen with n = 2: tau^2 = 1 + 2 * 0.6 = 2.2.
  expect_rel(pb::evaluate_tortuosity("iversen_jorgensen", 0.4, 2.0), std::sqrt(2.2), 1e-14);
  // The default constant gives the same as the one-argument call.
  EXPECT_EQ(pb::evaluate_tortuosity("matyka", 0.5, 0.77), pb::evaluate_tortuosity("matyka", 0.5));
}

template <class F>
void expect_error(F f, pb::ErrorKind kind, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no pb::Error thrown";
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    for (const char* part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' missing from: " << e.what();
  }
}

TEST(TortuosityCorrelations, BadInputsAreNamed) {
  using K = pb::ErrorKind;
  expect_error([] { pb::evaluate_tortuosity("nope", 0.4); }, K::InvalidArgument,
               {"key = \"nope\" is not a known tortuosity correlation", "weissberg", "beeckman"});
  for (double phi : {0.0, 1.0, -0.2, 1.2})
    expect_error([&] { pb::evaluate_tortuosity("weissberg", phi); }, K::OutOfRange,
                 {"porosity = ", "it must lie in (0, 1)"});
  expect_error([] { pb::evaluate_tortuosity("weissberg", NAN); }, K::InvalidArgument,
               {"porosity = NaN"});
  // Matyka's fit holds above the critical porosity only.
  expect_error([] { pb::evaluate_tortuosity("matyka", 0.3); }, K::OutOfRange,
               {"porosity = 0.3", "it must lie in (0.33, 1)"});
  expect_error([] { pb::evaluate_tortuosity("weissberg", 0.4, 1.0); }, K::InvalidArgument,
               {"parameter = 1", "has no adjustable constant"});
  expect_error([] { pb::evaluate_tortuosity("archie", 0.4, 0.5); }, K::OutOfRange,
               {"parameter (m) = 0.5", "it must lie in [1, 5]"});
  expect_error([] { pb::evaluate_tortuosity("comiti_renaud", 0.4, NAN); }, K::InvalidArgument,
               {"parameter (p) = NaN"});
}

}  // namespace
