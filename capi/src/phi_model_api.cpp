// C entry points for Phi models (lib/phi_model): loading, the built-ins, inspection, evaluation,
// closures for one cell and for many, and the builder the study writes model.json with.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "array_args.h"
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "phi_model/model_closure.h"
#include "phi_model/paper_models.h"
#include "phi_model/phi_model_json.h"
#include "phi_model/quantities.h"
#include "util/check.h"

namespace {
#include "generated_lists.inc"

using pb::capi::guarded;
using pb::capi::require_pointer;
using pb::phi::PhiModel;

constexpr int64_t kMaxCells = 1000000000;
constexpr double kNaN = NAN;

// The core's index of C quantity `index` (the two lists are matched by key), -1 if the core does
// not know the key - which tests/capi catches through pb_phi_quantity_length_power().
int core_quantity(int32_t index) {
  static const std::vector<int> map = [] {
    std::vector<int> m;
    for (const auto& row : kPhiQuantityRows) m.push_back(pb::phi::find_quantity(row.key));
    return m;
  }();
  return map[static_cast<std::size_t>(index)];
}

int require_quantity(int32_t quantity, const char* name = "quantity") {
  if (quantity < 0 || quantity >= PB_PHI_COUNT)
    throw pb::Error(pb::ErrorKind::OutOfRange, std::string(name) + " = " + std::to_string(quantity) +
                                                   " is out of range; it must be 0.." + std::to_string(PB_PHI_COUNT - 1) +
                                                   " (a pb_phi_quantity)");
  const int q = core_quantity(quantity);
  if (q < 0)
    throw pb::capi::StatusError(PB_ERR_INTERNAL, std::string("quantity ") + kPhiQuantityRows[quantity].key +
                                                     " of the C list is unknown to the core (please report it)");
  return q;
}

pb::phi::Text require_field(int32_t field) {
  if (field < PB_PHI_FIELD_NAME || field > PB_PHI_FIELD_ORIGIN)
    throw pb::Error(pb::ErrorKind::OutOfRange,
                    "field = " + std::to_string(field) +
                        " is out of range; it must be PB_PHI_FIELD_NAME (0) .. PB_PHI_FIELD_ORIGIN (9)");
  return static_cast<pb::phi::Text>(field);
}

pb::phi::Law require_law(int32_t law) {
  if (law < PB_LAW_ERGUN || law > PB_LAW_NETWORK_MACDONALD_ROUGH)
    throw pb::Error(pb::ErrorKind::OutOfRange,
                    "law = " + std::to_string(law) +
                        " is out of range; it must be PB_LAW_ERGUN (0) .. PB_LAW_NETWORK_MACDONALD_ROUGH (7)");
  return static_cast<pb::phi::Law>(law);
}

// A Table 2 model number, named as the argument (the core's check calls it "model").
void require_fit_model(int32_t fit_model, bool best_allowed) {
  if ((best_allowed && fit_model == PB_MODEL_BEST) || (fit_model >= PB_MODEL_M1 && fit_model <= PB_MODEL_M6)) return;
  throw pb::Error(pb::ErrorKind::OutOfRange, "fit_model = " + std::to_string(fit_model) + " is out of range; it must be " +
                                                 (best_allowed ? "PB_MODEL_BEST (0) or " : "") + "1..6 (M1..M6 of Table 2)");
}

bool require_flags(int32_t flags) {
  if (flags != 0 && flags != PB_PHI_EXTRAPOLATE)
    throw pb::Error(pb::ErrorKind::OutOfRange, "flags = " + std::to_string(flags) +
                                                   " is out of range; it must be 0 or PB_PHI_EXTRAPOLATE (1)");
  return flags == PB_PHI_EXTRAPOLATE;
}

const PhiModel& model_of(const pb_phi_model* model) {
  pb::capi::require_handle(model, "model");
  return model->model;
}

PhiModel& model_of(pb_phi_model* model) {
  pb::capi::require_handle(model, "model");
  return model->model;
}

pb_phi_model* adopt(PhiModel m) { return pb::capi::adopt(std::make_unique<pb_phi_model_s>(std::move(m))); }

std::string producer() { return std::string("porebed ") + pb_version_string(); }

}  // namespace

extern "C" {

pb_status pb_phi_model_load(const char* path, pb_phi_model** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    require_pointer(path, "path");
    std::vector<std::string> skipped;
    PhiModel m = pb::phi::read_model_file(path, skipped);
    for (const std::string& key : skipped)
      pb::capi::log_message(PB_LOG_WARNING, std::string("pb_phi_model_load: ") + path + ": the quantity \"" +
                                                key.substr(0, 64) + "\" is unknown to porebed " +
                                                pb_version_string() + " and was skipped");
    *out = adopt(std::move(m));
  });
}

pb_status pb_phi_model_builtin(const char* name, pb_phi_model** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    require_pointer(name, "name");
    PhiModel m = pb::phi::builtin_model(name);
    m.text[static_cast<std::size_t>(pb::phi::Text::Producer)] = producer() + " (built in)";
    *out = adopt(std::move(m));
  });
}

int32_t pb_phi_model_builtin_count(void) {
  return static_cast<int32_t>(pb::phi::builtin_model_names().size());
}

const char* pb_phi_model_builtin_name(int32_t index) {
  const auto& names = pb::phi::builtin_model_names();
  return index >= 0 && static_cast<std::size_t>(index) < names.size() ? names[static_cast<std::size_t>(index)].c_str()
                                                                       : nullptr;
}

void pb_phi_model_destroy(pb_phi_model* model) { pb::capi::destroy_handle(model); }

pb_status pb_phi_model_info(const pb_phi_model* model, int32_t* format_version, int32_t* n_quantities,
                            double* x_min, double* x_max) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    double lo = kNaN, hi = kNaN;
    if (!m.common_range(lo, hi)) lo = hi = kNaN;
    if (format_version != nullptr) *format_version = m.format_version;
    if (n_quantities != nullptr) *n_quantities = m.quantity_count();
    if (x_min != nullptr) *x_min = lo;
    if (x_max != nullptr) *x_max = hi;
  });
}

const char* pb_phi_model_text(const pb_phi_model* model, int32_t field) {
  const char* text = nullptr;
  const pb_status s = guarded(__func__, [&] { text = model_of(model).get(require_field(field)).c_str(); });
  return s == PB_OK ? text : nullptr;
}

pb_status pb_phi_model_get_setup(const pb_phi_model* model, int32_t capacity, double* values) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    pb::capi::copy_to_caller(std::vector<double>(m.setup.begin(), m.setup.end()), capacity, values, "values");
  });
}

pb_status pb_phi_model_quantity(const pb_phi_model* model, int32_t quantity, int32_t* present, int32_t* fit_model,
                                int32_t* n_params, double* x_min, double* x_max, int64_t* n_points) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    const auto& f = m.functions[static_cast<std::size_t>(require_quantity(quantity))];
    if (present != nullptr) *present = f ? 1 : 0;
    if (fit_model != nullptr) *fit_model = f ? f->model : 0;
    if (n_params != nullptr) *n_params = f ? pb_model_param_count(f->model) : 0;
    if (x_min != nullptr) *x_min = f ? f->x_min : kNaN;
    if (x_max != nullptr) *x_max = f ? f->x_max : kNaN;
    if (n_points != nullptr) *n_points = f ? f->n_points : 0;
  });
}

pb_status pb_phi_model_params(const pb_phi_model* model, int32_t quantity, int32_t capacity, double* params,
                              int32_t covariance_capacity, double* covariance) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    const int q = require_quantity(quantity);
    const auto& f = m.functions[static_cast<std::size_t>(q)];
    if (!f)
      throw pb::Error(pb::ErrorKind::OutOfRange, std::string("quantity = ") + kPhiQuantityRows[quantity].key +
                                                     ": the model has no function for it");
    const std::vector<double> p = pb::phi::printed_params(*f);
    std::vector<double> c = pb::phi::printed_covariance(*f);
    if (c.empty()) c.assign(p.size() * p.size(), kNaN);
    // Both capacities are checked before either array is written.
    if (params != nullptr) pb::capi::require_capacity("capacity", capacity, static_cast<long long>(p.size()));
    if (covariance != nullptr)
      pb::capi::require_capacity("covariance_capacity", covariance_capacity, static_cast<long long>(c.size()));
    if (params != nullptr) std::copy(p.begin(), p.end(), params);
    if (covariance != nullptr) std::copy(c.begin(), c.end(), covariance);
  });
}

pb_status pb_phi_model_eval(const pb_phi_model* model, double d_mean, double sigma, int32_t flags, int32_t capacity,
                            double* values, double* sd, int32_t* value_flags) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    const bool extrapolate = require_flags(flags);
    pb::phi::require_distribution(d_mean, sigma);
    pb::capi::require_capacity("capacity", capacity, PB_PHI_COUNT);
    require_pointer(values, "values");
    double v[PB_PHI_COUNT], u[PB_PHI_COUNT];
    int32_t fl[PB_PHI_COUNT];
    for (int32_t i = 0; i < PB_PHI_COUNT; ++i) {
      const int q = require_quantity(i);
      const auto& f = m.functions[static_cast<std::size_t>(q)];
      if (!f) {
        v[i] = u[i] = kNaN;
        fl[i] = PB_PHI_VALUE_ABSENT;
        continue;
      }
      const pb::phi::Evaluation e = pb::phi::evaluate(m, q, d_mean, sigma, extrapolate, sd != nullptr);
      v[i] = e.value;
      u[i] = e.sd;
      fl[i] = (e.extrapolated ? PB_PHI_VALUE_EXTRAPOLATED : 0) | (f->covariance.empty() ? PB_PHI_VALUE_NO_UNCERTAINTY : 0);
    }
    std::copy(v, v + PB_PHI_COUNT, values);
    if (sd != nullptr) std::copy(u, u + PB_PHI_COUNT, sd);
    if (value_flags != nullptr) std::copy(fl, fl + PB_PHI_COUNT, value_flags);
  });
}

pb_status pb_phi_model_closure(const pb_phi_model* model, int32_t law, double d_mean, double sigma, int32_t flags,
                               double mu, double rho, double velocity, int32_t capacity, double* values,
                               int32_t* value_flags) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    const pb::phi::Law l = require_law(law);
    const bool extrapolate = require_flags(flags);
    pb::require_positive("mu", mu, "Pa s");
    pb::require_positive("rho", rho, "kg/m^3");
    pb::require_finite("velocity", velocity);
    pb::capi::require_capacity("capacity", capacity, PB_CLOSURE_COUNT);
    require_pointer(values, "values");
    const pb::phi::CellClosure c = pb::phi::model_closure(m, l, d_mean, sigma, extrapolate);
    // Same order as capi/lists/closure_values.txt, and as pb_closure_runtime().
    const double out[PB_CLOSURE_COUNT] = {c.c.A, c.c.B, c.c.K, c.c.d, c.c.f, c.d32, c.s0_carman, c.porosity, c.tau,
                                          pb::pressure_gradient(c.c, mu, rho, velocity),
                                          rho * std::fabs(velocity) * c.d32 / (mu * (1 - c.porosity))};
    std::copy(out, out + PB_CLOSURE_COUNT, values);
    if (value_flags != nullptr) *value_flags = c.extrapolated ? PB_PHI_VALUE_EXTRAPOLATED : 0;
  });
}

pb_status pb_phi_model_closure_cells(const pb_phi_model* model, int32_t law, int64_t n, const double* d_mean,
                                     const double* sigma, int32_t flags, double* d, double* f, double* porosity,
                                     int32_t* cell_flags) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    const pb::phi::Law l = require_law(law);
    const bool extrapolate = require_flags(flags);
    pb::capi::require_length("n", n, 0, kMaxCells);
    if (n == 0) return;
    require_pointer(d_mean, "d_mean");
    require_pointer(sigma, "sigma");
    if (d == nullptr && f == nullptr && porosity == nullptr && cell_flags == nullptr)
      throw pb::capi::StatusError(PB_ERR_NULL_POINTER,
                                  "d, f, porosity and cell_flags are all NULL; give at least one output array");
    pb::phi::closure_cells(m, l, n, d_mean, sigma, extrapolate, d, f, porosity, cell_flags);
  });
}

pb_status pb_phi_model_create(double d_mean, pb_phi_model** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    PhiModel m(d_mean);
    m.text[static_cast<std::size_t>(pb::phi::Text::Producer)] = producer();
    m.text[static_cast<std::size_t>(pb::phi::Text::Origin)] = "created";
    *out = adopt(std::move(m));
  });
}

pb_status pb_phi_model_set_text(pb_phi_model* model, int32_t field, const char* value) {
  return guarded(__func__, [&] {
    PhiModel& m = model_of(model);
    const pb::phi::Text t = require_field(field);
    require_pointer(value, "value");
    pb::phi::set_text(m, t, value);
  });
}

pb_status pb_phi_model_set_setup(pb_phi_model* model, int32_t index, double value) {
  return guarded(__func__, [&] {
    PhiModel& m = model_of(model);
    if (index < 0 || index >= PB_PHI_SETUP_COUNT)
      throw pb::Error(pb::ErrorKind::OutOfRange, "index = " + std::to_string(index) + " is out of range; it must be 0.." +
                                                     std::to_string(PB_PHI_SETUP_COUNT - 1) + " (a pb_phi_setup_value)");
    pb::phi::set_setup(m, static_cast<pb::phi::SetupValue>(index), value);
  });
}

pb_status pb_phi_model_add_fit(pb_phi_model* model, int32_t quantity, const pb_fit* fit, int32_t fit_model,
                               double x_unit) {
  return guarded(__func__, [&] {
    PhiModel& m = model_of(model);
    const int q = require_quantity(quantity);
    pb::capi::require_handle(fit, "fit");
    const pb::fit::FitResult& r = fit->result;
    require_fit_model(fit_model, true);
    int chosen = fit_model;
    if (fit_model == PB_MODEL_BEST) {
      if (r.best == 0)
        throw pb::capi::StatusError(PB_ERR_NOT_CONVERGED, "fit_model = PB_MODEL_BEST, but no model of the fit converged");
      chosen = r.best;
    }
    m.functions[static_cast<std::size_t>(q)] = pb::phi::function_from_fit(
        r, chosen, x_unit, m.d_mean(), pb::phi::quantities()[static_cast<std::size_t>(q)].length_power);
  });
}

pb_status pb_phi_model_add_function(pb_phi_model* model, int32_t quantity, int32_t fit_model, int32_t n_params,
                                    const double* params, const double* covariance, double x_unit, double x_min,
                                    double x_max, int64_t n_points) {
  return guarded(__func__, [&] {
    PhiModel& m = model_of(model);
    const int q = require_quantity(quantity);
    require_fit_model(fit_model, false);  // named before n_params is compared with it
    const int32_t k = pb_model_param_count(fit_model);
    if (n_params != k)
      throw pb::Error(pb::ErrorKind::OutOfRange, "n_params = " + std::to_string(n_params) + " is out of range; M" +
                                                     std::to_string(fit_model) + " has " + std::to_string(k) +
                                                     " parameters");
    const std::vector<double> p = pb::capi::input_array(params, n_params, "params");
    std::vector<double> c;
    const auto k2 = static_cast<std::size_t>(n_params) * static_cast<std::size_t>(n_params);
    if (covariance != nullptr) c.assign(covariance, covariance + k2);
    m.functions[static_cast<std::size_t>(q)] = pb::phi::function_from_printed(
        fit_model, p, c, x_unit, m.d_mean(), pb::phi::quantities()[static_cast<std::size_t>(q)].length_power, x_min,
        x_max, n_points);
  });
}

pb_status pb_phi_model_write(const pb_phi_model* model, const char* path) {
  return guarded(__func__, [&] {
    const PhiModel& m = model_of(model);
    require_pointer(path, "path");
    if (*path == '\0') throw pb::Error(pb::ErrorKind::InvalidArgument, "path is empty");
    pb::phi::write_model_file(m, path);
  });
}

int32_t pb_phi_quantity_count(void) { return PB_PHI_COUNT; }

const char* pb_phi_quantity_key(int32_t index) {
  return index >= 0 && index < PB_PHI_COUNT ? kPhiQuantityRows[index].key : nullptr;
}

const char* pb_phi_quantity_unit(int32_t index) {
  return index >= 0 && index < PB_PHI_COUNT ? kPhiQuantityRows[index].unit : nullptr;
}

pb_status pb_phi_quantity_length_power(int32_t index, int32_t* power) {
  return guarded(__func__, [&] {
    require_pointer(power, "power");
    const int q = require_quantity(index, "index");
    *power = pb::phi::quantities()[static_cast<std::size_t>(q)].length_power;
  });
}

int32_t pb_phi_setup_value_count(void) { return PB_PHI_SETUP_COUNT; }

const char* pb_phi_setup_key(int32_t index) {
  return index >= 0 && index < PB_PHI_SETUP_COUNT ? kPhiSetupRows[index].key : nullptr;
}

const char* pb_phi_setup_unit(int32_t index) {
  return index >= 0 && index < PB_PHI_SETUP_COUNT ? kPhiSetupRows[index].unit : nullptr;
}

}  // extern "C"
