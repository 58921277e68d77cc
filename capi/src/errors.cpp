// Status names and strings, the thread-local last error, and the log callback.
#include <mutex>
#include <string>

#include "guard.h"

namespace {
#include "generated_lists.inc"

thread_local std::string t_last_error;

struct LogState {
  std::mutex mutex;
  pb_log_fn callback = nullptr;
  void* user = nullptr;
  int min_level = PB_LOG_WARNING;
};

LogState& log_state() {
  static LogState state;  // the one process-wide setting (docs/method.md#c-api, rule 6)
  return state;
}

const StatusRow* find_status(pb_status status) {
  for (const StatusRow& row : kStatusRows)
    if (row.code == status) return &row;
  return nullptr;
}
}  // namespace

namespace pb::capi {

pb_status status_of(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::InvalidArgument: return PB_ERR_INVALID_ARGUMENT;
    case ErrorKind::OutOfRange: return PB_ERR_OUT_OF_RANGE;
    case ErrorKind::NumericalFailure: return PB_ERR_NUMERICAL;
    case ErrorKind::Io: return PB_ERR_IO;
    case ErrorKind::Parse: return PB_ERR_PARSE;
    case ErrorKind::NotConverged: return PB_ERR_NOT_CONVERGED;
    case ErrorKind::Cancelled: return PB_ERR_CANCELLED;
    case ErrorKind::ResourceLimit: return PB_ERR_RESOURCE_LIMIT;
    case ErrorKind::Unsupported: return PB_ERR_UNSUPPORTED;
  }
  return PB_ERR_INTERNAL;
}

void log_message(int level, const std::string& message) noexcept {
  // Copy the setting under the lock and call outside it, so a callback that itself calls
  // porebed (and fails, and logs) cannot deadlock.
  pb_log_fn callback = nullptr;
  void* user = nullptr;
  {
    LogState& state = log_state();
    std::lock_guard<std::mutex> lock(state.mutex);
    if (level < state.min_level) return;
    callback = state.callback;
    user = state.user;
  }
  if (callback != nullptr) callback(user, level, message.c_str());
}

pb_status fail(const char* function, pb_status status, const std::string& message) noexcept {
  try {
    t_last_error = std::string(function) + ": " + message;
    log_message(PB_LOG_ERROR, t_last_error);
  } catch (...) {
    // Out of memory while formatting: keep the status, lose only the text.
  }
  return status;
}

void require_capacity(const char* name, long long capacity, long long needed) {
  if (capacity < needed)
    throw StatusError(PB_ERR_BUFFER_TOO_SMALL,
                      std::string(name) + " = " + std::to_string(capacity) +
                          " is too small; it must be >= " + std::to_string(needed));
}

}  // namespace pb::capi

extern "C" {

const char* pb_status_name(pb_status status) {
  const StatusRow* row = find_status(status);
  return row != nullptr ? row->name : "PB_UNKNOWN_STATUS";
}

const char* pb_status_string(pb_status status) {
  const StatusRow* row = find_status(status);
  return row != nullptr ? row->description : "unknown status code";
}

const char* pb_last_error(void) { return t_last_error.c_str(); }

void pb_clear_error(void) { t_last_error.clear(); }

pb_status pb_set_log_callback(pb_log_fn callback, void* user, int32_t min_level) {
  return pb::capi::guarded(__func__, [&] {
    if (min_level < PB_LOG_DEBUG || min_level > PB_LOG_ERROR)
      throw pb::Error(pb::ErrorKind::OutOfRange,
                      "min_level = " + std::to_string(min_level) +
                          " is out of range; it must be PB_LOG_DEBUG (0) .. PB_LOG_ERROR (3)");
    LogState& state = log_state();
    std::lock_guard<std::mutex> lock(state.mutex);
    state.callback = callback;
    state.user = user;
    state.min_level = min_level;
  });
}

}  // extern "C"
