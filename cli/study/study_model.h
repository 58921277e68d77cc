// The study's Phi model files (docs/runtime.md, docs/study.md): every fitted quantity of a set
// with its AIC-selected model, parameters and covariance, made dimensionless in sigma/d_mean,
// written through the C API's builder (pb_phi_model_*), so that a solver can load the study's
// functions at run time. model.json holds the set of the smallest expansion factor (the paper's
// preferred set A when the study has it); model_<set>.json every other set.
#pragma once

#include <string>
#include <vector>

#include "study_config.h"
#include "study_fits.h"

namespace pb::cli {

// The file name of a set's model: "model.json" for the first set of `sets` by smallest k.
std::string model_file_name(const std::vector<SetFits>& sets, const SetFits& set);

// Writes one model file per set into out_dir (atomically). The source hash is the SHA-256 of
// out_dir/study.json, the resolved description the beds were made from.
void write_study_models(const StudyConfig& config, const std::vector<SetFits>& sets, const std::string& out_dir);

// `porebed study ... --model-only`: the model files of a study whose beds are all complete, from
// their records, without running anything (a folder written before model.json existed).
// Throws std::runtime_error naming the beds that are not complete.
void write_study_models_only(const StudyConfig& config, const std::vector<BedSpec>& beds, const std::string& out_dir);

}  // namespace pb::cli
