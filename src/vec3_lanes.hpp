// 3-vectors in one SIMD register (x, y, z in lanes 0-2, lane 3 unused) for the forward pass and
// the Jacobian fill. Each lane does the IEEE operations of the Eigen Vector3d expression it
// replaces, in the same order, so the bits are the same; the library is compiled without FMA
// contraction (CMakeLists.txt), so that no build fuses a product into a sum in one path and not
// in the other. Callers compile their loops twice, for the x86-64 baseline (a Vec3 is two
// SSE2 registers) and for AVX2 (one ymm register, vpermpd for the cross product), and pick the
// AVX2 copy where the CPU has it: the same bits either way.
#pragma once

#include <atomic>
#include <cstring>

// Vec3 values are passed only between always-inlined functions: no ABI is involved. (The
// pragma holds for the rest of the including file: the warning would come at its call sites.)
#pragma GCC diagnostic ignored "-Wpsabi"

#if defined(__x86_64__) && defined(__GNUC__)
#define MORO_VEC3_AVX2 1
#else
#define MORO_VEC3_AVX2 0
#endif

#define MORO_LANES_INLINE __attribute__((always_inline)) inline

namespace moro::detail {
namespace {  // internal linkage: see sincos_lanes.hpp

typedef double Vec3 __attribute__((vector_size(32)));

// Loads a[0..2], lane 3 = 0. Never reads a[3]: a may be the last 3 doubles of an object.
MORO_LANES_INLINE Vec3 load3(const double* a) {
  typedef double Half __attribute__((vector_size(16)));
  Half lo;
  std::memcpy(&lo, a, sizeof lo);
  const Half hi = {a[2], 0.0};
  return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
}

// Loads a[0..3] (a[3] must exist): a column of a 4 x 4 transform, lane 3 its bottom row.
MORO_LANES_INLINE Vec3 load4(const double* a) {
  Vec3 v;
  std::memcpy(&v, a, sizeof v);
  return v;
}

// Stores lanes 0-2 to a[0..2]: lanes 0-1 as one half, lane 2 alone (a memcpy of 24 bytes would
// go through the stack).
MORO_LANES_INLINE void store3(double* a, const Vec3& v) {
  typedef double Half __attribute__((vector_size(16)));
  const Half lo = __builtin_shufflevector(v, v, 0, 1);
  std::memcpy(a, &lo, sizeof lo);
  a[2] = v[2];
}

// Stores all four lanes to a[0..3]: for a[3] that a later store overwrites (a 4-lane store is one
// instruction, a 3-lane one three).
MORO_LANES_INLINE void store4(double* a, const Vec3& v) {
  std::memcpy(a, &v, sizeof v);
}

// a x b as Eigen's cross(): (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0).
MORO_LANES_INLINE Vec3 cross(const Vec3& a, const Vec3& b) {
  const Vec3 a_yzx = __builtin_shufflevector(a, a, 1, 2, 0, 3);
  const Vec3 a_zxy = __builtin_shufflevector(a, a, 2, 0, 1, 3);
  const Vec3 b_yzx = __builtin_shufflevector(b, b, 1, 2, 0, 3);
  const Vec3 b_zxy = __builtin_shufflevector(b, b, 2, 0, 1, 3);
  return a_yzx * b_zxy - a_zxy * b_yzx;
}

}  // namespace

// 1 where the AVX2 copies run (the CPU has AVX2 and no test turned them off), 0 where they do
// not, -1 before the first question. Inline: the forward pass asks on every call.
extern std::atomic<int> avx2_lanes_state;
bool ask_avx2_lanes();
inline bool use_avx2_lanes() {
  const int state = avx2_lanes_state.load(std::memory_order_relaxed);
  return state < 0 ? ask_avx2_lanes() : state > 0;
}
// Tests run both copies: false turns the AVX2 copies off, true gives the CPU's answer again.
void set_avx2_lanes_for_testing(bool enabled);

}  // namespace moro::detail
