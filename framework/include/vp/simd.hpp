#pragma once
// A thin layer over the vector extensions of GCC and Clang, so that a kernel's algorithm is
// written once and compiled for each vector width a machine offers: 16 bytes everywhere (SSE2 on
// x86-64, NEON on ARM), 32 with AVX2, 64 with AVX-512. A kernel is a template over the width,
// compiled in one translation unit per instruction set (built with that set's flags, e.g. -mavx2,
// and VP_SIMD_ISA naming it) and chosen at run time; every name here lives in a namespace of that
// set, so the copies built for different sets never meet at link time.
//
//   using V = vp::simd::vec<std::uint16_t, 32>;            // 16 lanes of 16 bits
//   V a = vp::simd::load<V>(p), b = vp::simd::splat<V>(7);
//   V c = vp::simd::select(mask, a, b);                    // b where mask lanes are all ones
#include <cstdint>
#include <type_traits>
#include <utility>

// The instruction set this file is built for, when it does not say: what the flags enable.
#ifndef VP_SIMD_ISA
#if defined(__AVX512BW__)
#define VP_SIMD_ISA avx512
#elif defined(__AVX2__)
#define VP_SIMD_ISA avx2
#else
#define VP_SIMD_ISA base
#endif
#endif
#if defined(__AVX2__) || defined(__AVX512BW__) || defined(__SSE4_1__)
#include <immintrin.h>
#endif

namespace vp::simd {
inline namespace VP_SIMD_ISA {

// `Bytes / sizeof(T)` lanes of T.
template <class T, int Bytes>
struct vec_of {
  typedef T type __attribute__((vector_size(Bytes)));
};
template <class T, int Bytes>
using vec = typename vec_of<T, Bytes>::type;

// The lane type and count of a vector type.
template <class V>
using lane_t = std::remove_cvref_t<decltype(std::declval<V&>()[0])>;
template <class V>
inline constexpr int lanes = static_cast<int>(sizeof(V) / sizeof(lane_t<V>));

template <class V>
[[gnu::always_inline]] inline V load(const void* from) {
  V v;
  __builtin_memcpy(&v, from, sizeof v);
  return v;
}

template <class V>
[[gnu::always_inline]] inline void store(void* to, V v) {
  __builtin_memcpy(to, &v, sizeof v);
}

template <class V, class T>
[[gnu::always_inline]] inline V splat(T value) {
  return V{} + static_cast<lane_t<V>>(value);
}

// 0, 1, 2, ... in the lanes.
template <class V>
[[gnu::always_inline]] inline V iota() {
  V v{};
  for (int i = 0; i < lanes<V>; ++i) v[i] = static_cast<lane_t<V>>(i);
  return v;
}

// The same bytes seen as another vector type of the same size.
template <class To, class From>
[[gnu::always_inline]] inline To bits(From v) {
  static_assert(sizeof(To) == sizeof(From));
  return (To)v;
}

// `b` in the lanes where `mask` is all ones, `a` where it is zero: every lane of `mask` must be
// one or the other, as comparisons make them (a blend instruction where there is one).
template <class V, class M>
[[gnu::always_inline]] inline V select(M mask, V a, V b) {
  static_assert(sizeof(M) == sizeof(V));
#if defined(__AVX2__)
  if constexpr (sizeof(V) == 32) return (V)_mm256_blendv_epi8((__m256i)a, (__m256i)b, (__m256i)mask);
#endif
#if defined(__SSE4_1__)
  if constexpr (sizeof(V) == 16) return (V)_mm_blendv_epi8((__m128i)a, (__m128i)b, (__m128i)mask);
#endif
  return (V)(((M)a & ~mask) | ((M)b & mask));
}

// Whether every lane of a comparison's result is all ones.
template <class M>
[[gnu::always_inline]] inline bool all(M mask) {
#if defined(__AVX512BW__)
  if constexpr (sizeof(M) == 64) return _mm512_movepi8_mask((__m512i)mask) == ~0ULL;
#endif
#if defined(__AVX2__)
  if constexpr (sizeof(M) == 32) return _mm256_movemask_epi8((__m256i)mask) == -1;
#endif
  std::uint64_t words[sizeof(M) / 8];
  __builtin_memcpy(words, &mask, sizeof words);
  std::uint64_t every = ~0ULL;
  for (std::uint64_t w : words) every &= w;
  return every == ~0ULL;
}

// Asks for the cache line holding `at` to be read soon.
[[gnu::always_inline]] inline void prefetch(const void* at) { __builtin_prefetch(at, 0, 3); }

}  // namespace VP_SIMD_ISA
}  // namespace vp::simd
