// The quantities a Phi model can hold (docs/runtime.md): the study's fitted quantities, each with
// the power of length in its dimension. The power is what geometric similarity needs: a bed scaled
// by s keeps its porosity and tortuosity (power 0), its specific surface scales by 1/s (-1), its
// permeability by s^2 (2), so a quantity Q of power p is stored as Q/d_mean^p against
// sigma/d_mean. The order is the C API's (capi/lists/phi_quantities.txt); the C layer maps the two
// by key, and a test checks that every C key is known here.
#pragma once

#include <string_view>
#include <vector>

namespace pb::phi {

struct QuantityInfo {
  const char* key;    // the model file's key, e.g. "S0_carman"
  const char* unit;   // SI unit, e.g. "1/m"
  int length_power;   // Q scales as length^length_power
};

const std::vector<QuantityInfo>& quantities();

// Index of `key` in quantities(), or -1.
int find_quantity(std::string_view key);

// The indices of the quantities the closures read (checked against find_quantity by a test).
inline constexpr int kPorosity = 0;
inline constexpr int kS0Carman = 8;
inline constexpr int kTau = 10;
inline constexpr int kPermeability = 13;

}  // namespace pb::phi
