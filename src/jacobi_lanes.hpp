// The two-sided Jacobi sweeps of SingularValueSolver (src/analysis.cpp) on several D x D work
// matrices at once, one per SIMD lane. A rotation is a chain of dependent divisions and square
// roots (about 80 ns here); the same chain on a vector of lanes costs little more, so lanes give
// several matrices for about the time of one (6 x 6: 6.5 us scalar, 2.7 us per matrix on 4 lanes,
// 2.1 us on 8). Every lane does exactly the floating-point operations of the scalar sweep on its
// own matrix: IEEE operations round the same in a lane as in a scalar register, and the library
// is compiled with -ffp-contract=off, so that no FMA is formed in one and not the other (with
// -mfma, GCC fuses vector and scalar code differently). Where the scalar code branches, every
// lane computes both sides and keeps its own (masked lanes may raise FP flags the scalar code
// would not; nothing reads them). So each lane's diagonal is bit for bit the scalar one. A lane
// whose sweep rotated nothing is done: later sweeps leave it unchanged (same matrix, same
// threshold, so again nothing to rotate), so the lanes sweep until all are done.
//
// Private to the library. Included only by files that instantiate it for a Pack: a struct with
// the lane count L, the vector type V and its operations (jacobi_lanes_packs.hpp). Everything
// here and there has internal linkage: the AVX file is compiled with -mavx, and an inline
// function emitted there could otherwise be the one the linker keeps for the whole program.
#pragma once

namespace moro::detail {
namespace {

// w: D x D matrices, column-major, interleaved by lane: entry (r, c) of lane l at
// w[(c * D + r) * L + l]. A lane of zeros is never rotated (a padding lane).
template <class P, int D>
inline void jacobi_lanes(double* w) {
  using V = typename P::V;
  constexpr int L = P::L;
  auto at = [w](int r, int c) { return w + (c * D + r) * L; };
  const V precision = P::set1(2 * 2.220446049250313080847e-16);    // 2 * DBL_EPSILON
  const V consider_as_zero = P::set1(2.2250738585072013831e-308);  // DBL_MIN
  const V one = P::set1(1.0), zero = P::set1(0.0), two = P::set1(2.0);
  V max_diag = zero;
  for (int i = 0; i < D; ++i) max_diag = P::max(max_diag, P::abs(P::load(at(i, i))));
  for (;;) {
    V rotated = P::set1(0.0);  // lanes that rotated in this sweep (all-ones lanes)
    for (int p = 1; p < D; ++p) {
      for (int q = 0; q < p; ++q) {
        const V threshold = P::max(consider_as_zero, P::mul(precision, max_diag));
        const V need = P::or_(P::gt(P::abs(P::load(at(p, q))), threshold),
                              P::gt(P::abs(P::load(at(q, p))), threshold));
        if (!P::any(need)) continue;
        rotated = P::or_(rotated, need);
        // real_2x2_jacobi_svd: the rotation making the 2 x 2 block symmetric.
        V m00 = P::load(at(p, p)), m01 = P::load(at(p, q)), m10 = P::load(at(q, p)),
          m11 = P::load(at(q, q));
        const V t = P::add(m00, m11), d = P::sub(m10, m01);
        const V d_zero = P::lt(P::abs(d), consider_as_zero);
        const V u = P::div(t, d);
        const V tmp = P::sqrt(P::add(one, P::mul(u, u)));
        const V s1 = P::select(d_zero, zero, P::div(one, tmp));
        const V c1 = P::select(d_zero, one, P::div(u, tmp));
        const V keep1 = P::and_(P::eq(c1, one), P::eq(s1, zero));
        {
          const V x0 = m00, y0 = m10, x1 = m01, y1 = m11, ns1 = P::neg(s1);
          m00 = P::select(keep1, x0, P::add(P::mul(c1, x0), P::mul(s1, y0)));
          m10 = P::select(keep1, y0, P::add(P::mul(ns1, x0), P::mul(c1, y0)));
          m01 = P::select(keep1, x1, P::add(P::mul(c1, x1), P::mul(s1, y1)));
          m11 = P::select(keep1, y1, P::add(P::mul(ns1, x1), P::mul(c1, y1)));
        }
        // makeJacobi on the symmetric block.
        const V deno = P::mul(two, P::abs(m01));
        const V deno_zero = P::lt(deno, consider_as_zero);
        const V tau = P::div(P::sub(m00, m11), deno);
        const V wt = P::sqrt(P::add(P::mul(tau, tau), one));
        // tau > 0 ? 1 / (tau + wt) : 1 / (tau - wt); tau - wt is tau + (-wt) exactly.
        const V tt = P::div(one, P::add(tau, P::select(P::gt(tau, zero), wt, P::neg(wt))));
        const V n = P::div(one, P::sqrt(P::add(P::mul(tt, tt), one)));
        // -sign(t) * (m01 / |m01|) * |t| * n: the two signs are exact, so the value is
        // |t| * n with the sign bit (t > 0) xor signbit(m01).
        const V sr_value =
            P::flip_sign(P::mul(P::abs(tt), n), P::xor_(P::gt(tt, zero), P::sign_bits(m01)));
        const V cr = P::select(deno_zero, one, n);
        const V sr = P::select(deno_zero, zero, sr_value);
        const V nsr = P::neg(sr);
        // j_left = rot1 * j_right^T, on rows p and q.
        const V cl = P::sub(P::mul(c1, cr), P::mul(s1, nsr));
        const V sl = P::add(P::mul(c1, nsr), P::mul(s1, cr));
        const V left = P::andnot(P::and_(P::eq(cl, one), P::eq(sl, zero)), need);
        const V nsl = P::neg(sl);
        for (int i = 0; i < D; ++i) {
          const V x = P::load(at(p, i)), y = P::load(at(q, i));
          P::store(at(p, i), P::select(left, P::add(P::mul(cl, x), P::mul(sl, y)), x));
          P::store(at(q, i), P::select(left, P::add(P::mul(nsl, x), P::mul(cl, y)), y));
        }
        // j_right on columns p and q: c = cr, s = -sr.
        const V right = P::andnot(P::and_(P::eq(cr, one), P::eq(nsr, zero)), need);
        for (int i = 0; i < D; ++i) {
          const V x = P::load(at(i, p)), y = P::load(at(i, q));
          P::store(at(i, p), P::select(right, P::add(P::mul(cr, x), P::mul(nsr, y)), x));
          P::store(at(i, q), P::select(right, P::add(P::mul(sr, x), P::mul(cr, y)), y));
        }
        // Lanes that did not rotate are unchanged, and max_diag bounds every |diagonal entry|.
        max_diag = P::max(max_diag, P::max(P::abs(P::load(at(p, p))), P::abs(P::load(at(q, q)))));
      }
    }
    if (!P::any(rotated)) return;
  }
}

// D = 2 .. 6: jacobi_lanes<P, D>; other sizes have nothing to rotate here (D = 1) or are not
// batched.
template <class P>
inline void jacobi_lanes(int D, double* w) {
  switch (D) {
    case 2:
      return jacobi_lanes<P, 2>(w);
    case 3:
      return jacobi_lanes<P, 3>(w);
    case 4:
      return jacobi_lanes<P, 4>(w);
    case 5:
      return jacobi_lanes<P, 5>(w);
    case 6:
      return jacobi_lanes<P, 6>(w);
    default:
      return;
  }
}

}  // namespace
}  // namespace moro::detail
