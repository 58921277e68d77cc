#include "phi_model/paper_models.h"

#include <string>

#include "phi_model/quantities.h"
#include "util/error.h"

namespace pb::phi {
namespace {

// The paper's setup (its section 3): d_e = 6.072 mm, phi_e = 0.413, N = 10 000, n_f = 101, three
// seeds per sigma, sigma = 0.0001 .. 1.15 mm (25 values). Its functions take sigma in mm.
constexpr double kPaperDMean = 6.072e-3;
constexpr double kSigmaMinMm = 0.0001, kSigmaMaxMm = 1.15;
constexpr double kMillimetre = 1e-3;

struct Published {
  const char* quantity;
  int model;
  std::vector<double> params;  // as printed; sigma in mm, the quantity in SI units
};

// Set A's indirect functions, Eqs. 11-20 as printed (Eq. 11 is the REM container porosity, Eq. 13
// PathFinder's bounding-box porosity; "p1 + p3 sigma^2" is M2 with p2 = 0). Eq. 20 gives 1.214 at
// sigma = 0 where the text says 1.208; the equation is kept as printed.
const std::vector<Published>& set_a() {
  static const std::vector<Published> list = {
      {"porosity", 2, {0.4124, -0.0005, -0.0013}},       // Eq. 11
      {"lc", 2, {0.0998, 0.00008, 0.0025}},              // Eq. 12
      {"porosity_bbox", 2, {0.4138, -0.0001, -0.0023}},  // Eq. 13
      {"Vs", 2, {0.001166, 0, 0.0001}},                  // Eq. 14
      {"Vp", 2, {0.000824, 0, 0.00006}},                 // Eq. 15
      {"V", 2, {0.00199, 0, 0.00016}},                   // Eq. 16
      {"Sp", 3, {1.1556, -0.0085, 0.064, -0.0342}},      // Eq. 17
      {"S0_kozeny", 4, {586.3, -5.29, 1.97}},            // Eq. 18
      {"S0_carman", 4, {1001, -9.6, 2}},                 // Eq. 19
      {"tau", 4, {1.208, 0.006, 1.54}},                  // Eq. 20
  };
  return list;
}

// The direct functions of Table 3: properties of the distribution itself, the same for both sets.
const std::vector<Published>& table_3() {
  static const std::vector<Published> list = {
      {"direct_Vs", 2, {0.001166, 0, 9.3e-05}},
      {"direct_Vp", 2, {0.00082, 0, 6.55e-05}},
      {"direct_V", 2, {0.001987, 0, 0.00016}},
      {"direct_lc", 2, {0.0998, 8.07e-05, 0.0025}},
      {"direct_Sp", 3, {1.153, -1.76e-09, 0.03, -1.13e-08}},
      {"direct_S0_carman", 4, {1002.89, -12.962, 1.58}},
      {"direct_S0_kozeny", 4, {588.7, -7.61, 1.58}},
  };
  return list;
}

void add(PhiModel& m, const Published& p) {
  const int q = find_quantity(p.quantity);
  m.functions[static_cast<std::size_t>(q)] =
      function_from_printed(p.model, p.params, {}, kMillimetre, kPaperDMean,
                            quantities()[static_cast<std::size_t>(q)].length_power, kSigmaMinMm, kSigmaMaxMm, 0);
}

PhiModel paper_model(const std::string& set, double k) {
  PhiModel m(kPaperDMean);
  const std::string name = "paper-" + set;
  set_text(m, Text::Name, name);
  set_text(m, Text::Source,
           "Sobieski W., Lipinski S. (2019), The influence of particle size distribution on parameters "
           "characterizing the spatial structure of porous beds, Transport in Porous Media");
  set_text(m, Text::Set, set);
  set_text(m, Text::Container, "walls");
  set_text(m, Text::PtmVariant, "PathFinder");  // the paper's own PTM code
  set_setup(m, SetupValue::Porosity, 0.413);
  set_setup(m, SetupValue::NParticles, 10000);
  set_setup(m, SetupValue::NFractions, 101);
  set_setup(m, SetupValue::ExpansionFactor, k);
  set_setup(m, SetupValue::Seeds, 3);
  set_setup(m, SetupValue::Beds, 75);
  for (const Published& p : table_3()) add(m, p);
  if (set == "A") {
    for (const Published& p : set_a()) add(m, p);
    set_text(m, Text::Description, "the paper's published set-A functions (REM k = 1e-4), Eqs. 11-20, and the "
                                   "direct functions of its Table 3");
  } else {
    // The paper: "in case of geometrical tortuosity, obtained approximation function is proper
    // for the B set as well"; it found no function for set B's porosity.
    for (const Published& p : set_a())
      if (std::string(p.quantity) == "tau") add(m, p);
    set_text(m, Text::Description, "what the paper gives for set B (REM k = 1e-3): tau of Eq. 20, which it states "
                                   "holds for set B too, and the direct functions of its Table 3; no porosity");
  }
  m.text[static_cast<std::size_t>(Text::Origin)] = "builtin:" + name;
  return m;
}

}  // namespace

const std::vector<std::string>& builtin_model_names() {
  static const std::vector<std::string> names = {"paper-A", "paper-B"};
  return names;
}

PhiModel builtin_model(const std::string& name) {
  if (name == "paper-A") return paper_model("A", 1e-4);
  if (name == "paper-B") return paper_model("B", 1e-3);
  throw Error(ErrorKind::InvalidArgument, "name = \"" + name.substr(0, 64) +
                                              "\" is not a built-in model; they are paper-A and paper-B");
}

}  // namespace pb::phi
