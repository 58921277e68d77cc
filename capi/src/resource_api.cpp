// The process-wide memory limit (lib/util/memory_limit.h).
#include "guard.h"
#include "util/memory_limit.h"

extern "C" {

pb_status pb_set_memory_limit(int64_t bytes) {
  return pb::capi::guarded(__func__, [&] { pb::set_memory_limit(bytes); });
}

int64_t pb_memory_limit(void) { return pb::memory_limit(); }

}  // extern "C"
