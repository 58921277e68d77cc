// Direct (analytical) properties of the bed a distribution forms at a target porosity
// (docs/method.md#direct-properties; paper Table 1, Eqs. 7-10, section 3.2).
#pragma once

#include "psd/size_distribution.h"

namespace pb {

struct DirectProperties {
  double n_particles;  // sum of bin counts
  double Vs;           // solid volume, sum n_i pi d_i^3 / 6 [m^3]        (Eq. 9)
  double Vp;           // pore volume phi/(1 - phi) Vs [m^3]              (Eq. 10)
  double V;            // total volume Vs + Vp [m^3]                      (Eq. 7)
  double lc;           // characteristic length (V/2)^(1/3) [m]           (Eq. 8)
  double porosity;     // Vp / V                                          (Table 1, 1)
  double packing;      // 1 - porosity                                    (Table 1, 2)
  double void_ratio;   // Vp / Vs                                         (Table 1, 3)
  double Sp;           // inner surface sum n_i pi d_i^2 [m^2]            (Table 1, 6)
  double S0_kozeny;    // Sp / V [1/m]                                    (Table 1, 7)
  double S0_carman;    // Sp / Vs [1/m]                                   (Table 1, 8)
  double d32;          // Sauter diameter 6 / S0_carman [m]
  double d_mean;       // number-weighted mean diameter [m]
  double d_sd;         // number-weighted standard deviation [m]
};

// `porosity` is the target phi_e, in (0, 1).
DirectProperties direct_properties(const SizeDistribution& psd, double porosity);

}  // namespace pb
