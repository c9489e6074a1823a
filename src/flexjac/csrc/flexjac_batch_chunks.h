/* The planar batch's chunk (de)interleaving for flexjac._batch (flexjac_batch_ext.c): rows of the
 * (N, 3) poses into the SIMD loop's structure of arrays (with the checks the loop may not make
 * under -ffast-math), and its J back into (N, 2, 2) rows.  Included by flexjac_batch_ext.c only,
 * after CHUNK, N_EST and EXP_MASK: static, no state but the copy chosen once at import.
 *
 * Why explicit shuffles: gcc vectorizes the plain loops below with one scalar load per element
 * (the row stride is a run-time value), and perf put them at 40 % of a 10^6-row call, as much as
 * the SIMD loop itself (docs/performance.md, "The large batch from Python").  Rows three doubles
 * apart (a C-contiguous (N, 3) array, the common input) are deinterleaved eight (AVX-512) or four
 * (AVX2) at a time with permutes; J rows are written four or eight at a time by transposes.  Each
 * moves the same doubles, so the result is the same bits whichever runs. */
#ifndef FLEXJAC_BATCH_CHUNKS_H
#define FLEXJAC_BATCH_CHUNKS_H

/* Built with the package (this file compiled for the baseline CPU), the plain loops get one
 * clone per CPU level, picked at load by the dynamic linker (gcc's target_clones). */
#if defined(FLEXJAC_VARIANTS) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define PER_CPU __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PER_CPU
#endif

/* Which shuffles run: 0 the plain loops, 1 AVX2, 2 AVX-512; set once at import from the copy of
 * the SIMD loop that was chosen (FLEXJAC_SIMD=baseline therefore also tests the plain loops). */
static int SHUFFLE_LEVEL = 0;

/* Deinterleave rows [off, off + m) of the (N, 3) poses into the six scratch arrays.
 * Returns nonzero when a value is not finite or wrist and tip (nearly) coincide:
 * those calls are left to the checked scalar path, which raises the canonical error. */
PER_CPU static int load_plain(const double *w, Py_ssize_t sw, const double *t, Py_ssize_t st,
                              Py_ssize_t off, Py_ssize_t m, double thr2, double (*s)[CHUNK]) {
    uint64_t bad = 0;
    int near = 0;
    for (Py_ssize_t k = 0; k < m; ++k) {
        const double *wk = w + sw * (off + k), *tk = t + st * (off + k);
        double v[6] = {wk[0], wk[1], wk[2], tk[0], tk[1], tk[2]};
        for (int c = 0; c < 6; ++c) {
            uint64_t u;
            memcpy(&u, &v[c], sizeof u);
            bad |= (uint64_t)((u & EXP_MASK) == EXP_MASK);
            s[c][k] = v[c];
        }
        const double dx = v[3] - v[0], dy = v[4] - v[1];
        near |= dx * dx + dy * dy <= thr2;
    }
    return bad || near;
}

/* Interleave the chunk's J into (m, 2, 2) rows. */
PER_CPU static void store_j_plain(double *jo, Py_ssize_t m, double (*s)[CHUNK]) {
    for (Py_ssize_t k = 0; k < m; ++k) {
        jo[4 * k] = s[6][k];
        jo[4 * k + 1] = s[7][k];
        jo[4 * k + 2] = s[8][k];
        jo[4 * k + 3] = s[9][k];
    }
}

/* The estimate into its rows: all of it (m, 7), or with port_only the port position alone
 * (m, 2), columns 3-4 of the estimate. */
PER_CPU static void store_est(double *eo, int port_only, Py_ssize_t m, double (*s)[CHUNK]) {
    if (port_only)
        for (Py_ssize_t k = 0; k < m; ++k) {
            eo[2 * k] = s[13][k];
            eo[2 * k + 1] = s[14][k];
        }
    else
        for (Py_ssize_t k = 0; k < m; ++k)
            for (int c = 0; c < N_EST; ++c) eo[N_EST * k + c] = s[10 + c][k];
}

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HAVE_SHUFFLES 1
#include <immintrin.h>

/* Rows [k0, m) of contiguous (stride 3) poses, w and t at the chunk's first row, one by one:
 * the shuffles' tail. */
static int load_tail3(const double *w, const double *t, Py_ssize_t k0, Py_ssize_t m, double thr2,
                      double (*s)[CHUNK]) {
    return k0 < m ? load_plain(w, 3, t, 3, k0, m - k0, thr2, (double (*)[CHUNK])&s[0][k0]) : 0;
}

/* AVX2: four rows are three vectors, A = x0 y0 h0 x1, B = y1 h1 x2 y2, C = h2 x3 y3 h3; each
 * column is two blends and one lane permute. */
#define DEINTERLEAVE4(p, x, y, h)                                                      \
    do {                                                                               \
        const __m256d a_ = _mm256_loadu_pd(p), b_ = _mm256_loadu_pd((p) + 4),         \
                      c_ = _mm256_loadu_pd((p) + 8);                                  \
        x = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a_, b_, 0x4), c_, 0x2), \
                                  _MM_SHUFFLE(1, 2, 3, 0));                            \
        y = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a_, b_, 0x9), c_, 0x4), \
                                  _MM_SHUFFLE(2, 3, 0, 1));                            \
        h = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(a_, b_, 0x2), c_, 0x9), \
                                  _MM_SHUFFLE(3, 0, 1, 2));                            \
    } while (0)

__attribute__((target("avx2"))) static __m256d nonfinite4(__m256d v) {
    const __m256i e = _mm256_set1_epi64x((long long)EXP_MASK);
    return _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(_mm256_castpd_si256(v), e), e));
}

/* load_plain for rows three doubles apart, w and t at the chunk's first row. */
__attribute__((target("avx2"))) static int load_avx2(const double *w, const double *t,
                                                     Py_ssize_t m, double thr2, double (*s)[CHUNK]) {
    __m256d bad = _mm256_setzero_pd();
    const __m256d lim = _mm256_set1_pd(thr2);
    Py_ssize_t k = 0;
    for (; k + 4 <= m; k += 4) {
        __m256d xw, yw, hw, xt, yt, ht;
        DEINTERLEAVE4(w + 3 * k, xw, yw, hw);
        DEINTERLEAVE4(t + 3 * k, xt, yt, ht);
        const __m256d dx = _mm256_sub_pd(xt, xw), dy = _mm256_sub_pd(yt, yw);
        const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
        bad = _mm256_or_pd(bad, _mm256_or_pd(_mm256_or_pd(nonfinite4(xw), nonfinite4(yw)),
                                             _mm256_or_pd(nonfinite4(hw), nonfinite4(xt))));
        bad = _mm256_or_pd(bad, _mm256_or_pd(_mm256_or_pd(nonfinite4(yt), nonfinite4(ht)),
                                             _mm256_cmp_pd(d2, lim, _CMP_LE_OQ)));
        _mm256_storeu_pd(&s[0][k], xw);
        _mm256_storeu_pd(&s[1][k], yw);
        _mm256_storeu_pd(&s[2][k], hw);
        _mm256_storeu_pd(&s[3][k], xt);
        _mm256_storeu_pd(&s[4][k], yt);
        _mm256_storeu_pd(&s[5][k], ht);
    }
    return _mm256_movemask_pd(bad) != 0 || load_tail3(w, t, k, m, thr2, s);
}

/* J rows four at a time: a 4x4 transpose of the chunk's j11, j12, j21, j22. */
__attribute__((target("avx2"))) static void store_j_avx2(double *jo, Py_ssize_t m,
                                                        double (*s)[CHUNK]) {
    Py_ssize_t k = 0;
    for (; k + 4 <= m; k += 4) {
        const __m256d a = _mm256_loadu_pd(&s[6][k]), b = _mm256_loadu_pd(&s[7][k]);
        const __m256d c = _mm256_loadu_pd(&s[8][k]), d = _mm256_loadu_pd(&s[9][k]);
        const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
        const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
        _mm256_storeu_pd(jo + 4 * k, _mm256_permute2f128_pd(t0, t2, 0x20));
        _mm256_storeu_pd(jo + 4 * k + 4, _mm256_permute2f128_pd(t1, t3, 0x20));
        _mm256_storeu_pd(jo + 4 * k + 8, _mm256_permute2f128_pd(t0, t2, 0x31));
        _mm256_storeu_pd(jo + 4 * k + 12, _mm256_permute2f128_pd(t1, t3, 0x31));
    }
    for (; k < m; ++k)
        for (int c = 0; c < 4; ++c) jo[4 * k + c] = s[6 + c][k];
}

/* AVX-512: eight rows are three vectors A, B, C (24 doubles); each column is two two-source
 * permutes (the first picks from A and B, the second completes it from C). */
#define AVX512 __attribute__((target("avx512f")))

AVX512 static __mmask8 nonfinite8(__m512d v) {
    const __m512i e = _mm512_set1_epi64((long long)EXP_MASK);
    return _mm512_cmpeq_epi64_mask(_mm512_and_si512(_mm512_castpd_si512(v), e), e);
}

AVX512 static void deinterleave8(const double *p, __m512d *x, __m512d *y, __m512d *h) {
    const __m512d a = _mm512_loadu_pd(p), b = _mm512_loadu_pd(p + 8), c = _mm512_loadu_pd(p + 16);
    *x = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), b),
                                _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), c);
    *y = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), b),
                                _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), c);
    *h = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), b),
                                _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), c);
}

AVX512 static int load_avx512(const double *w, const double *t, Py_ssize_t m, double thr2,
                              double (*s)[CHUNK]) {
    __mmask8 bad = 0;
    const __m512d lim = _mm512_set1_pd(thr2);
    Py_ssize_t k = 0;
    for (; k + 8 <= m; k += 8) {
        __m512d xw, yw, hw, xt, yt, ht;
        deinterleave8(w + 3 * k, &xw, &yw, &hw);
        deinterleave8(t + 3 * k, &xt, &yt, &ht);
        const __m512d dx = _mm512_sub_pd(xt, xw), dy = _mm512_sub_pd(yt, yw);
        const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
        bad |= nonfinite8(xw) | nonfinite8(yw) | nonfinite8(hw) | nonfinite8(xt) |
               nonfinite8(yt) | nonfinite8(ht) | _mm512_cmp_pd_mask(d2, lim, _CMP_LE_OQ);
        _mm512_storeu_pd(&s[0][k], xw);
        _mm512_storeu_pd(&s[1][k], yw);
        _mm512_storeu_pd(&s[2][k], hw);
        _mm512_storeu_pd(&s[3][k], xt);
        _mm512_storeu_pd(&s[4][k], yt);
        _mm512_storeu_pd(&s[5][k], ht);
    }
    return bad != 0 || load_tail3(w, t, k, m, thr2, s);
}

/* J rows eight at a time: (j11, j12) and (j21, j22) zipped, then the two zips merged by row. */
AVX512 static void store_j_avx512(double *jo, Py_ssize_t m, double (*s)[CHUNK]) {
    const __m512i lo = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
    const __m512i hi = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
    const __m512i r0 = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11);
    const __m512i r1 = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    Py_ssize_t k = 0;
    for (; k + 8 <= m; k += 8) {
        const __m512d a = _mm512_loadu_pd(&s[6][k]), b = _mm512_loadu_pd(&s[7][k]);
        const __m512d c = _mm512_loadu_pd(&s[8][k]), d = _mm512_loadu_pd(&s[9][k]);
        const __m512d p = _mm512_permutex2var_pd(a, lo, b), q = _mm512_permutex2var_pd(c, lo, d);
        const __m512d u = _mm512_permutex2var_pd(a, hi, b), v = _mm512_permutex2var_pd(c, hi, d);
        _mm512_storeu_pd(jo + 4 * k, _mm512_permutex2var_pd(p, r0, q));
        _mm512_storeu_pd(jo + 4 * k + 8, _mm512_permutex2var_pd(p, r1, q));
        _mm512_storeu_pd(jo + 4 * k + 16, _mm512_permutex2var_pd(u, r0, v));
        _mm512_storeu_pd(jo + 4 * k + 24, _mm512_permutex2var_pd(u, r1, v));
    }
    for (; k < m; ++k)
        for (int c = 0; c < 4; ++c) jo[4 * k + c] = s[6 + c][k];
}
#undef AVX512
#endif

/* The chunk's rows [off, off + m) into scratch: the shuffles where the rows are three doubles
 * apart, else the plain loop.  Nonzero as load_plain. */
static int load_chunk(const double *w, Py_ssize_t sw, const double *t, Py_ssize_t st,
                      Py_ssize_t off, Py_ssize_t m, double thr2, double (*s)[CHUNK]) {
#ifdef HAVE_SHUFFLES
    if (sw == 3 && st == 3 && SHUFFLE_LEVEL == 2) return load_avx512(w + 3 * off, t + 3 * off, m, thr2, s);
    if (sw == 3 && st == 3 && SHUFFLE_LEVEL == 1) return load_avx2(w + 3 * off, t + 3 * off, m, thr2, s);
#endif
    return load_plain(w, sw, t, st, off, m, thr2, s);
}

/* The chunk's J (and, if eo is given, the estimate) into the caller's rows. */
static void store_chunk(double *jo, double *eo, int port_only, Py_ssize_t m, double (*s)[CHUNK]) {
#ifdef HAVE_SHUFFLES
    if (SHUFFLE_LEVEL == 2) store_j_avx512(jo, m, s);
    else if (SHUFFLE_LEVEL == 1) store_j_avx2(jo, m, s);
    else
#endif
        store_j_plain(jo, m, s);
    if (eo) store_est(eo, port_only, m, s);
}

#endif
