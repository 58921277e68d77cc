#include "study_model.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "capi_call.h"
#include "sha256.h"
#include "study_bed.h"

namespace pb::cli {
namespace {

// The pb_phi_quantity of a study quantity (the study's names are the list's keys), or -1.
int32_t phi_quantity(const std::string& name) {
  for (int32_t q = 0; q < pb_phi_quantity_count(); ++q)
    if (name == pb_phi_quantity_key(q)) return q;
  return -1;
}

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

void write_set_model(const StudyConfig& c, const SetFits& s, const std::string& sha256, const std::string& path) {
  pb_phi_model* raw = nullptr;
  check(pb_phi_model_create(c.d_mean, &raw));
  const PhiModelPtr model(raw);
  std::vector<std::string> not_fitted;
  int added = 0;
  for (const auto& [name, fit] : s.fitted) {
    const int32_t q = phi_quantity(name);
    int32_t best = 0;
    if (q < 0) continue;  // every study quantity is in the list (tests/study checks it)
    if (pb_fit_best(fit.get(), &best) != PB_OK) {
      not_fitted.push_back(name);
      continue;
    }
    // x of the study's fits is sigma in mm.
    check(pb_phi_model_add_fit(model.get(), q, fit.get(), PB_MODEL_BEST, 1e-3));
    ++added;
  }
  if (added == 0) {
    std::fprintf(stderr, "porebed: set %s has no fitted quantity (no packed bed): %s not written\n", s.set.c_str(),
                 path.c_str());
    return;
  }
  std::string description = "porebed study '" + c.name + "', set " + s.set + " (REM k = " + number_text(s.k) +
                            "): the AIC-selected fit of every quantity over " + std::to_string(s.packed_beds) +
                            " packed beds";
  if (!not_fitted.empty()) {
    description += " (no converged model for:";
    for (const std::string& n : not_fitted) description += " " + n;
    description += ")";
  }
  std::string ptm = c.ptm_variant;
  for (const auto& [key, value] : c.ptm) ptm += " " + key + "=" + number_text(value);
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_NAME, c.name.c_str()));
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_DESCRIPTION, description.c_str()));
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_SOURCE, "study.json"));
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_SOURCE_SHA256, sha256.c_str()));
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_SET, s.set.c_str()));
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_CONTAINER, "walls"));
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_PTM_VARIANT, ptm.c_str()));
  // The study runs pb_permeability with its default options: slip lateral walls (docs/pore.md).
  check(pb_phi_model_set_text(model.get(), PB_PHI_FIELD_PORE_WALLS, c.permeability ? "slip" : ""));
  check(pb_phi_model_set_setup(model.get(), PB_PHI_SETUP_POROSITY, c.porosity));
  check(pb_phi_model_set_setup(model.get(), PB_PHI_SETUP_N_PARTICLES, static_cast<double>(c.n_particles)));
  check(pb_phi_model_set_setup(model.get(), PB_PHI_SETUP_N_FRACTIONS, c.n_fractions));
  check(pb_phi_model_set_setup(model.get(), PB_PHI_SETUP_EXPANSION_FACTOR, s.k));
  check(pb_phi_model_set_setup(model.get(), PB_PHI_SETUP_SEEDS, static_cast<double>(c.seeds.size())));
  check(pb_phi_model_set_setup(model.get(), PB_PHI_SETUP_BEDS, s.packed_beds));
  check(pb_phi_model_write(model.get(), path.c_str()));
}

}  // namespace

std::string model_file_name(const std::vector<SetFits>& sets, const SetFits& set) {
  const auto first = std::min_element(sets.begin(), sets.end(), [](const SetFits& a, const SetFits& b) { return a.k < b.k; });
  return &*first == &set ? "model.json" : "model_" + set.set + ".json";
}

void write_study_models(const StudyConfig& c, const std::vector<SetFits>& sets, const std::string& out) {
  const std::string sha256 = sha256_of_file(out + "/study.json");
  for (const SetFits& s : sets) write_set_model(c, s, sha256, out + "/" + model_file_name(sets, s));
}

void write_study_models_only(const StudyConfig& c, const std::vector<BedSpec>& beds, const std::string& out) {
  std::vector<std::string> missing;
  for (const BedSpec& b : beds)
    if (!bed_is_complete(c, out + "/beds/" + b.id)) missing.push_back(b.id);
  if (!missing.empty())
    throw std::runtime_error(std::to_string(missing.size()) + " of " + std::to_string(beds.size()) +
                             " beds of the study in '" + out + "' are not complete (first: " + missing.front() +
                             "); run the study without --model-only to finish them");
  write_study_models(c, fit_study_sets(c, read_study_records(beds, out)), out);
}

}  // namespace pb::cli
