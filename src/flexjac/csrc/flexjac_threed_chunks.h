/* The batch's chunk (de)interleaving for flexjac._threed (flexjac_threed_ext.c): rows of (N, 7)
 * poses into the SIMD loop's structure of arrays and its J block back into rows.  Included by
 * flexjac_threed_ext.c only, after FLEXJAC_VARIANTS is known: static, no state. */
#ifndef FLEXJAC_THREED_CHUNKS_H
#define FLEXJAC_THREED_CHUNKS_H

/* Rows per chunk: 128 x (14 + 9) doubles (23.5 KB) stay in a 32 KB L1; 256 rows do not, and
 * were slower (docs/performance.md). */
#define CHUNK 128

/* The (de)interleaving loops run on every row: compiled here for the baseline CPU, they get one
 * clone per CPU level, picked at load by the dynamic linker (gcc's target_clones), as the
 * planar batch binding's do (flexjac_batch_ext.c). */
#if defined(FLEXJAC_VARIANTS) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define PER_CPU __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PER_CPU
#endif

/* Rows [i0, i0 + m) of the (N, 7) poses into the chunk's structure of arrays. */
PER_CPU static void load_chunk(const double *w, const double *t, long i0, long m, double *sw,
                               double *st) {
    for (long r = 0; r < m; ++r) {
        const double *wr = w + 7 * (i0 + r), *tr = t + 7 * (i0 + r);
        for (int k = 0; k < 7; ++k) {
            sw[k * m + r] = wr[k];
            st[k * m + r] = tr[k];
        }
    }
}

/* The chunk's outputs of the rows the loop answered (kc 0) into out (width per row). */
PER_CPU static void store_chunk(const double *so, const int *kc, long m, long width, double *out) {
    if (width == 9) {
        for (long r = 0; r < m; ++r)
            if (kc[r] == 0)
                for (int k = 0; k < 9; ++k) out[9 * r + k] = so[k * m + r];
        return;
    }
    for (long r = 0; r < m; ++r)
        if (kc[r] == 0)
            for (long k = 0; k < width; ++k) out[width * r + k] = so[k * m + r];
}

#if defined(FLEXJAC_VARIANTS) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HAVE_AVX2_TRANSPOSE 1
#include <immintrin.h>

/* The same two loops four rows at a time with AVX2 4x4 transposes (what gcc does not find in
 * the scalar loops): a pose row's columns 0-3 and 3-6 as two unaligned loads, a J row as
 * columns 0-3, 4-7 and 8.  Run only when the SIMD loop's AVX2 (or AVX-512) copy was chosen. */
#define TR4(a, b, c, d, o0, o1, o2, o3)                         \
    do {                                                        \
        __m256d t0_ = _mm256_unpacklo_pd(a, b), t1_ = _mm256_unpackhi_pd(a, b); \
        __m256d t2_ = _mm256_unpacklo_pd(c, d), t3_ = _mm256_unpackhi_pd(c, d); \
        o0 = _mm256_permute2f128_pd(t0_, t2_, 0x20);            \
        o1 = _mm256_permute2f128_pd(t1_, t3_, 0x20);            \
        o2 = _mm256_permute2f128_pd(t0_, t2_, 0x31);            \
        o3 = _mm256_permute2f128_pd(t1_, t3_, 0x31);            \
    } while (0)

/* The next chunk's m rows of poses (they follow this chunk's), asked for while the SIMD loop
 * computes this one: the transposes wait on memory, the loop on arithmetic, and without this the
 * two alternate (perf: at 10^6 rows the transposes took longer than the J loop).  A prefetch past
 * the end of the array is harmless (it never faults). */
static void prefetch_next(const double *p, long m) {
    const char *q = (const char *)(p + 7 * m);
    for (long b = 0; b < 7 * m * (long)sizeof(double); b += 64) __builtin_prefetch(q + b, 0, 2);
}

__attribute__((target("avx2"))) static void load_pose_avx2(const double *p, long m, double *s) {
    prefetch_next(p, m);
    long r = 0;
    for (; r + 4 <= m; r += 4) {
        const double *q = p + 7 * r;
        __m256d o0, o1, o2, o3, o4, o5, o6, o7;
        TR4(_mm256_loadu_pd(q), _mm256_loadu_pd(q + 7), _mm256_loadu_pd(q + 14),
            _mm256_loadu_pd(q + 21), o0, o1, o2, o3);
        TR4(_mm256_loadu_pd(q + 3), _mm256_loadu_pd(q + 10), _mm256_loadu_pd(q + 17),
            _mm256_loadu_pd(q + 24), o4, o5, o6, o7);
        (void)o4;
        _mm256_storeu_pd(s + 0 * m + r, o0);
        _mm256_storeu_pd(s + 1 * m + r, o1);
        _mm256_storeu_pd(s + 2 * m + r, o2);
        _mm256_storeu_pd(s + 3 * m + r, o3);
        _mm256_storeu_pd(s + 4 * m + r, o5);
        _mm256_storeu_pd(s + 5 * m + r, o6);
        _mm256_storeu_pd(s + 6 * m + r, o7);
    }
    for (; r < m; ++r)
        for (int k = 0; k < 7; ++k) s[k * m + r] = p[7 * r + k];
}

/* Every row's J (the caller overwrites the rows it rechecks). */
__attribute__((target("avx2"))) static void store_j_avx2(const double *so, long m, double *out) {
    long r = 0;
    for (; r + 4 <= m; r += 4) {
        double *q = out + 9 * r;
        __m256d o0, o1, o2, o3;
        TR4(_mm256_loadu_pd(so + 0 * m + r), _mm256_loadu_pd(so + 1 * m + r),
            _mm256_loadu_pd(so + 2 * m + r), _mm256_loadu_pd(so + 3 * m + r), o0, o1, o2, o3);
        _mm256_storeu_pd(q, o0);
        _mm256_storeu_pd(q + 9, o1);
        _mm256_storeu_pd(q + 18, o2);
        _mm256_storeu_pd(q + 27, o3);
        TR4(_mm256_loadu_pd(so + 4 * m + r), _mm256_loadu_pd(so + 5 * m + r),
            _mm256_loadu_pd(so + 6 * m + r), _mm256_loadu_pd(so + 7 * m + r), o0, o1, o2, o3);
        _mm256_storeu_pd(q + 4, o0);
        _mm256_storeu_pd(q + 13, o1);
        _mm256_storeu_pd(q + 22, o2);
        _mm256_storeu_pd(q + 31, o3);
        q[8] = so[8 * m + r], q[17] = so[8 * m + r + 1], q[26] = so[8 * m + r + 2];
        q[35] = so[8 * m + r + 3];
    }
    for (; r < m; ++r)
        for (int k = 0; k < 9; ++k) out[9 * r + k] = so[k * m + r];
}
#endif

#endif
