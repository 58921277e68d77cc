#include "phi_model/quantities.h"

namespace pb::phi {

const std::vector<QuantityInfo>& quantities() {
  static const std::vector<QuantityInfo> list = {
      {"porosity", "1", 0},
      {"porosity_bbox", "1", 0},
      {"Vs", "m^3", 3},
      {"Vp", "m^3", 3},
      {"V", "m^3", 3},
      {"lc", "m", 1},
      {"Sp", "m^2", 2},
      {"S0_kozeny", "1/m", -1},
      {"S0_carman", "1/m", -1},
      {"d32", "m", 1},
      {"tau", "1", 0},
      {"tau_core", "1", 0},
      {"tau_shortest", "1", 0},
      {"K", "m^2", 2},
      {"K_interior", "m^2", 2},
      {"K_core", "m^2", 2},
      {"direct_Vs", "m^3", 3},
      {"direct_Vp", "m^3", 3},
      {"direct_V", "m^3", 3},
      {"direct_lc", "m", 1},
      {"direct_Sp", "m^2", 2},
      {"direct_S0_kozeny", "1/m", -1},
      {"direct_S0_carman", "1/m", -1},
      {"K_over_ergun", "1", 0},
      {"K_over_kozeny_carman", "1", 0},
      {"K_over_kozeny_carman_paper", "1", 0},
      {"ergun_constant", "1", 0},
      {"kozeny_constant", "1", 0},
      {"kozeny_paper_constant", "1", 0},
  };
  return list;
}

int find_quantity(std::string_view key) {
  const auto& list = quantities();
  for (std::size_t i = 0; i < list.size(); ++i)
    if (key == list[i].key) return static_cast<int>(i);
  return -1;
}

}  // namespace pb::phi
