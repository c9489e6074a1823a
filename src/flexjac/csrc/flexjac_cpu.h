/* Which per-CPU copy of a SIMD loop this machine runs: one definition for the extensions that
 * carry such loops (flexjac._batch, flexjac._threed, flexjac._wrench_fast; setup.py compiles
 * each loop once per level and names the copies loop__baseline, loop__avx2, loop__avx512).
 * Included by their .c files only: static, no state. */
#ifndef FLEXJAC_CPU_H
#define FLEXJAC_CPU_H
#include <string.h>

/* 1 when this CPU runs the copy compiled for level `v` ("baseline", "native", "avx2",
 * "avx512": AVX-512 F/DQ/VL/BW with AVX2 and FMA), else 0. */
static int cpu_supports(const char *v) {
    if (!strcmp(v, "baseline") || !strcmp(v, "native")) return 1;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    __builtin_cpu_init();
    if (!strcmp(v, "avx2")) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (!strcmp(v, "avx512"))
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
    return 0;
}
#endif
