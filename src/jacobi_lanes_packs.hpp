// The SIMD packs jacobi_lanes runs on: two lanes of SSE2 (the x86-64 baseline), and four or eight
// of AVX (one or two registers; only in jacobi_lanes_avx.cpp, compiled with -mavx). Elsewhere (not
// x86-64) there is none and SingularValueSolver::compute_batch computes one matrix after the
// other. max(a, b) is std::max's (a < b ? b : a, also on NaN and on +0/-0 ties): the operands
// of the max instructions are swapped for it.
#pragma once

#if defined(__x86_64__) && defined(__SSE2__)
#define MORO_JACOBI_LANES_X86 1
#include <immintrin.h>

#include "jacobi_lanes.hpp"

namespace moro::detail {
namespace {  // internal linkage: see jacobi_lanes.hpp

// Masks are all-ones lanes (comparison results).
struct Sse2Pack {
  using V = __m128d;
  static constexpr int L = 2;
  static V set1(double x) { return _mm_set1_pd(x); }
  static V load(const double* p) { return _mm_load_pd(p); }
  static void store(double* p, V x) { _mm_store_pd(p, x); }
  static V add(V a, V b) { return _mm_add_pd(a, b); }
  static V sub(V a, V b) { return _mm_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm_mul_pd(a, b); }
  static V div(V a, V b) { return _mm_div_pd(a, b); }
  static V sqrt(V a) { return _mm_sqrt_pd(a); }
  static V max(V a, V b) { return _mm_max_pd(b, a); }
  static V sign_mask() { return _mm_set1_pd(-0.0); }
  static V abs(V a) { return _mm_andnot_pd(sign_mask(), a); }
  static V neg(V a) { return _mm_xor_pd(a, sign_mask()); }
  static V sign_bits(V a) { return _mm_and_pd(a, sign_mask()); }
  static V flip_sign(V a, V m) { return _mm_xor_pd(a, _mm_and_pd(m, sign_mask())); }
  static V gt(V a, V b) { return _mm_cmpgt_pd(a, b); }
  static V lt(V a, V b) { return _mm_cmplt_pd(a, b); }
  static V eq(V a, V b) { return _mm_cmpeq_pd(a, b); }
  static V and_(V a, V b) { return _mm_and_pd(a, b); }
  static V or_(V a, V b) { return _mm_or_pd(a, b); }
  static V xor_(V a, V b) { return _mm_xor_pd(a, b); }
  static V andnot(V a, V b) { return _mm_andnot_pd(a, b); }  // ~a & b
  static V select(V m, V a, V b) { return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)); }
  static bool any(V m) { return _mm_movemask_pd(m) != 0; }
};

#ifdef __AVX__
struct AvxPack {
  using V = __m256d;
  static constexpr int L = 4;
  static V set1(double x) { return _mm256_set1_pd(x); }
  static V load(const double* p) { return _mm256_load_pd(p); }
  static void store(double* p, V x) { _mm256_store_pd(p, x); }
  static V add(V a, V b) { return _mm256_add_pd(a, b); }
  static V sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V div(V a, V b) { return _mm256_div_pd(a, b); }
  static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V max(V a, V b) { return _mm256_max_pd(b, a); }
  static V sign_mask() { return _mm256_set1_pd(-0.0); }
  static V abs(V a) { return _mm256_andnot_pd(sign_mask(), a); }
  static V neg(V a) { return _mm256_xor_pd(a, sign_mask()); }
  static V sign_bits(V a) { return _mm256_and_pd(a, sign_mask()); }
  static V flip_sign(V a, V m) { return _mm256_xor_pd(a, _mm256_and_pd(m, sign_mask())); }
  static V gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static V lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static V eq(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static V and_(V a, V b) { return _mm256_and_pd(a, b); }
  static V or_(V a, V b) { return _mm256_or_pd(a, b); }
  static V xor_(V a, V b) { return _mm256_xor_pd(a, b); }
  static V andnot(V a, V b) { return _mm256_andnot_pd(a, b); }  // ~a & b
  static V select(V m, V a, V b) { return _mm256_blendv_pd(b, a, m); }
  static bool any(V m) { return _mm256_movemask_pd(m) != 0; }
};

// Two AVX registers per value: eight lanes, two independent chains of divisions and square roots
// in flight (the divider and square-root unit are pipelined; one chain leaves them idle).
struct Avx2xPack {
  struct V {
    __m256d a, b;
  };
  using P = AvxPack;
  static constexpr int L = 8;
  static V set1(double x) { return {P::set1(x), P::set1(x)}; }
  static V load(const double* p) { return {P::load(p), P::load(p + 4)}; }
  static void store(double* p, V x) {
    P::store(p, x.a);
    P::store(p + 4, x.b);
  }
  static V add(V x, V y) { return {P::add(x.a, y.a), P::add(x.b, y.b)}; }
  static V sub(V x, V y) { return {P::sub(x.a, y.a), P::sub(x.b, y.b)}; }
  static V mul(V x, V y) { return {P::mul(x.a, y.a), P::mul(x.b, y.b)}; }
  static V div(V x, V y) { return {P::div(x.a, y.a), P::div(x.b, y.b)}; }
  static V sqrt(V x) { return {P::sqrt(x.a), P::sqrt(x.b)}; }
  static V max(V x, V y) { return {P::max(x.a, y.a), P::max(x.b, y.b)}; }
  static V abs(V x) { return {P::abs(x.a), P::abs(x.b)}; }
  static V neg(V x) { return {P::neg(x.a), P::neg(x.b)}; }
  static V sign_bits(V x) { return {P::sign_bits(x.a), P::sign_bits(x.b)}; }
  static V flip_sign(V x, V m) { return {P::flip_sign(x.a, m.a), P::flip_sign(x.b, m.b)}; }
  static V gt(V x, V y) { return {P::gt(x.a, y.a), P::gt(x.b, y.b)}; }
  static V lt(V x, V y) { return {P::lt(x.a, y.a), P::lt(x.b, y.b)}; }
  static V eq(V x, V y) { return {P::eq(x.a, y.a), P::eq(x.b, y.b)}; }
  static V and_(V x, V y) { return {P::and_(x.a, y.a), P::and_(x.b, y.b)}; }
  static V or_(V x, V y) { return {P::or_(x.a, y.a), P::or_(x.b, y.b)}; }
  static V xor_(V x, V y) { return {P::xor_(x.a, y.a), P::xor_(x.b, y.b)}; }
  static V andnot(V x, V y) { return {P::andnot(x.a, y.a), P::andnot(x.b, y.b)}; }
  static V select(V m, V x, V y) { return {P::select(m.a, x.a, y.a), P::select(m.b, x.b, y.b)}; }
  static bool any(V m) { return P::any(P::or_(m.a, m.b)); }
};
#endif

}  // namespace

// Four lanes (lanes = 4) or eight (lanes = 8); w aligned to 32 bytes. In jacobi_lanes_avx.cpp
// (when the build compiles it for AVX: MORO_AVX_LANES); call only where the CPU has AVX.
void jacobi_lanes_avx(int lanes, int D, double* w);

}  // namespace moro::detail
#endif
