// report.html of a finished study (docs/study.md): the paper's figures and tables redrawn from
// the run's files, next to the published values (Sobieski & Lipinski 2019, section 3).
// Self-contained: inline SVG and CSS, no scripts, no network, opens offline.
#pragma once

#include <string>

namespace pb::cli {

// Reads out_dir's study.json, results.csv, fits.json, sensitivity.csv, closures.csv and the bed
// records beds/<id>/record.json (with the tau.svg of the beds it shows), and writes
// out_dir/report.html atomically (a temporary file next to it, then rename). Throws
// std::runtime_error naming the file when an input is missing or broken; a bed folder without
// record.json counts as not done and is listed in the report.
void write_study_report(const std::string& out_dir);

}  // namespace pb::cli
