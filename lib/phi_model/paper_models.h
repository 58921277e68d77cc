// The built-in Phi models (docs/runtime.md): the functions Sobieski & Lipinski (2019) published,
// so that a solver can use the paper without running a study.
#pragma once

#include <string>
#include <vector>

#include "phi_model/phi_model.h"

namespace pb::phi {

// "paper-A", "paper-B".
const std::vector<std::string>& builtin_model_names();

// The model of that name; throws InvalidArgument naming the built-ins for another name (as for
// unknown correlation keys and PTM rule sets).
PhiModel builtin_model(const std::string& name);

}  // namespace pb::phi
