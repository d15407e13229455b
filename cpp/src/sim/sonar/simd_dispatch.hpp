#pragma once
// Private to the sonar's sources: the x86 intrinsics where the compiler has them, and
// AFNAV_CLONES, which has GCC build a function twice (AVX2 and the baseline) and pick one at load
// time from the CPU (target_clones); elsewhere it is empty and the baseline is the only build.
// Functions with hand-written AVX2 bodies check the CPU themselves (__builtin_cpu_supports).
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AFNAV_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AFNAV_CLONES
#endif
