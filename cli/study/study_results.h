// The study's merged results (docs/study.md): results.csv, fits.json, sensitivity.csv and
// closures.csv from the records of its beds, written atomically by rank 0 once all are done.
#pragma once

#include <string>
#include <vector>

#include "study_config.h"

namespace pb::cli {

void write_study_results(const StudyConfig& config, const std::vector<BedSpec>& beds, const std::string& out_dir);

}  // namespace pb::cli
