// A Phi model named on the command line (docs/runtime.md): a built-in name (paper-A, paper-B) or
// the path of a model file such as a study's model.json.
#pragma once

#include <string>

#include "capi_call.h"

namespace pb::cli {

// Throws std::runtime_error with the library's message when the file cannot be loaded.
PhiModelPtr open_phi_model(const std::string& name_or_path);

// "paper-A (builtin:paper-A)" or "quick (study/model.json)": what a command prints it used.
std::string phi_model_label(const pb_phi_model* model);

}  // namespace pb::cli
