#pragma once
// Lanes of doubles for the sonar inserter's kernels (fast_math_lanes.inc,
// cone_row_kernels.inc): one interface with a one-lane implementation (plain double, any
// CPU) and, on x86-64 with GCC, a four-lane AVX2 and an eight-lane AVX-512 one, chosen at
// run time (SimdLevel in sonar_inserter.h). Every operation is one IEEE operation per lane (no fused
// multiply-add, no reassociation), so both give bit-identical results and the kernels
// match the seed's literal loops exactly as the scalar code did.
//
// The wide types are compiled under `#pragma GCC target(...)`; code that uses them must be
// compiled under the same pragma (sonar_inserter.cpp includes the kernels once a type).

#include <bit>
#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define NXTMAP_HAVE_X86_LANES 1
#include <immintrin.h>
#else
#define NXTMAP_HAVE_X86_LANES 0
#endif

namespace nxtmap {

struct ScalarLanes {
  static constexpr int kWidth = 1;
  using D = double;         // kWidth doubles
  using U = std::uint64_t;  // kWidth 64-bit words
  using M = bool;           // kWidth lane flags

  static D Splat(double v) { return v; }
  static U SplatU(std::uint64_t v) { return v; }
  static D Iota() { return 0.0; }  // {0, 1, ..., kWidth - 1}
  static D Load(const double* p) { return *p; }
  static void Store(double* p, D v) { *p = v; }
  static D LoadFloats(const float* p) { return static_cast<double>(*p); }
  // p[lane] = float(v) where m, unchanged elsewhere.
  static void StoreFloats(float* p, D v, M m) {
    if (m) *p = static_cast<float>(v);
  }

  static D Add(D a, D b) { return a + b; }
  static D Sub(D a, D b) { return a - b; }
  static D Mul(D a, D b) { return a * b; }
  static D Div(D a, D b) { return a / b; }
  static D Sqrt(D a) { return __builtin_sqrt(a); }
  static D Abs(D a) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(a) & ~kSign); }
  static D Neg(D a) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(a) ^ kSign); }

  static M Lt(D a, D b) { return a < b; }
  static M Le(D a, D b) { return a <= b; }
  static M Gt(D a, D b) { return a > b; }
  static M And(M a, M b) { return a && b; }
  static bool Any(M m) { return m; }
  static bool All(M m) { return m; }
  // m ? a : b, lane by lane.
  static D Select(M m, D a, D b) { return m ? a : b; }

  static U Bits(D a) { return std::bit_cast<std::uint64_t>(a); }
  static D FromBits(U a) { return std::bit_cast<double>(a); }
  template <int kShift>
  static U ShiftRight(U a) { return a >> kShift; }
  static U AndU(U a, U b) { return a & b; }
  static U OrU(U a, U b) { return a | b; }
  static U AddU(U a, U b) { return a + b; }
  // table[index], lane by lane.
  static D Gather(const double* table, U index) { return table[index]; }

 private:
  static constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
};

#if NXTMAP_HAVE_X86_LANES
#pragma GCC push_options
#pragma GCC target("avx2")
struct Avx2Lanes {
  static constexpr int kWidth = 4;
  using D = __m256d;
  using U = __m256i;
  using M = __m256d;  // all-ones or all-zeros lanes

  static D Splat(double v) { return _mm256_set1_pd(v); }
  static U SplatU(std::uint64_t v) { return _mm256_set1_epi64x(static_cast<long long>(v)); }
  static D Iota() { return _mm256_set_pd(3.0, 2.0, 1.0, 0.0); }
  static D Load(const double* p) { return _mm256_loadu_pd(p); }
  static void Store(double* p, D v) { _mm256_storeu_pd(p, v); }
  static D LoadFloats(const float* p) { return _mm256_cvtps_pd(_mm_loadu_ps(p)); }
  static void StoreFloats(float* p, D v, M m) {
    const __m128 old = _mm_loadu_ps(p);
    const __m128 mask = _mm256_cvtpd_ps(m);  // NaN where set (all-ones), 0 elsewhere
    _mm_storeu_ps(p, _mm_blendv_ps(old, _mm256_cvtpd_ps(v), mask));
  }

  static D Add(D a, D b) { return _mm256_add_pd(a, b); }
  static D Sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D Mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D Div(D a, D b) { return _mm256_div_pd(a, b); }
  static D Sqrt(D a) { return _mm256_sqrt_pd(a); }
  static D Abs(D a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
  static D Neg(D a) { return _mm256_xor_pd(_mm256_set1_pd(-0.0), a); }

  static M Lt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static M Le(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static M Gt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static M And(M a, M b) { return _mm256_and_pd(a, b); }
  static bool Any(M m) { return _mm256_movemask_pd(m) != 0; }
  static bool All(M m) { return _mm256_movemask_pd(m) == 0xF; }
  static D Select(M m, D a, D b) { return _mm256_blendv_pd(b, a, m); }

  static U Bits(D a) { return _mm256_castpd_si256(a); }
  static D FromBits(U a) { return _mm256_castsi256_pd(a); }
  template <int kShift>
  static U ShiftRight(U a) { return _mm256_srli_epi64(a, kShift); }
  static U AndU(U a, U b) { return _mm256_and_si256(a, b); }
  static U OrU(U a, U b) { return _mm256_or_si256(a, b); }
  static U AddU(U a, U b) { return _mm256_add_epi64(a, b); }
  static D Gather(const double* table, U index) { return _mm256_i64gather_pd(table, index, 8); }
};
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl")
struct Avx512Lanes {
  static constexpr int kWidth = 8;
  using D = __m512d;
  using U = __m512i;
  using M = __mmask8;

  static D Splat(double v) { return _mm512_set1_pd(v); }
  static U SplatU(std::uint64_t v) { return _mm512_set1_epi64(static_cast<long long>(v)); }
  static D Iota() { return _mm512_set_pd(7.0, 6.0, 5.0, 4.0, 3.0, 2.0, 1.0, 0.0); }
  static D Load(const double* p) { return _mm512_loadu_pd(p); }
  static void Store(double* p, D v) { _mm512_storeu_pd(p, v); }
  static D LoadFloats(const float* p) { return _mm512_maskz_cvtps_pd(kAll, _mm256_loadu_ps(p)); }
  static void StoreFloats(float* p, D v, M m) { _mm256_mask_storeu_ps(p, m, _mm512_maskz_cvtpd_ps(kAll, v)); }

  static D Add(D a, D b) { return _mm512_add_pd(a, b); }
  static D Sub(D a, D b) { return _mm512_sub_pd(a, b); }
  static D Mul(D a, D b) { return _mm512_mul_pd(a, b); }
  static D Div(D a, D b) { return _mm512_div_pd(a, b); }
  static D Sqrt(D a) { return _mm512_maskz_sqrt_pd(kAll, a); }
  static D Abs(D a) { return FromBits(_mm512_and_si512(SplatU(~kSign), Bits(a))); }
  static D Neg(D a) { return FromBits(_mm512_xor_si512(SplatU(kSign), Bits(a))); }

  static M Lt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static M Le(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
  static M Gt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
  static M And(M a, M b) { return static_cast<M>(a & b); }
  static bool Any(M m) { return m != 0; }
  static bool All(M m) { return m == 0xFF; }
  static D Select(M m, D a, D b) { return _mm512_mask_blend_pd(m, b, a); }

  static U Bits(D a) { return _mm512_castpd_si512(a); }
  static D FromBits(U a) { return _mm512_castsi512_pd(a); }
  template <int kShift>
  static U ShiftRight(U a) { return _mm512_maskz_srli_epi64(kAll, a, kShift); }
  static U AndU(U a, U b) { return _mm512_and_si512(a, b); }
  static U OrU(U a, U b) { return _mm512_or_si512(a, b); }
  static U AddU(U a, U b) { return _mm512_add_epi64(a, b); }
  static D Gather(const double* table, U index) {
    return _mm512_mask_i64gather_pd(_mm512_setzero_pd(), kAll, index, table, 8);
  }

 private:
  // The masked forms with every lane set: GCC 12's plain forms start from an "undefined"
  // register and trip -Wmaybe-uninitialized (GCC bug 105593).
  static constexpr M kAll = 0xFF;
  static constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
};
#pragma GCC pop_options
#endif

}  // namespace nxtmap
