// sincos_batch: the lanes of src/sincos_lanes.hpp over any number of angles.
#include "sincos.hpp"

#include "sincos_lanes.hpp"

namespace moro::detail {

namespace {
// x[0..n) in blocks of L lanes through L-lane buffers (sincos_block writes all L lanes).
template <int L>
MORO_LANES_INLINE void sincos_blocks(const double* x, double* s, double* c, int n) {
  double sb[L], cb[L];
  for (int i = 0; i < n; i += L) {
    const int m = n - i < L ? n - i : L;
    sincos_block<L>(x + i, sb, cb, m);
    for (int k = 0; k < m; ++k) {
      s[i + k] = sb[k];
      c[i + k] = cb[k];
    }
  }
}
}  // namespace

void sincos_batch_sse2(const double* x, double* s, double* c, int n) {
  // Pairs: measured faster than 4 or 8 lanes per call on SSE2 (those spill registers).
  sincos_blocks<2>(x, s, c, n);
}

#if MORO_VEC3_AVX2
// The same operations four lanes at a time in AVX2 registers (no FMA: each lane's result
// is the same IEEE operations, so the same bits as the SSE2 path).
__attribute__((target("avx2"))) void sincos_batch_avx2(const double* x, double* s, double* c,
                                                       int n) {
  sincos_blocks<4>(x, s, c, n);
}
#endif

void sincos_batch(const double* x, double* s, double* c, int n) {
#if MORO_VEC3_AVX2
  if (use_avx2_lanes()) return sincos_batch_avx2(x, s, c, n);
#endif
  sincos_batch_sse2(x, s, c, n);
}

}  // namespace moro::detail
