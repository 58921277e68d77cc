// The boundary between the C ABI and the C++ core. Every entry point runs its body through
// pb::capi::guarded(), which turns any exception into a pb_status plus pb_last_error() text, so
// that nothing is thrown across the ABI (docs/method.md#c-api, rule 2).
#pragma once

#include <new>
#include <stdexcept>
#include <string>

#include "porebed/porebed.h"
#include "util/error.h"

namespace pb::capi {

// An error raised by the C layer itself, for codes the core does not know (NULL pointers,
// too-small buffers).
class StatusError : public std::runtime_error {
 public:
  StatusError(pb_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  pb_status status() const noexcept { return status_; }

 private:
  pb_status status_;
};

// Records "<function>: <message>" as the calling thread's last error, sends it to the log
// callback at PB_LOG_ERROR, and returns `status`.
pb_status fail(const char* function, pb_status status, const std::string& message) noexcept;

pb_status status_of(ErrorKind kind) noexcept;

// Sends `message` to the log callback if one is installed and `level` passes its filter.
void log_message(int level, const std::string& message) noexcept;

template <class Body>
pb_status guarded(const char* function, Body&& body) noexcept {
  try {
    body();
    return PB_OK;
  } catch (const StatusError& e) {
    return fail(function, e.status(), e.what());
  } catch (const Error& e) {
    return fail(function, status_of(e.kind()), e.what());
  } catch (const std::bad_alloc&) {
    return fail(function, PB_ERR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::length_error&) {
    return fail(function, PB_ERR_OUT_OF_MEMORY, "request too large for memory");
  } catch (const std::exception& e) {
    return fail(function, PB_ERR_INTERNAL, std::string("unexpected C++ exception: ") + e.what());
  } catch (...) {
    return fail(function, PB_ERR_INTERNAL, "unexpected non-standard exception");
  }
}

// Throws PB_ERR_NULL_POINTER naming the argument when `pointer` is NULL.
inline void require_pointer(const void* pointer, const char* name) {
  if (pointer == nullptr)
    throw StatusError(PB_ERR_NULL_POINTER, std::string(name) + " is NULL; it must point to valid memory");
}

// Throws PB_ERR_BUFFER_TOO_SMALL unless capacity >= needed.
void require_capacity(const char* name, long long capacity, long long needed);

}  // namespace pb::capi
