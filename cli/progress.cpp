#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace pb::cli {

int32_t show_progress(void* user, double fraction, const char* stage) {
  auto* last = static_cast<int*>(user);
  const int percent = static_cast<int>(fraction * 100);
  if (isatty(STDERR_FILENO)) {
    std::fprintf(stderr, "\r  %-12s %3d %%", stage, percent);
    std::fflush(stderr);
  } else if (percent / 10 > *last / 10) {
    std::fprintf(stderr, "  %s %d %%\n", stage, percent);
  }
  *last = percent;
  return 0;
}

void end_progress() {
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
}

}  // namespace pb::cli
