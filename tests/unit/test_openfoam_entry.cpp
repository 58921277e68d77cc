// The OpenFOAM DarcyForchheimer porosityProperties entry (docs/method.md#closures): structure,
// exact numbers, and refusal of negative/non-finite coefficients and bad names.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>

#include "closure/closure_laws.h"
#include "closure/openfoam_entry.h"
#include "util/error.h"

namespace {

// Collapses runs of blanks so the checks do not depend on column alignment.
std::string squeeze(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  return out;
}

bool braces_balanced(const std::string& s) {
  int depth = 0;
  for (char c : s) {
    if (c == '{') ++depth;
    if (c == '}' && --depth < 0) return false;
  }
  return depth == 0;
}

// The three components of `key (x y z);`, parsed with strtod; fails the test when absent.
std::array<double, 3> vector_entry(const std::string& text, const std::string& key) {
  const std::regex re("\\n\\s*" + key + "\\s+\\(([^ ()]+) ([^ ()]+) ([^ ()]+)\\);");
  std::smatch m;
  if (!std::regex_search(text, m, re)) {
    ADD_FAILURE() << "no '" << key << " (a a a);' in:\n" << text;
    return {NAN, NAN, NAN};
  }
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i) {
    const std::string token = m[i + 1].str();
    char* end = nullptr;
    v[i] = std::strtod(token.c_str(), &end);
    EXPECT_EQ(*end, '\0') << token;
  }
  return v;
}

std::string message_of_call(const pb::ClosureCoefficients& c, const std::string& zone,
                            const std::string& cell_zone, pb::ErrorKind expected_kind) {
  try {
    pb::openfoam_darcy_forchheimer_entry(c, zone, cell_zone);
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), expected_kind) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted zone '" << zone << "', cellZone '" << cell_zone << "'";
  return "";
}

TEST(OpenFoamEntry, StructureOfTheErgunEntry) {
  const auto c = pb::ergun(0.413, 6.072e-3);
  const std::string text = pb::openfoam_darcy_forchheimer_entry(c, "porosity1", "packedBed");
  const std::string s = squeeze(text);
  EXPECT_TRUE(braces_balanced(text)) << text;
  EXPECT_EQ(text.rfind("porosity1\n{\n", 0), 0u) << text;  // the entry is named by zone_name
  EXPECT_NE(s.find("type DarcyForchheimer;"), std::string::npos) << text;
  EXPECT_NE(s.find("active yes;"), std::string::npos);
  EXPECT_NE(s.find("cellZone packedBed;"), std::string::npos);
  EXPECT_NE(s.find("DarcyForchheimerCoeffs\n {"), std::string::npos);
  EXPECT_NE(s.find("coordinateSystem\n {"), std::string::npos);
  EXPECT_NE(s.find("type cartesian;"), std::string::npos);
  EXPECT_NE(s.find("origin (0 0 0);"), std::string::npos);
  EXPECT_NE(s.find("e1 (1 0 0);"), std::string::npos);
  EXPECT_NE(s.find("e2 (0 1 0);"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
  // d and f sit inside the Coeffs sub-dictionary, not at the top level of the entry.
  EXPECT_LT(text.find("DarcyForchheimerCoeffs"), text.find("d   ("));
}

TEST(OpenFoamEntry, NumbersReadBackExactly) {
  const auto c = pb::ergun(0.413, 6.072e-3);
  const std::string text = pb::openfoam_darcy_forchheimer_entry(c, "porosity1", "porosity");
  const auto d = vector_entry(text, "d");
  const auto f = vector_entry(text, "f");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(d[i], c.d) << "component " << i;  // isotropic, exact to the bit
    EXPECT_EQ(f[i], c.f) << "component " << i;
  }
  EXPECT_EQ(d[0], c.A);
  EXPECT_EQ(f[0], 2.0 * c.B);
  // %.17g: the Ergun d (1.99000322765204e7) prints with all 17 significant digits.
  char expected_d[40];
  std::snprintf(expected_d, sizeof expected_d, "d   (%.17g ", c.d);
  EXPECT_NE(text.find(expected_d), std::string::npos) << text;
  EXPECT_NE(text.find("d   (19900032.2765204"), std::string::npos) << text;

  // A value that needs all 17 digits, and a tiny and a huge one.
  for (double x : {0.1, 1.0 / 3.0, 4.9406564584124654e-324, 1.7976931348623157e308}) {
    pb::ClosureCoefficients k{};
    k.d = x;
    k.f = x;
    const std::string t = pb::openfoam_darcy_forchheimer_entry(k, "z", "z");
    EXPECT_EQ(vector_entry(t, "d")[1], x);
    EXPECT_EQ(vector_entry(t, "f")[2], x);
  }
}

TEST(OpenFoamEntry, DarcyOnlyLawWritesZeroForchheimerAndNeverMinusZero) {
  const auto kc = pb::kozeny_carman_classic(0.4, 1500.0);
  const std::string text = pb::openfoam_darcy_forchheimer_entry(kc, "bed", "bed");
  EXPECT_NE(text.find("f   (0 0 0);"), std::string::npos) << text;
  pb::ClosureCoefficients c = kc;
  c.f = -0.0;
  const std::string t = pb::openfoam_darcy_forchheimer_entry(c, "bed", "bed");
  EXPECT_NE(t.find("f   (0 0 0);"), std::string::npos) << t;
  EXPECT_EQ(t.find("-0"), std::string::npos) << t;
}

TEST(OpenFoamEntry, RefusesNegativeAndNonFiniteCoefficients) {
  const auto good = pb::ergun(0.413, 6.072e-3);
  auto with = [&](double d, double f) {
    pb::ClosureCoefficients c = good;
    c.d = d;
    c.f = f;
    return c;
  };
  using K = pb::ErrorKind;
  std::string m = message_of_call(with(-1000.0, good.f), "z", "z", K::OutOfRange);
  EXPECT_NE(m.find("d = -1000 is out of range; it must be >= 0"), std::string::npos) << m;
  m = message_of_call(with(good.d, -1.0), "z", "z", K::OutOfRange);
  EXPECT_NE(m.find("f = -1 is out of range"), std::string::npos) << m;
  m = message_of_call(with(-1e-300, good.f), "z", "z", K::OutOfRange);
  EXPECT_NE(m.find("d = "), std::string::npos) << m;
  m = message_of_call(with(NAN, good.f), "z", "z", K::InvalidArgument);
  EXPECT_NE(m.find("d = NaN is not a finite number"), std::string::npos) << m;
  m = message_of_call(with(good.d, NAN), "z", "z", K::InvalidArgument);
  EXPECT_NE(m.find("f = NaN"), std::string::npos) << m;
  m = message_of_call(with(INFINITY, good.f), "z", "z", K::InvalidArgument);
  EXPECT_NE(m.find("d = Inf"), std::string::npos) << m;
  m = message_of_call(with(good.d, -INFINITY), "z", "z", K::InvalidArgument);
  EXPECT_NE(m.find("f = -Inf"), std::string::npos) << m;
}

TEST(OpenFoamEntry, RefusesNamesThatAreNotPlainOpenFoamWords) {
  const auto c = pb::ergun(0.413, 6.072e-3);
  const char* bad[] = {"",      "my zone", "tab\tzone", "new\nline", "a;b",  "a{b",  "a}b",
                       "\"q\"", "'q'",     "a/b",       "(x)",       "a[0]", "$var", "#include",
                       "back\\slash", "1zone", "-zone", "+zone", ".zone", "caf\xc3\xa9"};
  for (const char* name : bad) {
    std::string m = message_of_call(c, name, "ok", pb::ErrorKind::InvalidArgument);
    EXPECT_EQ(m.rfind("zone_name = \"", 0), 0u) << m;
    EXPECT_NE(m.find("is not a valid OpenFOAM name"), std::string::npos) << m;
    m = message_of_call(c, "ok", name, pb::ErrorKind::InvalidArgument);
    EXPECT_EQ(m.rfind("cell_zone = \"", 0), 0u) << m;
  }
  // Control bytes are escaped in the message, which stays on one line.
  const std::string m = message_of_call(c, "new\nline", "ok", pb::ErrorKind::InvalidArgument);
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m.find("zone_name = \"new\\x0Aline\""), std::string::npos) << m;
  for (const char* name : {"porosity1", "packed_bed-2", "bed.zone", "Zone:A", "z"})
    EXPECT_NO_THROW(pb::openfoam_darcy_forchheimer_entry(c, name, name)) << name;
}

}  // namespace
