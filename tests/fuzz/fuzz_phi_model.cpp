// Fuzz target: the Phi model reader pb_phi_model_load() (lib/phi_model/phi_model_json.cpp). The
// input bytes are the file. A file that is refused must be refused with PB_ERR_PARSE (or
// PB_ERR_UNSUPPORTED for a newer format_version) naming the file, *out untouched. A model that
// loads must answer every getter, evaluate and give closures (or refuse them with a proper
// status), and write + load must give it back evaluating to the same bits.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_common.h"

using pb_fuzz::finding;

namespace {

// The input and output files of this process (pb_fuzz::TempFiles removes them at exit).
struct TempFiles {
  pb_fuzz::TempFiles files{"phi"};
  std::string in = files.path("in.json");
  std::string out = files.path("out.json");
};

const TempFiles& temp_files() {
  static const TempFiles files;
  return files;
}

// The values of every quantity at a few sigma inside and outside the model's range: a status of
// the header's list (PB_CALL checks the message), finite values where it succeeds.
std::vector<double> evaluate(const pb_phi_model* m) {
  double x_min = 0, x_max = 0;
  int32_t version = 0, count = 0;
  if (PB_CALL(pb_phi_model_info, m, &version, &count, &x_min, &x_max) != PB_OK) finding("pb_phi_model_info failed");
  if (count < 1 || version != 1) finding("a loaded model has %d quantities, format_version %d", count, version);
  std::vector<double> all;
  const double d_mean = 2e-3;
  const double xs[] = {x_min, 0.5 * (x_min + x_max), x_max, 0.0, 2 * x_max + 0.1};
  for (double x : xs) {
    if (!std::isfinite(x) || x < 0) continue;
    for (int32_t flags : {int32_t{0}, int32_t{PB_PHI_EXTRAPOLATE}}) {
      double values[PB_PHI_COUNT], sd[PB_PHI_COUNT];
      int32_t value_flags[PB_PHI_COUNT];
      const pb_status s = PB_CALL(pb_phi_model_eval, m, d_mean, x * d_mean, flags, PB_PHI_COUNT, values, sd, value_flags);
      if (s == PB_OK) {
        for (int32_t q = 0; q < PB_PHI_COUNT; ++q) {
          const bool absent = (value_flags[q] & PB_PHI_VALUE_ABSENT) != 0;
          if (!absent && !std::isfinite(values[q]))
            finding("pb_phi_model_eval gave %s = %.17g", pb_phi_quantity_key(q), values[q]);
          all.push_back(values[q]);
        }
      } else if (s != PB_ERR_OUT_OF_RANGE && s != PB_ERR_NUMERICAL) {
        finding("pb_phi_model_eval: unexpected %s: %s", pb_status_name(s), pb_last_error());
      }
      for (int32_t law = PB_LAW_ERGUN; law <= PB_LAW_NETWORK_MACDONALD_ROUGH; ++law) {
        double c[PB_CLOSURE_COUNT];
        int32_t flag = 0;
        const pb_status cs =
            PB_CALL(pb_phi_model_closure, m, law, d_mean, x * d_mean, flags, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, c, &flag);
        if (cs == PB_OK) {
          if (!(c[PB_CLOSURE_A] > 0) || !std::isfinite(c[PB_CLOSURE_F]) || !(c[PB_CLOSURE_F] >= 0))
            finding("pb_phi_model_closure gave A = %.17g, f = %.17g", c[PB_CLOSURE_A], c[PB_CLOSURE_F]);
          all.push_back(c[PB_CLOSURE_D]);
        } else if (cs != PB_ERR_OUT_OF_RANGE && cs != PB_ERR_UNSUPPORTED && cs != PB_ERR_NUMERICAL) {
          finding("pb_phi_model_closure: unexpected %s: %s", pb_status_name(cs), pb_last_error());
        }
      }
    }
  }
  // Many cells at once give the single cell's bits.
  const double dm[3] = {d_mean, 1e-3, 5e-3};
  const double sg[3] = {0.5 * (x_min + x_max) * dm[0], 0.5 * (x_min + x_max) * dm[1], x_max * dm[2]};
  double d[3], f[3], phi[3];
  int32_t cell_flags[3];
  if (std::isfinite(sg[0]) && std::isfinite(sg[2]) &&
      PB_CALL(pb_phi_model_closure_cells, m, PB_LAW_ERGUN, 3, dm, sg, 0, d, f, phi, cell_flags) == PB_OK) {
    double c[PB_CLOSURE_COUNT];
    if (PB_CALL(pb_phi_model_closure, m, PB_LAW_ERGUN, dm[1], sg[1], 0, 1e-3, 998, 0.01, PB_CLOSURE_COUNT, c, nullptr) !=
            PB_OK ||
        std::memcmp(&c[PB_CLOSURE_D], &d[1], sizeof(double)) != 0 || std::memcmp(&c[PB_CLOSURE_F], &f[1], sizeof(double)) != 0)
      finding("pb_phi_model_closure_cells and pb_phi_model_closure disagree");
  }
  // The getters.
  for (int32_t field = PB_PHI_FIELD_NAME; field <= PB_PHI_FIELD_ORIGIN; ++field)
    if (pb_phi_model_text(m, field) == nullptr) finding("pb_phi_model_text(%d) gave NULL", field);
  double setup[PB_PHI_SETUP_COUNT];
  if (PB_CALL(pb_phi_model_get_setup, m, PB_PHI_SETUP_COUNT, setup) != PB_OK) finding("pb_phi_model_get_setup failed");
  if (!(setup[PB_PHI_SETUP_D_MEAN] > 0)) finding("setup d_mean = %.17g", setup[PB_PHI_SETUP_D_MEAN]);
  for (int32_t q = 0; q < PB_PHI_COUNT; ++q) {
    int32_t present = 0, model = 0, k = 0;
    if (PB_CALL(pb_phi_model_quantity, m, q, &present, &model, &k, nullptr, nullptr, nullptr) != PB_OK)
      finding("pb_phi_model_quantity failed");
    if (present == 0) continue;
    double p[4], c[16];
    if (PB_CALL(pb_phi_model_params, m, q, 4, p, 16, c) != PB_OK) finding("pb_phi_model_params failed: %s", pb_last_error());
  }
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const TempFiles& files = temp_files();
  std::FILE* file = std::fopen(files.in.c_str(), "wb");
  if (file == nullptr) finding("cannot create the temporary file %s", files.in.c_str());
  if (size > 0 && std::fwrite(data, 1, size, file) != size) finding("cannot write %s", files.in.c_str());
  std::fclose(file);

  static char sentinel;
  pb_phi_model* const kUntouched = reinterpret_cast<pb_phi_model*>(&sentinel);
  pb_phi_model* model = kUntouched;
  const pb_status status = PB_CALL(pb_phi_model_load, files.in.c_str(), &model);
  if (status != PB_OK) {
    if (model != kUntouched) finding("pb_phi_model_load failed (%s) but wrote *out", pb_status_name(status));
    if (status != PB_ERR_PARSE && status != PB_ERR_UNSUPPORTED)
      finding("pb_phi_model_load: a bad file gave %s: %s", pb_status_name(status), pb_last_error());
    const std::string where = "pb_phi_model_load: " + files.in;
    if (std::strncmp(pb_last_error(), where.c_str(), where.size()) != 0)
      finding("the refusal does not name the file: %s", pb_last_error());
    return 0;
  }
  if (model == nullptr || model == kUntouched) finding("pb_phi_model_load returned PB_OK without a model");
  const std::vector<double> before = evaluate(model);

  // Round trip: what was read can be written (unless its printed form overflows a double), and
  // reads back to the same values, bit for bit.
  const pb_status written = PB_CALL(pb_phi_model_write, model, files.out.c_str());
  if (written != PB_OK && written != PB_ERR_NUMERICAL)
    finding("pb_phi_model_write refused a model pb_phi_model_load accepted: %s", pb_last_error());
  if (written == PB_OK) {
    pb_phi_model* again = nullptr;
    if (PB_CALL(pb_phi_model_load, files.out.c_str(), &again) != PB_OK)
      finding("pb_phi_model_load cannot read what pb_phi_model_write wrote: %s", pb_last_error());
    const std::vector<double> after = evaluate(again);
    pb_phi_model_destroy(again);
    if (before.size() != after.size() ||
        (!before.empty() && std::memcmp(before.data(), after.data(), before.size() * sizeof(double)) != 0))
      finding("the model file round trip changed the model's values");
  }
  pb_phi_model_destroy(model);
  return 0;
}
