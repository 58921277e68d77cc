// Progress of long runs on stderr, as a pb_progress_fn: a self-overwriting line on a terminal,
// a plain line per 10 % otherwise (logs stay short). `user` points to an int holding the last
// percentage shown; start it at -1.
#pragma once

#include <cstdint>

namespace pb::cli {

int32_t show_progress(void* user, double fraction, const char* stage);

// Ends the self-overwriting line, if there was one.
void end_progress();

}  // namespace pb::cli
