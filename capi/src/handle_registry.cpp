// The live-handle table (handle_registry.h). One process-wide hash map under a shared mutex:
// lookups from many threads (the study's workers share beds and options) do not serialise.
#include "handle_registry.h"

#include <cstring>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>

namespace pb::capi {
namespace {

struct Registry {
  std::shared_mutex mutex;
  std::unordered_map<const void*, const char*> live;  // address -> HandleName<>::value
};

Registry& registry() {
  // Never destroyed: handles may be released by static destructors of the host program after
  // ours have run.
  static Registry* r = new Registry;
  return *r;
}

// The type names are the string literals of HandleName<>; compare their text, not their
// address, since each translation unit may hold its own copy.
bool same_type(const char* a, const char* b) { return a == b || std::strcmp(a, b) == 0; }

}  // namespace

void register_live(const void* address, const char* type) {
  Registry& r = registry();
  std::unique_lock<std::shared_mutex> lock(r.mutex);
  r.live[address] = type;
}

bool unregister_live(const void* address, const char* type) noexcept {
  try {
    Registry& r = registry();
    std::unique_lock<std::shared_mutex> lock(r.mutex);
    auto it = r.live.find(address);
    if (it == r.live.end() || !same_type(it->second, type)) return false;
    r.live.erase(it);
    return true;
  } catch (...) {
    return false;  // a lock that cannot be taken: leak the handle rather than risk a double free
  }
}

bool is_live(const void* address, const char* type) noexcept {
  try {
    Registry& r = registry();
    std::shared_lock<std::shared_mutex> lock(r.mutex);
    auto it = r.live.find(address);
    return it != r.live.end() && same_type(it->second, type);
  } catch (...) {
    return false;
  }
}

}  // namespace pb::capi
