/* Compiled into every old-header client: fails the build if the compiler picked up the current
   header instead of the previous release's (the include order is the whole point of the test). */
#include "porebed/porebed.h"

#if PB_VERSION_MAJOR != 0 || PB_VERSION_MINOR != 1
#error "the ABI clients must be compiled against tests/abi/porebed-0.1.0, not the current header"
#endif
#ifdef PB_PORE_SUMMARY_COUNT
#if PB_PORE_SUMMARY_COUNT != 30
#error "unexpected old header"
#endif
#endif

int pb_abi_client_header_minor(void) { return PB_VERSION_MINOR; }
