#pragma once

/// DVE_VECTOR_CLONES before a function whose loops the compiler vectorises: GCC then builds it
/// twice, for baseline x86-64 (SSE2, four floats an instruction) and for AVX2 (eight), and the
/// loader picks one by what the processor has. AVX2 brings no fused multiply-add (that is
/// FMA's own flag), so both give the same bits: each operation is the same IEEE single-precision
/// one, only more of them at once. Elsewhere (Clang, as in the sanitizer build, another
/// architecture, or GCC with AddressSanitizer, whose instrumentation the loader's choice runs
/// before) the attribute is empty and the function is built once.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define DVE_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define DVE_VECTOR_CLONES
#endif

#if defined(__x86_64__)
/// DVE_AVX2 before a function written with AVX2 intrinsics (<immintrin.h>): call it only where
/// Avx2Available(), and give it a scalar twin that computes the same bits, for other
/// processors.
#define DVE_AVX2 __attribute__((target("avx2")))

namespace dve {
/// Whether this processor runs AVX2 code (asked at the first call, not at load time, so that it
/// also works before a sanitizer runtime's initialisation is done).
inline bool Avx2Available() {
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
}
}  // namespace dve
#endif
