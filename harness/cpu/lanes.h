#pragma once
// One double per fragment of a 2x2 quad (lane k = fragment k, rasterizer.h's
// order), as a GCC vector: the interpolation and the fragment twins run on
// the four fragments at once, in lockstep, as a GPU runs a quad (15.2.3).
// Every lane computes exactly what the same scalar expression computes
// (IEEE 754 operations one by one, built with -ffp-contract=off so nothing is
// fused), so the picture does not depend on the vector width the compiler
// targets: AVX2 where the build machine has it, else two SSE2 halves.
#include <cmath>
#include <cstdint>

#ifdef __AVX__
#include <immintrin.h>
#endif

namespace sheen::cpu {

inline constexpr int kLanes = 4;

using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using LaneMask = std::int64_t __attribute__((vector_size(kLanes * sizeof(std::int64_t))));  // a < b: -1 or 0
using LaneInts = std::int32_t __attribute__((vector_size(kLanes * sizeof(std::int32_t))));

// All four lanes v (a uniform value).
inline Lanes broadcast(double v) { return Lanes{v, v, v, v}; }

// Per lane: m ? a : b.
inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }

// f applied lane by lane (a library function with no vector form here).
template <class F>
Lanes each_lane(const Lanes& x, F&& f) {
  return Lanes{f(x[0]), f(x[1]), f(x[2]), f(x[3])};
}

#ifdef __AVX__
// Correctly rounded (IEEE 754) in any width, so these equal std::sqrt and
// std::floor lane by lane.
inline Lanes sqrt(const Lanes& x) { return _mm256_sqrt_pd(x); }
inline Lanes floor(const Lanes& x) { return _mm256_floor_pd(x); }
#else
inline Lanes sqrt(const Lanes& x) { return each_lane(x, [](double v) { return std::sqrt(v); }); }
inline Lanes floor(const Lanes& x) { return each_lane(x, [](double v) { return std::floor(v); }); }
#endif
// The sign bit cleared, as std::abs.
inline Lanes abs(const Lanes& x) { return (Lanes)((LaneMask)x & INT64_MAX); }
// Bit k of `bits` as lane k's mask.
inline LaneMask lane_mask(unsigned bits) {
  return LaneMask{-std::int64_t(bits & 1), -std::int64_t((bits >> 1) & 1), -std::int64_t((bits >> 2) & 1),
                  -std::int64_t((bits >> 3) & 1)};
}
// Lane k's mask as bit k.
inline unsigned lane_bits(LaneMask m) {
#ifdef __AVX__
  return static_cast<unsigned>(_mm256_movemask_pd((__m256d)m));
#else
  return (m[0] ? 1u : 0u) | (m[1] ? 2u : 0u) | (m[2] ? 4u : 0u) | (m[3] ? 8u : 0u);
#endif
}
inline bool any(LaneMask m) { return lane_bits(m) != 0; }

}  // namespace sheen::cpu
