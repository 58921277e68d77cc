// The study's fits (docs/study.md): every quantity of every set against sigma [mm], from the
// records of its packed beds - what fits.json, sensitivity.csv, closures.csv and the Phi model
// files (model.json) are made of.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "capi_call.h"
#include "study_config.h"

namespace pb::cli {

struct SetFits {
  std::string set;   // "A", "B", "k<value>"
  double k = 0;
  int packed_beds = 0;
  nlohmann::json json;                                  // the set's entry of fits.json
  std::vector<std::pair<std::string, FitPtr>> fitted;   // quantity -> its six-model fit
  std::vector<std::string> tabulated;                   // the fitted quantities sensitivity.csv lists

  const pb_fit* find(const std::string& quantity) const;  // nullptr when it was not fitted
};

// record[group][key] as a number; NaN when absent or null (non-finite values are written as null).
double record_value(const nlohmann::json& record, const char* group, const std::string& key);

// The records of the study's beds (read_bed_record), in study order.
std::vector<nlohmann::json> read_study_records(const std::vector<BedSpec>& beds, const std::string& out_dir);

// One SetFits per expansion factor of the description, in its order.
std::vector<SetFits> fit_study_sets(const StudyConfig& config, const std::vector<nlohmann::json>& records);

}  // namespace pb::cli
