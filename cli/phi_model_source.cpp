#include "phi_model_source.h"

namespace pb::cli {

PhiModelPtr open_phi_model(const std::string& name_or_path) {
  pb_phi_model* raw = nullptr;
  for (int32_t i = 0; i < pb_phi_model_builtin_count(); ++i)
    if (name_or_path == pb_phi_model_builtin_name(i)) {
      check(pb_phi_model_builtin(name_or_path.c_str(), &raw));
      return PhiModelPtr(raw);
    }
  check(pb_phi_model_load(name_or_path.c_str(), &raw));
  return PhiModelPtr(raw);
}

std::string phi_model_label(const pb_phi_model* model) {
  const std::string name = pb_phi_model_text(model, PB_PHI_FIELD_NAME);
  return (name.empty() ? std::string("(unnamed)") : name) + " (" + pb_phi_model_text(model, PB_PHI_FIELD_ORIGIN) + ")";
}

}  // namespace pb::cli
