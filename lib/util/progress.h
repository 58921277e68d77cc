// Progress reporting of long runs (REM, PTM, studies): called now and then on the calling thread
// with the fraction done (0..1) and a stage name; returning true cancels the run, which then
// throws pb::Error Cancelled.
#pragma once

#include <functional>

namespace pb {

using Progress = std::function<bool(double fraction, const char* stage)>;

}  // namespace pb
