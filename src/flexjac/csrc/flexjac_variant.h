/* Which per-CPU copy of a SIMD loop this machine runs: one definition for the extensions that
 * carry such loops (flexjac._batch, flexjac._threed, flexjac._wrench_fast).  The wheel's build
 * (setup.py, csrc/extensions.json) compiles each loop once per level and names the copies
 * <symbol>__baseline, <symbol>__avx2, <symbol>__avx512, listed in FLEXJAC_VARIANTS as
 * X(baseline) X(avx2) X(avx512); a build on first use (-march=native) has one copy under the
 * plain names.  Included by their .c files only: static, the choice made once at import.
 *
 * The including file defines, before including this header:
 *   VARIANT_A, VARIANT_B      the loop's two entry points (their plain symbol names), of the
 *                             function types VARIANT_A_T and VARIANT_B_T;
 *   VARIANT_PLAIN             (optional) a build without FLEXJAC_VARIANTS has the loop under the
 *                             plain names (the copy "native");
 *   VARIANT_NONE              (optional) the name of running no copy at all, where the binding
 *                             then serves every row on its checked scalar path. */
#ifndef FLEXJAC_VARIANT_H
#define FLEXJAC_VARIANT_H
#include <stdlib.h>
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

typedef struct {
    const char *name;
    VARIANT_A_T *a;
    VARIANT_B_T *b;
} variant_t;

/* copy v of the symbol s: s__v */
#define VARIANT_SYM(s, v) VARIANT_SYM_(s, v)
#define VARIANT_SYM_(s, v) s##__##v

#if defined(FLEXJAC_VARIANTS)
#define X(v) extern VARIANT_A_T VARIANT_SYM(VARIANT_A, v); extern VARIANT_B_T VARIANT_SYM(VARIANT_B, v);
FLEXJAC_VARIANTS
#undef X
#define X(v) {#v, VARIANT_SYM(VARIANT_A, v), VARIANT_SYM(VARIANT_B, v)},
static const variant_t VARIANTS[] = {FLEXJAC_VARIANTS};
#undef X
#define N_VARIANTS ((int)(sizeof(VARIANTS) / sizeof(VARIANTS[0])))
#elif defined(VARIANT_PLAIN)
static const variant_t VARIANTS[] = {{"native", VARIANT_A, VARIANT_B}};
#define N_VARIANTS 1
#else
static const variant_t *const VARIANTS = NULL;
#define N_VARIANTS 0
#endif

/* The copy to run: the last one (the widest) this CPU supports, or the one $FLEXJAC_SIMD names;
 * for none, VARIANT_NONE's entry (no functions).  NULL with an ImportError when FLEXJAC_SIMD
 * names a copy that is not built or not supported here: a forced variant never silently runs
 * another copy. */
static const variant_t *choose_variant(void) {
    const char *want = getenv("FLEXJAC_SIMD");
    if (want && !*want) want = NULL;
    const variant_t *chosen = NULL;
    for (int k = 0; k < N_VARIANTS; ++k)
        if (cpu_supports(VARIANTS[k].name) && (!want || !strcmp(want, VARIANTS[k].name)))
            chosen = &VARIANTS[k];
#ifdef VARIANT_NONE
    static const variant_t none = {VARIANT_NONE, NULL, NULL};
    if (!chosen && (!want || !strcmp(want, VARIANT_NONE))) return &none;
#endif
    if (!chosen)
        PyErr_Format(PyExc_ImportError, "FLEXJAC_SIMD=%s: no such SIMD variant on this CPU", want);
    return chosen;
}

#endif
