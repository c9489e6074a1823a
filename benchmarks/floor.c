/* The running CPU's floor for the SIMD loop (benchmarks/floor.py builds this with the loop's own
 * flags, so that each operation is the vector code the loop gets: libmvec's tan, vsqrtpd,
 * vdivpd, FMAs), and the memory stream of a large batch.
 *
 *   floor CACHED_N REPS STREAM_N
 *
 * Prints one JSON object, ns per element (per row for the stream), each the median over REPS
 * passes:
 *   tan, sqrt, div     y[i] = tan(x[i]), sqrt(x[i]), a[i] / b[i] over CACHED_N cached elements,
 *                      net of the same loop's y[i] = x[i] (its loads and stores);
 *   flop               one multiply or add: a 32-operation polynomial (Horner, 16 FMAs) per
 *                      element, net of the copy, divided by 32;
 *   copy               the copy loop itself;
 *   stream             STREAM_N rows: read 6 float64 arrays, write 4 float64 and 1 int32 array
 *                      (the loop's inputs and outputs as structure of arrays, outputs touched
 *                      before), no arithmetic but one add per output: what the batch at that
 *                      size cannot be faster than.
 * The bench combines them with the loop's operation counts (the manifest's batch.operations). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e9 * (double)ts.tv_sec + (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n) {
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Each kernel in its own function, not inlined, so that gcc cannot merge passes. */
#define KERNEL(name, expr)                                                                     \
    __attribute__((noinline)) static void name(long n, const double *restrict a,              \
                                               const double *restrict b, double *restrict y) { \
        _Pragma("omp simd") for (long i = 0; i < n; ++i) y[i] = (expr);                        \
    }
KERNEL(k_copy, a[i])
KERNEL(k_tan, tan(a[i]))
KERNEL(k_sqrt, sqrt(a[i]))
KERNEL(k_div, a[i] / b[i])
/* 16 FMAs, each depending on the last (so gcc cannot fold them), over independent elements */
#define H(p) ((p) * x + 0.5)
KERNEL(k_poly, ({ const double x = a[i]; H(H(H(H(H(H(H(H(H(H(H(H(H(H(H(H(b[i])))))))))))))))); }))

typedef void kernel_fn(long, const double *restrict, const double *restrict, double *restrict);

static double per_element(kernel_fn *k, long n, int reps, const double *a, const double *b,
                          double *y, double *t) {
    k(n, a, b, y); /* warm */
    for (int r = 0; r < reps; ++r) {
        double t0 = now_ns();
        for (int inner = 0; inner < 64; ++inner) k(n, a, b, y);
        t[r] = (now_ns() - t0) / (64.0 * (double)n);
    }
    return median(t, reps);
}

__attribute__((noinline)) static void stream(long n, double *const *in, double *const *out, int *st) {
    const double *restrict x0 = in[0], *restrict x1 = in[1], *restrict x2 = in[2];
    const double *restrict x3 = in[3], *restrict x4 = in[4], *restrict x5 = in[5];
    double *restrict y0 = out[0], *restrict y1 = out[1], *restrict y2 = out[2], *restrict y3 = out[3];
#pragma omp simd
    for (long i = 0; i < n; ++i) {
        y0[i] = x0[i] + x3[i];
        y1[i] = x1[i] + x4[i];
        y2[i] = x2[i] + x5[i];
        y3[i] = x0[i] + x5[i];
        st[i] = x1[i] > x2[i];
    }
}

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: %s CACHED_N REPS STREAM_N\n", argv[0]);
        return 2;
    }
    const long n = atol(argv[1]), big = atol(argv[3]);
    const int reps = atoi(argv[2]);
    if (n < 8 || reps < 1 || big < 8) return 2;
    double *a = aligned_alloc(64, sizeof(double) * (size_t)n), *b = aligned_alloc(64, sizeof(double) * (size_t)n);
    double *y = aligned_alloc(64, sizeof(double) * (size_t)n), *t = malloc(sizeof(double) * (size_t)reps);
    for (long i = 0; i < n; ++i) { /* the loop's range: tangents of angles within +-1.3 rad */
        a[i] = 0.2 + 1.1 * (double)(i % 97) / 97.0;
        b[i] = 0.7 + 0.3 * (double)(i % 89) / 89.0;
    }
    const double copy = per_element(k_copy, n, reps, a, b, y, t);
    const double tn = per_element(k_tan, n, reps, a, b, y, t) - copy;
    const double sq = per_element(k_sqrt, n, reps, a, b, y, t) - copy;
    const double dv = per_element(k_div, n, reps, a, b, y, t) - copy;
    const double flop = (per_element(k_poly, n, reps, a, b, y, t) - copy) / 32.0;

    double *in[6], *out[4];
    for (int c = 0; c < 6; ++c) in[c] = aligned_alloc(64, sizeof(double) * (size_t)big);
    for (int c = 0; c < 4; ++c) out[c] = aligned_alloc(64, sizeof(double) * (size_t)big);
    int *st = aligned_alloc(64, sizeof(int) * (size_t)((big + 15) / 16 * 16));
    for (int c = 0; c < 6; ++c)
        for (long i = 0; i < big; ++i) in[c][i] = (double)(i % 101) + c;
    for (int c = 0; c < 4; ++c)
        for (long i = 0; i < big; ++i) out[c][i] = 0.0;
    for (long i = 0; i < big; ++i) st[i] = 0;
    stream(big, in, out, st);
    for (int r = 0; r < reps; ++r) {
        double t0 = now_ns();
        stream(big, in, out, st);
        t[r] = (now_ns() - t0) / (double)big;
    }
    const double st_ns = median(t, reps);
    double sink = y[n / 2] + out[3][big / 2] + st[big / 3];
    printf("{\"tan_ns\": %.4f, \"sqrt_ns\": %.4f, \"div_ns\": %.4f, \"flop_ns\": %.5f, "
           "\"copy_ns\": %.4f, \"stream_ns\": %.4f, \"cached_n\": %ld, \"stream_n\": %ld, "
           "\"reps\": %d, \"sink\": %.3g}\n",
           tn, sq, dv, flop, copy, st_ns, n, big, reps, sink);
    return 0;
}
