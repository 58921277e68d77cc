// The Phi model file (docs/runtime.md): JSON, "format": "porebed-phi-model", "format_version" 1.
// Per quantity the printed parameters of Table 2 in the model's variables (x = sigma/d_mean,
// y = Q/d_mean^p) with their covariance - what a reader in any language can evaluate - and the
// fitter's internal form, which this library evaluates so that a model gives its fit's values
// exactly. A hand-written file may leave the internal form out.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "phi_model/phi_model.h"

namespace pb::phi {

// Files above this size are refused before they are read.
inline constexpr std::size_t kMaxModelFileBytes = std::size_t{64} << 20;

// The model as JSON text (ends with a newline). Throws NumericalFailure for printed parameters
// that overflow a double, OutOfRange for a model without functions.
std::string model_to_json(const PhiModel& m);

// A model from JSON text; `origin` names the text in messages (a path). Every problem is a
// pb::Error of kind Parse naming the key (Unsupported for a format_version newer than
// kFormatVersion). Quantity keys this library does not know are skipped and listed in `skipped`.
PhiModel model_from_json(std::string_view text, const std::string& origin, std::vector<std::string>& skipped);

// The same from a file (Io when it cannot be read; ResourceLimit above kMaxModelFileBytes); the
// model's origin is `path`.
PhiModel read_model_file(const std::string& path, std::vector<std::string>& skipped);

// Writes model_to_json() atomically (util/atomic_file.h).
void write_model_file(const PhiModel& m, const std::string& path);

}  // namespace pb::phi
