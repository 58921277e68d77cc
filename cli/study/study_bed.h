// One bed of a study (docs/study.md): pack it by REM, measure it, trace its tortuosity, write its
// files - record.json last, so that a bed is done exactly when its record is there and the files
// it lists have the sizes it lists.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "study_config.h"

namespace pb::cli {

// Thrown when the progress callback asked to stop: the bed wrote no record.
struct BedCancelled : std::runtime_error {
  BedCancelled() : std::runtime_error("cancelled") {}
};

// Applies the description's REM and PTM options to scratch handles, so that a bad key or value is
// reported (with the library's message) before any bed runs.
void check_bed_options(const StudyConfig& config);

// True when dir/record.json parses and every file it lists exists with the listed size.
bool bed_is_complete(const std::string& dir);

// The record of a complete bed (bed_is_complete); throws std::runtime_error otherwise.
nlohmann::json read_bed_record(const std::string& dir);

// Runs the bed into `dir` (created if needed) with `threads` threads for REM and PTM.
// `progress(fraction, stage)` returning true cancels (BedCancelled). A bed that REM cannot pack
// (PB_ERR_NOT_CONVERGED) gets a record with that status and no PTM; other failures throw.
void run_study_bed(const StudyConfig& config, const BedSpec& bed, const std::string& dir, int threads,
                   const std::function<bool(double, const char*)>& progress);

}  // namespace pb::cli
