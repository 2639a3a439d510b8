#include "sim/sensors/smallest_to_the_right.h"

#include <algorithm>
#include <limits>

#include "estimator/core/vector_clones.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace dve {
namespace {

/// The scan from the right in blocks of four, so that only one min per block is a serial
/// dependency (the scan is otherwise a chain of n dependent mins).
void SmallestToTheRightScalar(const float* x, int n, float* smallest) {
  float running = std::numeric_limits<float>::infinity();
  int c = n - 1;
  for (; c >= 3; c -= 4) {
    const float x3 = x[c], x2 = x[c - 1], x1 = x[c - 2];
    const float m2 = x3, m1 = std::min(m2, x2), m0 = std::min(m1, x1);
    smallest[c] = running;
    smallest[c - 1] = std::min(running, m2);
    smallest[c - 2] = std::min(running, m1);
    smallest[c - 3] = std::min(running, m0);
    running = std::min(running, std::min(m0, x[c - 3]));
  }
  for (; c >= 0; --c) {
    smallest[c] = running;
    running = std::min(running, x[c]);
  }
}

#if defined(__x86_64__)
/// SmallestToTheRightScalar in blocks of eight (the same values: a minimum does not depend on
/// the order it is taken in). Along most of a row x rises from pixel to pixel (one surface,
/// seen further right); where it rises through x[b + 1 .. b + 7], the smallest value right of
/// each pixel c of the block is min(x[c + 1], the smallest beyond the block): one vector min.
/// Other blocks (a nearer surface begins, a pixel without return) take scalar steps.
DVE_AVX2 void SmallestToTheRightAvx2(const float* x, int n, float* smallest) {
  float running = std::numeric_limits<float>::infinity();
  const auto scalar_step = [&](int c) {
    smallest[c] = running;
    running = std::min(running, x[c]);
  };
  int c = n - 1;
  for (; c >= 0 && c + 2 >= n; --c) scalar_step(c);  // a block ending at c reads x[c + 2]
  for (; c >= 7; c -= 8) {
    const int b = c - 7;
    const __m256 next = _mm256_loadu_ps(x + b + 1);   // x[b + 1 .. b + 8]
    const __m256 after = _mm256_loadu_ps(x + b + 2);  // x[b + 2 .. b + 9]
    const int rising = _mm256_movemask_ps(_mm256_cmp_ps(next, after, _CMP_LE_OQ)) & 0x3F;
    if (rising == 0x3F) {
      _mm256_storeu_ps(smallest + b, _mm256_min_ps(next, _mm256_set1_ps(running)));
      running = std::min(running, std::min(x[b], x[b + 1]));
    } else {
      for (int j = c; j >= b; --j) scalar_step(j);
    }
  }
  for (; c >= 0; --c) scalar_step(c);
}
#endif

}  // namespace

void SmallestToTheRight(const float* x, int n, float* smallest, ScanPath path) {
#if defined(__x86_64__)
  if (path == ScanPath::kFastest && Avx2Available()) {
    SmallestToTheRightAvx2(x, n, smallest);
    return;
  }
#endif
  SmallestToTheRightScalar(x, n, smallest);
}

}  // namespace dve
