// C entry points for the closures (lib/closure): coefficient laws, the OpenFOAM entry, the
// one-call runtime closure, and the tortuosity-porosity correlations.
#include <cmath>
#include <cstring>
#include <string>

#include "closure/closure_laws.h"
#include "closure/openfoam_entry.h"
#include "closure/tortuosity_correlations.h"
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "props/direct_properties.h"
#include "psd/gaussian.h"
#include "util/check.h"

namespace {
#include "generated_lists.inc"

using pb::capi::guarded;
using pb::capi::require_pointer;

// Tortuosity of the paper's Eq. 20 (test set A): tau = 1.208 + 0.006 exp(1.54 sigma), sigma in mm.
double paper_eq20_tortuosity(double sigma_m) { return 1.208 + 0.006 * std::exp(1.54 * sigma_m * 1e3); }

bool law_uses_tau(int32_t law) { return law == PB_LAW_KOZENY_CARMAN_PAPER; }

pb::ClosureCoefficients law_coefficients(int32_t law, double porosity, double d32, double tau) {
  // Checked here so that messages name the C arguments (the core's laws call them d and tortuosity).
  pb::require_open_interval("porosity", porosity, 0.0, 1.0);
  pb::require_positive("d32", d32, "metres");
  if (law_uses_tau(law)) {
    pb::require_finite("tau", tau);
    if (!(tau >= 1))
      throw pb::Error(pb::ErrorKind::OutOfRange, "tau = " + pb::format_number(tau) +
                                                     " is out of range; it must be >= 1");
  }
  switch (law) {
    case PB_LAW_ERGUN: return pb::ergun(porosity, d32);
    case PB_LAW_MACDONALD_SMOOTH: return pb::macdonald(porosity, d32, pb::kMacdonaldSmooth);
    case PB_LAW_MACDONALD_ROUGH: return pb::macdonald(porosity, d32, pb::kMacdonaldRough);
    case PB_LAW_KOZENY_CARMAN: return pb::kozeny_carman_classic(porosity, 6.0 / d32);
    case PB_LAW_KOZENY_CARMAN_PAPER: return pb::kozeny_carman_paper(porosity, 6.0 / d32, tau);
    default:
      throw pb::Error(pb::ErrorKind::OutOfRange,
                      "law = " + std::to_string(law) +
                          " is out of range; it must be PB_LAW_ERGUN (0) .. PB_LAW_KOZENY_CARMAN_PAPER (4)" +
                          (law >= PB_LAW_NETWORK_ERGUN && law <= PB_LAW_NETWORK_MACDONALD_ROUGH
                               ? " (the network-calibrated laws take A = 1/K(sigma) from a Phi model: "
                                 "pb_phi_model_closure)"
                               : ""));
  }
}

void closure_values(const pb::SizeDistribution& psd, double sigma, int32_t law, double porosity,
                    double tau, double mu, double rho, double velocity, int32_t capacity,
                    double* values) {
  pb::capi::require_capacity("capacity", capacity, PB_CLOSURE_COUNT);
  require_pointer(values, "values");
  pb::require_positive("mu", mu, "Pa s");
  pb::require_positive("rho", rho, "kg/m^3");
  pb::require_finite("velocity", velocity);
  if (law_uses_tau(law)) {
    pb::require_finite("tau", tau);
    if (tau == 0) tau = paper_eq20_tortuosity(sigma);
    if (!(tau >= 1))
      throw pb::Error(pb::ErrorKind::OutOfRange, "tau = " + pb::format_number(tau) +
                                                     " is out of range; it must be >= 1, or 0 for the paper's Eq. 20");
  }
  const pb::DirectProperties direct = pb::direct_properties(psd, porosity);
  const pb::ClosureCoefficients c = law_coefficients(law, porosity, direct.d32, tau);
  // Same order as capi/lists/closure_values.txt (checked by tests/capi).
  const double out[PB_CLOSURE_COUNT] = {
      c.A, c.B, c.K, c.d, c.f, direct.d32, direct.S0_carman, porosity, law_uses_tau(law) ? tau : 1.0,
      pb::pressure_gradient(c, mu, rho, velocity),
      rho * std::fabs(velocity) * direct.d32 / (mu * (1 - porosity))};
  std::copy(out, out + PB_CLOSURE_COUNT, values);
}

const pb::TortuosityCorrelation* correlation_at(int32_t index) {
  const auto& all = pb::tortuosity_correlations();
  return index >= 0 && static_cast<std::size_t>(index) < all.size() ? &all[static_cast<std::size_t>(index)]
                                                                     : nullptr;
}

}  // namespace

extern "C" {

pb_status pb_closure_coefficients(int32_t law, double porosity, double d32, double tau, double* A,
                                  double* B) {
  return guarded(__func__, [&] {
    require_pointer(A, "A");
    require_pointer(B, "B");
    const pb::ClosureCoefficients c = law_coefficients(law, porosity, d32, tau);
    *A = c.A;
    *B = c.B;
  });
}

pb_status pb_closure_kozeny_carman(double porosity, double s0_carman, double k0, double tau_factor,
                                   double* A) {
  return guarded(__func__, [&] {
    require_pointer(A, "A");
    *A = pb::kozeny_carman(porosity, s0_carman, k0, tau_factor).A;
  });
}

pb_status pb_closure_pressure_gradient(double A, double B, double mu, double rho, double velocity,
                                       double* pressure_gradient) {
  return guarded(__func__, [&] {
    require_pointer(pressure_gradient, "pressure_gradient");
    pb::require_finite("velocity", velocity);
    *pressure_gradient = pb::pressure_gradient(pb::closure_from_coefficients(A, B), mu, rho, velocity);
  });
}

pb_status pb_closure_openfoam_entry(double A, double B, const char* zone_name, const char* cell_zone,
                                    int64_t capacity, char* buffer, int64_t* length) {
  return guarded(__func__, [&] {
    require_pointer(zone_name, "zone_name");
    require_pointer(cell_zone, "cell_zone");
    require_pointer(length, "length");
    const std::string text =
        pb::openfoam_darcy_forchheimer_entry(pb::closure_from_coefficients(A, B), zone_name, cell_zone);
    const auto needed = static_cast<int64_t>(text.size()) + 1;
    *length = needed;
    if (capacity == 0 && buffer == nullptr) return;  // a size query
    pb::capi::require_capacity("capacity", capacity, needed);
    require_pointer(buffer, "buffer");
    std::memcpy(buffer, text.c_str(), static_cast<std::size_t>(needed));
  });
}

pb_status pb_closure_for_distribution(const pb_psd* psd, int32_t law, double porosity, double tau,
                                      double mu, double rho, double velocity, int32_t capacity,
                                      double* values) {
  return guarded(__func__, [&] {
    pb::capi::require_handle(psd, "psd");
    closure_values(psd->distribution, psd->distribution.moments().sd, law, porosity, tau, mu, rho,
                   velocity, capacity, values);
  });
}

pb_status pb_closure_runtime(int32_t law, double d_mean, double sigma, double porosity, double tau,
                             double mu, double rho, double velocity, int32_t capacity,
                             double* values) {
  return guarded(__func__, [&] {
    pb::require_positive("d_mean", d_mean, "metres");
    pb::require_non_negative("sigma", sigma, "metres");
    if (!(d_mean - 4 * sigma > 0))
      throw pb::Error(pb::ErrorKind::OutOfRange,
                      "sigma = " + pb::format_number(sigma) + " is out of range for d_mean = " +
                          pb::format_number(d_mean) + ": it must be < d_mean/4 so that no diameter is <= 0");
    pb::GaussianSpec spec;
    spec.d_mean = d_mean;
    spec.sigma = sigma;
    spec.n_fractions = 101;
    spec.n_particles = 1000000;  // irrelevant with real-valued counts: only ratios matter
    spec.rounding = pb::CountRounding::Real;
    closure_values(pb::make_gaussian(spec), sigma, law, porosity, tau, mu, rho, velocity, capacity,
                   values);
  });
}

int32_t pb_closure_value_count(void) { return PB_CLOSURE_COUNT; }

const char* pb_closure_value_key(int32_t index) {
  return index >= 0 && index < PB_CLOSURE_COUNT ? kClosureValueRows[index].key : nullptr;
}

const char* pb_closure_value_unit(int32_t index) {
  return index >= 0 && index < PB_CLOSURE_COUNT ? kClosureValueRows[index].unit : nullptr;
}

int32_t pb_tortuosity_correlation_count(void) {
  return static_cast<int32_t>(pb::tortuosity_correlations().size());
}

const char* pb_tortuosity_correlation_text(int32_t index, int32_t field) {
  const pb::TortuosityCorrelation* c = correlation_at(index);
  if (c == nullptr) return nullptr;
  switch (field) {
    case PB_CORRELATION_KEY: return c->key;
    case PB_CORRELATION_NAME: return c->name;
    case PB_CORRELATION_REFERENCE: return c->reference;
    case PB_CORRELATION_FORMULA: return c->formula;
    case PB_CORRELATION_KIND: return pb::to_string(c->kind);
    case PB_CORRELATION_QUANTITY: return pb::to_string(c->published);
    case PB_CORRELATION_PARAMETER_NAME: return c->parameter_name != nullptr ? c->parameter_name : "";
    case PB_CORRELATION_CONFIRMATION: return c->confirmation;
    default: return nullptr;
  }
}

pb_status pb_tortuosity_correlation_range(int32_t index, double* porosity_min, double* porosity_max,
                                          double* parameter, double* parameter_min,
                                          double* parameter_max) {
  return guarded(__func__, [&] {
    const pb::TortuosityCorrelation* c = correlation_at(index);
    if (c == nullptr)
      throw pb::Error(pb::ErrorKind::OutOfRange,
                      "index = " + std::to_string(index) + " is out of range; it must be 0.." +
                          std::to_string(pb_tortuosity_correlation_count() - 1));
    const bool has = c->parameter_name != nullptr;
    if (porosity_min != nullptr) *porosity_min = c->phi_min;
    if (porosity_max != nullptr) *porosity_max = c->phi_max;
    if (parameter != nullptr) *parameter = has ? c->parameter : NAN;
    if (parameter_min != nullptr) *parameter_min = has ? c->parameter_min : NAN;
    if (parameter_max != nullptr) *parameter_max = has ? c->parameter_max : NAN;
  });
}

pb_status pb_tortuosity_correlation_eval(const char* key, double porosity, double* tau) {
  return guarded(__func__, [&] {
    require_pointer(key, "key");
    require_pointer(tau, "tau");
    *tau = pb::evaluate_tortuosity(key, porosity);
  });
}

pb_status pb_tortuosity_correlation_eval_with(const char* key, double porosity, double parameter,
                                              double* tau) {
  return guarded(__func__, [&] {
    require_pointer(key, "key");
    require_pointer(tau, "tau");
    *tau = pb::evaluate_tortuosity(key, porosity, parameter);
  });
}

}  // extern "C"
