// Closures straight from a Phi model (docs/runtime.md): the porosity, specific surface,
// tortuosity and permeability a law needs come from the model's functions of sigma/d_mean, the
// law itself from closure/closure_laws.h. One cell at a time with every closure value, or many
// cells at once with OpenFOAM's d and f only, for a solver that asks per cell.
#pragma once

#include <cstdint>

#include "closure/closure_laws.h"
#include "phi_model/phi_model.h"

namespace pb::phi {

// The laws, numbered as the C API's pb_closure_law.
enum class Law {
  Ergun = 0,
  MacdonaldSmooth = 1,
  MacdonaldRough = 2,
  KozenyCarman = 3,
  KozenyCarmanPaper = 4,
  NetworkErgun = 5,
  NetworkMacdonaldSmooth = 6,
  NetworkMacdonaldRough = 7,
};
inline constexpr int kLawCount = 8;
const char* law_key(Law law);  // "ergun", "network_ergun", ...

// What a law reads from the model, by quantities() index; the laws that need a function the model
// lacks are refused (Unsupported) by require_law().
void require_law(const PhiModel& m, Law law);

struct CellClosure {
  ClosureCoefficients c{};
  double porosity = 0, s0_carman = 0, d32 = 0, tau = 1;
  bool extrapolated = false;
};

// The closure of one distribution; throws OutOfRange when sigma/d_mean is outside a needed range
// (without `extrapolate`) or when the model's values leave the law's domain there.
CellClosure model_closure(const PhiModel& m, Law law, double d_mean, double sigma, bool extrapolate);

// Bit flags of closure_cells (the C API's pb_phi_value_flag values).
inline constexpr int32_t kFlagExtrapolated = 2;
inline constexpr int32_t kFlagInvalid = 8;

// The closure of n cells (d_mean[i], sigma[i]): d = A, f = 2B and the porosity, each output NULL
// when not wanted. Inputs are checked first (bad values, and the range without `extrapolate`),
// naming the first bad cell, before anything is written. A cell whose values leave the law's domain
// (only where extrapolated, unless the model itself is pathological) gets NaN and kFlagInvalid; the
// call then throws NumericalFailure naming the first one, after every cell was written - a status of
// its own, so that a caller can tell it from the refusals that write nothing. Same values, bit for
// bit, as model_closure().
void closure_cells(const PhiModel& m, Law law, std::int64_t n, const double* d_mean, const double* sigma,
                   bool extrapolate, double* d, double* f, double* porosity, std::int32_t* flags);

}  // namespace pb::phi
