#pragma once
// exp of four doubles at once (GCC/Clang vector extensions), for the Gaussian sums of large
// teams (gaussian_sums.hpp): glibc's exp is a scalar call, and it was a third of an FP-AW step at
// 50 agents. Every lane is computed by the same IEEE operations, with no FMA (none is enabled by
// this project's flags: a build with -mfma or -march=native would contract multiply-adds, here
// as everywhere else), so a result does not depend on the lane, the machine or whether a Double4
// is one AVX2 register or two SSE2 ones. The file also holds the other lane helpers (splat4,
// load4, store4, sum4).
//
// Method (as fdlibm's exp): x = k ln2 + r with k = round(x / ln2) and |r| <= ln2 / 2, ln2 split
// into a 32-bit head (k ln2_hi is exact) and a tail; exp(r) by its Taylor polynomial of degree 13
// (remainder below 4e-18 relative) in Estrin's scheme; 2^k built in the exponent bits. Accuracy:
// within 1 ulp of std::exp on [-708, 709] (tests/costs/gaussian_sums_test.cpp); below -708 it
// returns 0, where exp is below 3.4e-308, and NaN for NaN (so a non-finite position still shows
// in the bases' values). Arguments above 709 are outside its domain (the Gaussians only pass
// -zeta d^2 <= 0).
//
// Every helper taking or returning a Double4 must be inlined: one compiled on its own gets the
// baseline target, whose Double4 calling convention differs from an AVX2 caller's.
#include <cstdint>
#include <cstring>

namespace formbench {

using Double4 = double __attribute__((vector_size(32)));
using Int4 = std::int64_t __attribute__((vector_size(32)));

inline constexpr int kLanes = 4;

[[gnu::always_inline]] inline Double4 splat4(double v) { return Double4{v, v, v, v}; }

/// Four doubles from p (any alignment).
[[gnu::always_inline]] inline Double4 load4(const double* p) {
  Double4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline void store4(double* p, Double4 v) { std::memcpy(p, &v, sizeof v); }

/// The lanes' sum in a fixed order: (v0 + v1) + (v2 + v3).
[[gnu::always_inline]] inline double sum4(Double4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }

[[gnu::always_inline]] inline Double4 exp4(Double4 x) {
  constexpr double kLog2e = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000: 32 bits
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  constexpr std::int64_t kShiftBits = 0x4338000000000000;
  // All ones where exp(x) is a normal double, or x is NaN (which then comes out NaN).
  const Int4 in_range = ~(x < splat4(-708.0));
  const Double4 clamped = (Double4)(((Int4)x & in_range) | ((Int4)splat4(-708.0) & ~in_range));
  const Double4 shifted = clamped * splat4(kLog2e) + splat4(kShift);
  const Double4 k = shifted - splat4(kShift);
  const Double4 r = (clamped - k * splat4(kLn2Hi)) - k * splat4(kLn2Lo);
  // Taylor coefficients 1/n!, n = 2 .. 13, in Estrin's scheme (pairs, then powers r^2, r^4,
  // r^8: a dependency chain of 8 operations instead of Horner's 28); 1 + r is added last, so
  // the tail's rounding is scaled down by |tail| < 0.07.
  const Double4 r2 = r * r;
  const Double4 r4 = r2 * r2;
  const Double4 q1 = splat4(1.0 / 2) + r * splat4(1.0 / 6);
  const Double4 q2 = splat4(1.0 / 24) + r * splat4(1.0 / 120);
  const Double4 q3 = splat4(1.0 / 720) + r * splat4(1.0 / 5040);
  const Double4 q4 = splat4(1.0 / 40320) + r * splat4(1.0 / 362880);
  const Double4 q5 = splat4(1.0 / 3628800) + r * splat4(1.0 / 39916800);
  const Double4 q6 = splat4(1.0 / 479001600) + r * splat4(1.0 / 6227020800);
  const Double4 s1 = q2 + r2 * q3;
  const Double4 s2 = q4 + r2 * q5;
  const Double4 t1 = s2 + r4 * q6;
  const Double4 tail = r2 * q1 + r4 * (s1 + r4 * t1);
  const Double4 p = splat4(1.0) + (r + tail);
  // shifted's low bits hold k (its binade has a unit ulp): 2^k = (k + 1023) << 52.
  const Int4 scale_bits = ((Int4)shifted - kShiftBits + 1023) << 52;
  const Double4 result = p * (Double4)scale_bits;
  return (Double4)((Int4)result & in_range);
}

}  // namespace formbench
