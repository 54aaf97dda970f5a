// Sine and cosine of many angles at once, two per SIMD register, for the forward pass.
#pragma once

namespace moro::detail {

// Below this |x| (rad) sincos_batch uses its vector path (three-part pi/2 reduction exact for
// |n| < 2^20 quadrants); at or beyond it, and for inf/NaN, it calls std::sin and std::cos.
inline constexpr double kSincosVectorBound = 1e6;

// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n (x in rad). Within 0.9 ulp of the exact values
// (measured at most 0.86 ulp; glibc's sin/cos, 0.52 ulp: the two differ in the last bit for
// about 1.7% of angles), tests/unit/test_sincos.cpp; sin x = x and cos x = 1 for |x| < 2^-27
// (subnormals and -0 included), as correctly rounded. Two angles per SSE2 register, four per
// AVX2 register where the CPU has AVX2: the same bits on every x86-64 (no fused multiply-add).
void sincos_batch(const double* x, double* s, double* c, int n);

// The SSE2 path alone, for tests: sincos_batch must give the same bits.
void sincos_batch_sse2(const double* x, double* s, double* c, int n);

}  // namespace moro::detail
