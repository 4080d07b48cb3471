// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/core/batch_sin_cos.hpp"

#include <cmath>

#if defined(__x86_64__) && defined(__GLIBC__)
#include <immintrin.h>
#define POSTURELAB_HAVE_LIBMVEC 1
// glibc's libmvec, vector function ABI names (x86_64 vector ABI): 'b' = SSE, 2 lanes;
// 'd' = AVX2, 4 lanes. libm.so pulls libmvec in as needed.
extern "C" __m128d _ZGVbN2v_sin(__m128d);
extern "C" __m128d _ZGVbN2v_cos(__m128d);
extern "C" __m256d _ZGVdN4v_sin(__m256d);
extern "C" __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace posturelab {
namespace {

#ifdef POSTURELAB_HAVE_LIBMVEC
__attribute__((target("avx2,fma"))) void sinCosFourLanes(const double* angle, int count, double* sine,
                                                         double* cosine) {
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    const __m256d x = _mm256_loadu_pd(angle + i);
    _mm256_storeu_pd(sine + i, _ZGVdN4v_sin(x));
    _mm256_storeu_pd(cosine + i, _ZGVdN4v_cos(x));
  }
  if (i == count) return;
  // The last 1–3 angles through a zero-padded block.
  alignas(32) double tail[4] = {0.0, 0.0, 0.0, 0.0}, s[4], c[4];
  for (int k = 0; i + k < count; ++k) tail[k] = angle[i + k];
  const __m256d x = _mm256_load_pd(tail);
  _mm256_store_pd(s, _ZGVdN4v_sin(x));
  _mm256_store_pd(c, _ZGVdN4v_cos(x));
  for (int k = 0; i + k < count; ++k) {
    sine[i + k] = s[k];
    cosine[i + k] = c[k];
  }
}

void sinCosTwoLanes(const double* angle, int count, double* sine, double* cosine) {
  int i = 0;
  for (; i + 2 <= count; i += 2) {
    const __m128d x = _mm_loadu_pd(angle + i);
    _mm_storeu_pd(sine + i, _ZGVbN2v_sin(x));
    _mm_storeu_pd(cosine + i, _ZGVbN2v_cos(x));
  }
  if (i < count) {
    sine[i] = std::sin(angle[i]);
    cosine[i] = std::cos(angle[i]);
  }
}

using SinCos = void (*)(const double*, int, double*, double*);

SinCos pickSinCos() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return sinCosFourLanes;
  return sinCosTwoLanes;
}
#endif

}  // namespace

void batchSinCos(const double* angle, int count, double* sine, double* cosine) {
#ifdef POSTURELAB_HAVE_LIBMVEC
  static const SinCos implementation = pickSinCos();
  implementation(angle, count, sine, cosine);
#else
  for (int i = 0; i < count; ++i) {
    sine[i] = std::sin(angle[i]);
    cosine[i] = std::cos(angle[i]);
  }
#endif
}

}  // namespace posturelab
