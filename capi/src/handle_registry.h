// The live-handle registry: every handle porebed hands out is recorded here until it is
// destroyed, so that an entry point given a destroyed (or never created) handle returns
// PB_ERR_INVALID_HANDLE instead of reading freed memory, and destroying it twice is a no-op.
// Only the address is looked up; a dead handle is never dereferenced. (A new handle of the same
// type may later reuse a freed address; it is then live again - the one case no check can see.)
#pragma once

#include <memory>
#include <string>

#include "guard.h"
#include "handles.h"

namespace pb::capi {

// The C type name of each handle, for the registry's bookkeeping and the messages.
template <class Handle>
struct HandleName;
template <> struct HandleName<pb_psd_s> { static constexpr const char* value = "pb_psd"; };
template <> struct HandleName<pb_fit_s> { static constexpr const char* value = "pb_fit"; };
template <> struct HandleName<pb_bed_s> { static constexpr const char* value = "pb_bed"; };
template <> struct HandleName<pb_rem_options_s> { static constexpr const char* value = "pb_rem_options"; };
template <> struct HandleName<pb_ptm_options_s> { static constexpr const char* value = "pb_ptm_options"; };
template <> struct HandleName<pb_ptm_result_s> { static constexpr const char* value = "pb_ptm_result"; };
template <> struct HandleName<pb_pore_options_s> { static constexpr const char* value = "pb_pore_options"; };
template <> struct HandleName<pb_pore_result_s> { static constexpr const char* value = "pb_pore_result"; };
template <> struct HandleName<pb_phi_model_s> { static constexpr const char* value = "pb_phi_model"; };

// Records `address` as a live handle of type `type` (throws std::bad_alloc when the table cannot grow).
void register_live(const void* address, const char* type);
// Forgets `address` if it is a live handle of type `type` and says whether it was.
bool unregister_live(const void* address, const char* type) noexcept;
// Whether `address` is a live handle of type `type`.
bool is_live(const void* address, const char* type) noexcept;

// Hands a new handle to the caller: registered first, so a failure leaks nothing.
template <class Handle>
Handle* adopt(std::unique_ptr<Handle> handle) {
  register_live(handle.get(), HandleName<Handle>::value);
  return handle.release();
}

// pb_*_destroy: deletes a live handle; NULL, a destroyed or a foreign pointer is ignored.
template <class Handle>
void destroy_handle(Handle* handle) noexcept {
  if (handle != nullptr && unregister_live(handle, HandleName<Handle>::value)) delete handle;
}

// Throws PB_ERR_NULL_POINTER for NULL and PB_ERR_INVALID_HANDLE for anything that is not a live
// handle of this type, naming the argument.
template <class Handle>
void require_handle(const Handle* handle, const char* name) {
  require_pointer(handle, name);
  if (!is_live(handle, HandleName<Handle>::value))
    throw StatusError(PB_ERR_INVALID_HANDLE, std::string(name) + " is not a live " + HandleName<Handle>::value +
                                                 " (it was destroyed, or was not created by porebed)");
}

// The same for optional handles, where NULL means "the defaults".
template <class Handle>
void require_handle_or_null(const Handle* handle, const char* name) {
  if (handle != nullptr) require_handle(handle, name);
}

}  // namespace pb::capi
