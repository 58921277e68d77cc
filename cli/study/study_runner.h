// Runs a study (docs/study.md): the beds not yet done, in parallel (--jobs), across MPI ranks if
// launched by mpirun; progress with an ETA; Ctrl-C stops cleanly and a rerun resumes.
#pragma once

#include <string>

#include "study_config.h"

namespace pb::cli {

struct StudyRunOptions {
  std::string out;     // output folder
  int jobs = 0;        // beds at a time on this process (0: one per core)
  bool quiet = false;  // no progress on stderr
  bool json = false;   // a JSON summary on stdout
  bool model_only = false;  // only (re)write the Phi model files of a finished study (no bed runs)
};

// Returns the process exit status: 0 done, 1 failed, 130 stopped by a signal (resumable).
int run_study(const StudyConfig& config, const StudyRunOptions& options);

}  // namespace pb::cli
