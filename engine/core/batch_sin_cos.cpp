// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/batch_sin_cos.hpp"

#include <cmath>

#if defined(__x86_64__) && defined(__GLIBC__)
#include <immintrin.h>
#define POSTURELAB_HAVE_LIBMVEC 1
// glibc's libmvec, vector function ABI names (x86_64 vector ABI): 'b' = SSE, 2 lanes;
// 'd' = AVX2, 4 lanes. libm.so pulls libmvec in as needed.
extern "C" __m128d _ZGVbN2v_sin(__m128d);
extern "C" __m128d _ZGVbN2v_cos(__m128d);
// The 4-lane ones take AVX registers: declared with the target they need (Clang refuses an
// __m256d argument in a function compiled without AVX).
extern "C" __attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_sin(__m256d);
extern "C" __attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace posturelab {
namespace {

#ifdef POSTURELAB_HAVE_LIBMVEC
/// Lanes 0 … rest−1 of four (rest = 1, 2 or 3), for masked loads and stores.
__attribute__((target("avx2,fma"))) __m256i firstLanes(int rest) {
  return _mm256_set_epi64x(0, rest > 2 ? -1 : 0, rest > 1 ? -1 : 0, -1);
}

/// sin and cos of the four lanes of x into sine[0…3] and cosine[0…3], or only the lanes of
/// `mask`.
__attribute__((target("avx2,fma"))) void storeSinCos(__m256d x, double* sine, double* cosine) {
  _mm256_storeu_pd(sine, _ZGVdN4v_sin(x));
  _mm256_storeu_pd(cosine, _ZGVdN4v_cos(x));
}
__attribute__((target("avx2,fma"))) void storeSinCos(__m256d x, __m256i mask, double* sine, double* cosine) {
  _mm256_maskstore_pd(sine, mask, _ZGVdN4v_sin(x));
  _mm256_maskstore_pd(cosine, mask, _ZGVdN4v_cos(x));
}

__attribute__((target("avx2,fma"))) void sinCosFourLanes(const double* angle, int count, double* sine,
                                                         double* cosine) {
  int i = 0;
  for (; i + 4 <= count; i += 4) storeSinCos(_mm256_loadu_pd(angle + i), sine + i, cosine + i);
  if (i == count) return;
  // The last 1–3 angles: a masked load (the other lanes read as 0, no memory beyond the end is
  // touched) and masked stores. Copying them through a small stack array instead cost a
  // store-to-load forwarding stall per call (four 8-byte stores read back as one 32-byte load).
  const __m256i mask = firstLanes(count - i);
  storeSinCos(_mm256_maskload_pd(angle + i, mask), mask, sine + i, cosine + i);
}

/// The same for the running sum θ_k = θ_{k−1} + step_k from θ_{−1} = start: the sums are formed
/// in registers, in order, and go to the vector functions without a round trip through memory
/// (a scalar store read back at once as a vector load stalls store-to-load forwarding).
__attribute__((target("avx2,fma"))) double runningSinCosFourLanes(const double* step, int count, double start,
                                                                 double* sine, double* cosine) {
  double sum = start;
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    const double t0 = sum + step[i];
    const double t1 = t0 + step[i + 1];
    const double t2 = t1 + step[i + 2];
    const double t3 = t2 + step[i + 3];
    sum = t3;
    storeSinCos(_mm256_set_pd(t3, t2, t1, t0), sine + i, cosine + i);
  }
  if (i == count) return sum;
  const int rest = count - i;
  const double t0 = sum + step[i];
  const double t1 = rest > 1 ? t0 + step[i + 1] : 0.0;
  const double t2 = rest > 2 ? t1 + step[i + 2] : 0.0;
  storeSinCos(_mm256_set_pd(0.0, t2, t1, t0), firstLanes(rest), sine + i, cosine + i);
  return rest == 1 ? t0 : rest == 2 ? t1 : t2;
}

double runningSinCosTwoLanes(const double* step, int count, double start, double* sine, double* cosine) {
  double sum = start;
  int i = 0;
  for (; i + 2 <= count; i += 2) {
    const double t0 = sum + step[i];
    const double t1 = t0 + step[i + 1];
    sum = t1;
    const __m128d x = _mm_set_pd(t1, t0);
    _mm_storeu_pd(sine + i, _ZGVbN2v_sin(x));
    _mm_storeu_pd(cosine + i, _ZGVbN2v_cos(x));
  }
  if (i < count) {
    sum += step[i];
    sine[i] = std::sin(sum);
    cosine[i] = std::cos(sum);
  }
  return sum;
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
using RunningSinCos = double (*)(const double*, int, double, double*, double*);

bool haveFourLanes() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

SinCos pickSinCos() { return haveFourLanes() ? sinCosFourLanes : sinCosTwoLanes; }
RunningSinCos pickRunningSinCos() { return haveFourLanes() ? runningSinCosFourLanes : runningSinCosTwoLanes; }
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

double batchSinCosOfRunningSum(const double* step, int count, double start, double* sine, double* cosine) {
#ifdef POSTURELAB_HAVE_LIBMVEC
  static const RunningSinCos implementation = pickRunningSinCos();
  return implementation(step, count, start, sine, cosine);
#else
  double sum = start;
  for (int i = 0; i < count; ++i) {
    sum += step[i];
    sine[i] = std::sin(sum);
    cosine[i] = std::cos(sum);
  }
  return sum;
#endif
}

}  // namespace posturelab
