#pragma once
// One double per fragment of a 2x2 quad (lane k = fragment k, rasterizer.h's
// order), as a GCC vector, for one or two quads (below): the interpolation
// and the fragment twins run on their fragments at once, in lockstep, as a
// GPU runs a quad (15.2.3).
// Every lane computes exactly what the same scalar expression computes
// (IEEE 754 operations one by one, built with -ffp-contract=off so nothing is
// fused), so the picture does not depend on the vector width the compiler
// targets (AVX-512, AVX2 or SSE2, CMake's SHEEN_AVX512 and SHEEN_AVX2) or on
// how many quads share the lanes.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#ifdef __AVX__
#include <immintrin.h>
#endif

namespace sheen::cpu {

// With AVX-512 two quads side by side share the lane vectors (measured 2 to
// 12% faster per frame on this project's Zen 5 VM; with AVX2 the 512-bit
// vectors measured 3 times slower, so there one quad): lane k belongs to
// quad k / 4 (the second at x + 2) and is its fragment k % 4. A lane
// computes the same bits in either layout.
inline constexpr int kQuadLanes = 4;
#if defined(__AVX512F__)
inline constexpr int kQuads = 2;
#else
inline constexpr int kQuads = 1;
#endif
inline constexpr int kLanes = kQuads * kQuadLanes;
inline constexpr unsigned kAllLanes = (1u << kLanes) - 1;
inline constexpr int kBlockPixels = 2 * kQuads;  // a block of kQuads quads: its width
// Lane k's pixel relative to the first quad's fragment 0.
constexpr int lane_dx(int k) { return 2 * (k / kQuadLanes) + (k & 1); }
constexpr int lane_dy(int k) { return (k >> 1) & 1; }
// The lane of the pixel (dx, dy) from the first quad's fragment 0.
constexpr int lane_of(int dx, int dy) { return (dx >> 1) * kQuadLanes + (dx & 1) + 2 * dy; }

using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using LaneMask = std::int64_t __attribute__((vector_size(kLanes * sizeof(std::int64_t))));  // a < b: -1 or 0
using LaneInts = std::int32_t __attribute__((vector_size(kLanes * sizeof(std::int32_t))));

// All lanes v (a uniform value).
inline Lanes broadcast(double v) { return Lanes{} + v; }

// Lane k of the result: fragment f of lane k's quad in v (a broadcast within
// each quad, by a constant shuffle).
template <int F, std::size_t... K>
Lanes quad_lane(const Lanes& v, std::index_sequence<K...>) {
  return __builtin_shufflevector(v, v, ((static_cast<int>(K) & ~(kQuadLanes - 1)) + F)...);
}
template <int F>
Lanes quad_lane(const Lanes& v) {
  return quad_lane<F>(v, std::make_index_sequence<kLanes>{});
}

// Per lane: m ? a : b.
inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }

// f applied lane by lane (a library function with no vector form here).
template <class F>
Lanes each_lane(const Lanes& x, F&& f) {
  Lanes r;
  for (int k = 0; k < kLanes; ++k) r[k] = f(x[k]);
  return r;
}

// Correctly rounded (IEEE 754) in any width, so these equal std::sqrt and
// std::floor lane by lane.
#if defined(__AVX512F__)
// (The masked forms, every lane set: the plain ones start from an undefined
// vector, which GCC 12 warns about.)
inline Lanes sqrt(const Lanes& x) { return _mm512_mask_sqrt_pd(x, 0xFF, x); }
inline Lanes floor(const Lanes& x) {
  return _mm512_mask_roundscale_pd(x, 0xFF, x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
#elif defined(__AVX__)
inline Lanes sqrt(const Lanes& x) { return _mm256_sqrt_pd(x); }
inline Lanes floor(const Lanes& x) { return _mm256_floor_pd(x); }
#else
inline Lanes sqrt(const Lanes& x) { return each_lane(x, [](double v) { return std::sqrt(v); }); }
inline Lanes floor(const Lanes& x) { return each_lane(x, [](double v) { return std::floor(v); }); }
#endif
// Each int exactly as a double (GCC 12 converts 8 lanes in two halves;
// AVX-512's one instruction is the same conversion).
inline Lanes to_lanes(const LaneInts& i) {
#if defined(__AVX512F__)
  return _mm512_maskz_cvtepi32_pd(0xFF, (__m256i)i);  // (the masked form, as sqrt above)
#else
  return __builtin_convertvector(i, Lanes);
#endif
}
// The sign bit cleared, as std::abs.
inline Lanes abs(const Lanes& x) { return (Lanes)((LaneMask)x & INT64_MAX); }
// Bit k of `bits` as lane k's mask.
inline LaneMask lane_mask(unsigned bits) {
  LaneMask bit;  // bit k in lane k
  for (int k = 0; k < kLanes; ++k) bit[k] = std::int64_t{1} << k;
  return ((LaneMask{} + bits) & bit) != 0;
}
// Lane k's mask as bit k.
inline unsigned lane_bits(LaneMask m) {
#if defined(__AVX512F__)
  return static_cast<unsigned>(_mm512_cmpneq_epi64_mask((__m512i)m, _mm512_setzero_si512()));
#elif defined(__AVX__)
  return static_cast<unsigned>(_mm256_movemask_pd((__m256d)m));
#else
  unsigned b = 0;
  for (int k = 0; k < kLanes; ++k) b |= m[k] ? 1u << k : 0u;
  return b;
#endif
}
inline bool any(LaneMask m) { return lane_bits(m) != 0; }
// Quad q's four bits of a lane bit mask (bit k: lane 4 q + k).
inline unsigned quad_bits(unsigned lanes, int q) { return (lanes >> (q * kQuadLanes)) & 0xFu; }

}  // namespace sheen::cpu
