// The contact law of contact_law.h for several contacts at once, one per lane of a vector
// register: two in SSE2 (every x86-64 processor has it), four in AVX where the processor has it
// (chosen at run time). A contact is a long chain of dependent operations (sqrt, divisions, ...);
// chains side by side in one register cut the instructions per contact. Every operation is the
// scalar law's own, in the same order, on IEEE doubles (no fused multiply-add), so each lane's
// result is the scalar law's bit for bit - tested against it (tests/unit/test_rem_contact_law.cpp).
// Without SSE2 (other processors) there are no lane functions; the engine uses the scalar law.
//
// One body (contact_law_lanes_body.inc) is compiled once per lane type, because a function for the
// AVX target cannot be a template instantiated from code compiled for the base target.
#pragma once

#include "rem/contact_law.h"

#if defined(__SSE2__)
#include <immintrin.h>

#define PB_REM_HAVE_LANES 1
#define PB_REM_AVX_INLINE inline __attribute__((always_inline, target("avx")))

namespace pb::rem::lanes {

struct D2 {
  __m128d v;
};
PB_REM_INLINE D2 splat(D2, double x) { return {_mm_set1_pd(x)}; }
PB_REM_INLINE D2 gather(D2, const Sphere* const* s, double Sphere::*f) { return {_mm_set_pd(s[1]->*f, s[0]->*f)}; }
PB_REM_INLINE D2 gather(D2, Spring* const* s, double Spring::*f) { return {_mm_set_pd(s[1]->*f, s[0]->*f)}; }
PB_REM_INLINE void scatter(D2 a, double* out) { _mm_storeu_pd(out, a.v); }
PB_REM_INLINE D2 operator+(D2 a, D2 b) { return {_mm_add_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator-(D2 a, D2 b) { return {_mm_sub_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator*(D2 a, D2 b) { return {_mm_mul_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator/(D2 a, D2 b) { return {_mm_div_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator-(D2 a) { return {_mm_xor_pd(a.v, _mm_set1_pd(-0.0))}; }  // exact, as -x
PB_REM_INLINE D2 sqrt(D2 a) { return {_mm_sqrt_pd(a.v)}; }
// std::max(0.0, x): x where 0 < x, else 0 (also for NaN and -0), as maxpd(x, 0) gives.
PB_REM_INLINE D2 max_zero(D2 x) { return {_mm_max_pd(x.v, _mm_setzero_pd())}; }
PB_REM_INLINE D2 greater(D2 a, D2 b) { return {_mm_cmpgt_pd(a.v, b.v)}; }  // all-ones where a > b
PB_REM_INLINE D2 both(D2 m, D2 n) { return {_mm_and_pd(m.v, n.v)}; }
PB_REM_INLINE D2 select(D2 mask, D2 a, D2 b) {
  return {_mm_or_pd(_mm_and_pd(mask.v, a.v), _mm_andnot_pd(mask.v, b.v))};
}

struct D4 {
  __m256d v;
};
PB_REM_AVX_INLINE D4 splat(D4, double x) { return {_mm256_set1_pd(x)}; }
PB_REM_AVX_INLINE D4 gather(D4, const Sphere* const* s, double Sphere::*f) {
  return {_mm256_set_pd(s[3]->*f, s[2]->*f, s[1]->*f, s[0]->*f)};
}
PB_REM_AVX_INLINE D4 gather(D4, Spring* const* s, double Spring::*f) {
  return {_mm256_set_pd(s[3]->*f, s[2]->*f, s[1]->*f, s[0]->*f)};
}
PB_REM_AVX_INLINE void scatter(D4 a, double* out) { _mm256_storeu_pd(out, a.v); }
PB_REM_AVX_INLINE D4 operator+(D4 a, D4 b) { return {_mm256_add_pd(a.v, b.v)}; }
PB_REM_AVX_INLINE D4 operator-(D4 a, D4 b) { return {_mm256_sub_pd(a.v, b.v)}; }
PB_REM_AVX_INLINE D4 operator*(D4 a, D4 b) { return {_mm256_mul_pd(a.v, b.v)}; }
PB_REM_AVX_INLINE D4 operator/(D4 a, D4 b) { return {_mm256_div_pd(a.v, b.v)}; }
PB_REM_AVX_INLINE D4 operator-(D4 a) { return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
PB_REM_AVX_INLINE D4 sqrt(D4 a) { return {_mm256_sqrt_pd(a.v)}; }
PB_REM_AVX_INLINE D4 max_zero(D4 x) { return {_mm256_max_pd(x.v, _mm256_setzero_pd())}; }
PB_REM_AVX_INLINE D4 greater(D4 a, D4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
PB_REM_AVX_INLINE D4 both(D4 m, D4 n) { return {_mm256_and_pd(m.v, n.v)}; }
PB_REM_AVX_INLINE D4 select(D4 mask, D4 a, D4 b) {
  return {_mm256_or_pd(_mm256_and_pd(mask.v, a.v), _mm256_andnot_pd(mask.v, b.v))};
}

}  // namespace pb::rem::lanes

namespace pb::rem {

// contact_lanes2 / contact_lanes4(A, B, spring, law, size, out): W different touching contacts
// (the caller has checked that the centres are closer than the sum of the radii, and not equal),
// each as contact_force() would give it; A, B, spring and out are arrays of W.
#define PB_LANES_TYPE lanes::D2
#define PB_LANES_WIDTH 2
#define PB_LANES_FUNCTION contact_lanes2
#define PB_LANES_ATTRIBUTES PB_REM_INLINE
#include "rem/contact_law_lanes_body.inc"

#define PB_LANES_TYPE lanes::D4
#define PB_LANES_WIDTH 4
#define PB_LANES_FUNCTION contact_lanes4
#define PB_LANES_ATTRIBUTES PB_REM_AVX_INLINE
#include "rem/contact_law_lanes_body.inc"

}  // namespace pb::rem

#endif  // __SSE2__
