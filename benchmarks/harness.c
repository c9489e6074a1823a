/* The bench's C harness: the generated C called from C, no Python in the loop.
 *
 *   harness INPUT OUTPUT N REPS STEPS LENGTH BIG_N
 *
 * INPUT: N rows of 8 float64 (x_w, y_w, theta_w, x_t, y_t, theta_t, x_desired, y_desired).
 * OUTPUT: float64, N x 4 (J from the scalar generated C), N x 4 (J from the SIMD batch
 * loop), STEPS x 2 (the controller step of eq. 4), STEPS x 2 (the same step on
 * flexjac_batch_flexion_jacobian_one), N x 4 (J from flexjac_batch_flexion_jacobian_one), for the
 * bench to check against the SymPy reference, then N x 4 (J from flexjac_pipeline, the C API)
 * and N x 4 (J from the rows loop).  Prints one JSON object with the timings (ns) on stdout.
 *
 * Every pass is timed twice: by the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), the figure
 * ("median_ns", "p99_ns": a pass pre-empted by another process is not slower by it), and by the
 * wall clock ("wall_median_ns"), with the median CPU/wall of the passes ("cpu_over_wall": 1 on a
 * quiet core).  The one-by-one controller steps are too short for the CPU clock (a system call):
 * wall clock, net of the timer; a pre-emption moves their p99, not their median.
 *
 * Measured:
 *   scalar       flexjac_flexion_jacobian (generated/c/flexjac.c) over the N rows, REPS times;
 *                ns per evaluation = time of one pass / N.
 *   batch        flexjac_batch_flexion_jacobian (generated/c/flexjac_batch.c) over the same
 *                rows as structure of arrays, REPS times.
 *   one          flexjac_batch_flexion_jacobian_one (generated/c/flexjac_batch.c): the
 *                rewritten expressions for one configuration per call, over the N rows.
 *   step         one controller step, eq. (4) with J_r = I: the pipeline (estimate and J_i),
 *                the path checks of the runtime, and the 2x2 solve for the wrist command,
 *                timed one by one (clock_gettime) over STEPS steps: median and p99 of the
 *                latency, net of the timer's own cost (reported as timer_ns).
 *   step_one  the same step on flexjac_batch_flexion_jacobian_one.
 *   pipeline     flexjac_pipeline (generated/c/flexjac_api.c, the C API: checks, the pipeline,
 *                the path decision) for J alone (estimate NULL) over the N rows; pipeline_est
 *                the same with the estimate.
 *   rows         flexjac_batch_flexion_jacobian_rows: the SIMD loop on the (N, 3) rows
 *                themselves, J into (N, 2, 2) rows (the loop a batch from Python runs).
 *   batch_big    the SIMD loop (as batch) over BIG_N rows (the N rows tiled): its inputs and
 *                outputs beyond the caches, as a 10^6-row batch from Python meets them.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flexjac.h"
#include "flexjac_api.h"
#include "flexjac_batch.h"

static double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e9 * (double)ts.tv_sec + (double)ts.tv_nsec;
}

static double cpu_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e9 * (double)ts.tv_sec + (double)ts.tv_nsec;
}

/* The passes of one measurement: CPU and wall ns per row of each. */
typedef struct {
    double *cpu, *wall;
    long n;
    double c0, w0;
} passes;

static void pass_start(passes *p) {
    p->w0 = now_ns();
    p->c0 = cpu_ns();
}

static void pass_stop(passes *p, long r, double rows) {
    const double c = cpu_ns(), w = now_ns();
    if (r < 0) return; /* a warm-up pass */
    p->cpu[r] = (c - p->c0) / rows;
    p->wall[r] = (w - p->w0) / rows;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* median and p99 of v[0..n) (sorts v) */
static void stats(double *v, long n, double *med, double *p99) {
    qsort(v, (size_t)n, sizeof *v, cmp);
    *med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    long k = (long)ceil(0.99 * (double)n) - 1;
    *p99 = v[k < 0 ? 0 : k];
}

/* {"median_ns": ..., "p99_ns": ..., "wall_median_ns": ..., "cpu_over_wall": ...} of the passes
 * (sorts their arrays) */
static void print_passes(const char *name, passes *p, const char *extra) {
    double *ratio = malloc(sizeof(double) * (size_t)p->n);
    for (long r = 0; r < p->n; ++r) ratio[r] = p->wall[r] > 0 ? p->cpu[r] / p->wall[r] : 0.0;
    double med, p99, wmed, wp99, rmed, rp99;
    stats(p->cpu, p->n, &med, &p99);
    stats(p->wall, p->n, &wmed, &wp99);
    stats(ratio, p->n, &rmed, &rp99);
    printf(" \"%s\": {\"median_ns\": %.4f, \"p99_ns\": %.4f, \"wall_median_ns\": %.4f, "
           "\"wall_p99_ns\": %.4f, \"cpu_over_wall\": %.4f%s},\n", name, med, p99, wmed, wp99, rmed, extra);
    free(ratio);
}

/* the same on flexjac_batch_flexion_jacobian_one (generated/c/flexjac_batch.c) */
static int controller_step_one(const double *row, double length, double tol, double *step) {
    double J[4];
    int code = flexjac_batch_flexion_jacobian_one(row, row + 3, length, tol, J);
    if (code) return code; /* flagged: a caller would fall back to the checked path here */
    const double det = J[0] * J[3] - J[1] * J[2];
    const double scale = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
    if (!(fabs(det) > 1e-14 * scale)) return -1;
    const double ex = row[6] - row[3], ey = row[7] - row[4];
    step[0] = (J[3] * ex - J[1] * ey) / det;
    step[1] = (-J[2] * ex + J[0] * ey) / det;
    return 0;
}

/* eq. (4) with J_r = I: dp_w = J_i^-1 (p_desired - p_t); 0, or the path code / -1 (singular) */
static int controller_step(const double *row, double length, double tol, double *step) {
    double out[11];
    const double *arg[3] = {row, row + 3, &length};
    double *res[1] = {out};
    flexjac_flexion_jacobian(arg, res, 0, 0, 0);
    const double a = out[4], sd = out[10];
    if (!(fabs(sd) > tol)) return 4;
    if (!(a > 0.0 && a < length)) return 5;
    if (!(isfinite(out[0]) && isfinite(out[1]) && isfinite(out[2]) && isfinite(out[3]))) return 6;
    const double det = out[0] * out[3] - out[1] * out[2];
    const double scale = out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3];
    if (!(fabs(det) > 1e-14 * scale)) return -1;
    const double ex = row[6] - row[3], ey = row[7] - row[4]; /* p_desired - p_t */
    step[0] = (out[3] * ex - out[1] * ey) / det;
    step[1] = (-out[2] * ex + out[0] * ey) / det;
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 8) {
        fprintf(stderr, "usage: %s INPUT OUTPUT N REPS STEPS LENGTH BIG_N\n", argv[0]);
        return 2;
    }
    const long n = atol(argv[3]), reps = atol(argv[4]), steps = atol(argv[5]), big = atol(argv[7]);
    const double length = atof(argv[6]), tol = 1e-9;
    double *in = malloc(sizeof(double) * 8 * (size_t)n);
    FILE *f = fopen(argv[1], "rb");
    if (!f || !in || fread(in, sizeof(double) * 8, (size_t)n, f) != (size_t)n) {
        fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    fclose(f);
    double *j_scalar = malloc(sizeof(double) * 4 * (size_t)n);
    double *soa[10];
    for (int c = 0; c < 10; ++c) soa[c] = aligned_alloc(64, sizeof(double) * (size_t)(n + 8));
    int *status = malloc(sizeof(int) * (size_t)(n > big ? n : big));
    double *step_out = malloc(sizeof(double) * 2 * (size_t)steps);
    double *samples = malloc(sizeof(double) * (size_t)(reps > steps ? reps : steps));
    passes p = {malloc(sizeof(double) * (size_t)reps), malloc(sizeof(double) * (size_t)reps), reps, 0, 0};
    for (long i = 0; i < n; ++i)
        for (int c = 0; c < 6; ++c) soa[c][i] = in[8 * i + c];

    /* scalar generated C, REPS passes over the N rows */
    double out[11];
    double *res[1] = {out};
    const double *arg[3];
    arg[2] = &length;
    double sink = 0.0;
    printf("{\"n\": %ld, \"reps\": %ld, \"steps\": %ld, \"big_n\": %ld,\n", n, reps, steps, big);
    for (long r = -1; r < reps; ++r) { /* r = -1: warm-up */
        pass_start(&p);
        for (long i = 0; i < n; ++i) {
            arg[0] = in + 8 * i;
            arg[1] = in + 8 * i + 3;
            flexjac_flexion_jacobian(arg, res, 0, 0, 0);
            memcpy(j_scalar + 4 * i, out, 4 * sizeof(double));
        }
        pass_stop(&p, r, (double)n);
    }
    print_passes("scalar", &p, "");

    /* the SIMD batch loop over the same rows */
    for (long r = -1; r < reps; ++r) {
        pass_start(&p);
        flexjac_batch_flexion_jacobian(n, soa[0], soa[1], soa[2], soa[3], soa[4], soa[5], length,
                                       tol, soa[6], soa[7], soa[8], soa[9], status);
        pass_stop(&p, r, (double)n);
    }
    long flagged = 0;
    for (long i = 0; i < n; ++i) flagged += status[i] != 0;
    char extra[64];
    snprintf(extra, sizeof extra, ", \"flagged\": %ld", flagged);
    print_passes("batch", &p, extra);

    /* flexjac_batch_flexion_jacobian_one: the rewritten expressions, one configuration per call */
    double *j_one = malloc(sizeof(double) * 4 * (size_t)n);
    for (long r = -1; r < reps; ++r) {
        pass_start(&p);
        for (long i = 0; i < n; ++i)
            status[i] = flexjac_batch_flexion_jacobian_one(in + 8 * i, in + 8 * i + 3, length, tol,
                                                           j_one + 4 * i);
        pass_stop(&p, r, (double)n);
    }
    print_passes("one", &p, "");

    /* flexjac_pipeline, the C API, J alone and with the estimate */
    double *j_pipe = malloc(sizeof(double) * 4 * (size_t)n), est[7];
    int pipe_failed = 0;
    for (long r = -1; r < reps; ++r) {
        pass_start(&p);
        for (long i = 0; i < n; ++i)
            pipe_failed |= flexjac_pipeline(in + 8 * i, in + 8 * i + 3, length, NULL, tol, j_pipe + 4 * i, NULL);
        pass_stop(&p, r, (double)n);
    }
    snprintf(extra, sizeof extra, ", \"failed\": %d", pipe_failed);
    print_passes("pipeline", &p, extra);
    for (long r = -1; r < reps; ++r) {
        pass_start(&p);
        for (long i = 0; i < n; ++i) {
            pipe_failed |= flexjac_pipeline(in + 8 * i, in + 8 * i + 3, length, NULL, tol, j_pipe + 4 * i, est);
            sink += est[0];
        }
        pass_stop(&p, r, (double)n);
    }
    snprintf(extra, sizeof extra, ", \"failed\": %d", pipe_failed);
    print_passes("pipeline_est", &p, extra);

    /* the rows loop on (N, 3) rows: the inputs 8 doubles apart in `in` */
    double *j_rows = malloc(sizeof(double) * 4 * (size_t)n);
    int refused = 0;
    for (long r = -1; r < reps; ++r) {
        pass_start(&p);
        refused |= flexjac_batch_flexion_jacobian_rows(n, in, 8, in + 3, 8, length, tol, j_rows, status);
        pass_stop(&p, r, (double)n);
    }
    snprintf(extra, sizeof extra, ", \"refused\": %d", refused);
    print_passes("rows", &p, extra);

    /* the SIMD loop over BIG_N rows, beyond the caches (the outputs touched before) */
    double *bsoa[10];
    for (int c = 0; c < 10; ++c) {
        bsoa[c] = aligned_alloc(64, sizeof(double) * (size_t)(big + 8));
        for (long i = 0; i < big; ++i) bsoa[c][i] = c < 6 ? soa[c][i % n] : 0.0;
    }
    for (long r = -1; r < reps; ++r) {
        pass_start(&p);
        flexjac_batch_flexion_jacobian(big, bsoa[0], bsoa[1], bsoa[2], bsoa[3], bsoa[4], bsoa[5],
                                       length, tol, bsoa[6], bsoa[7], bsoa[8], bsoa[9], status);
        pass_stop(&p, r, (double)big);
    }
    print_passes("batch_big", &p, "");
    sink += bsoa[6][big / 2];

    /* the timer's own cost */
    for (long s = 0; s < steps; ++s) {
        double t0 = now_ns();
        double t1 = now_ns();
        samples[s] = t1 - t0;
    }
    double timer_med, timer_p99;
    stats(samples, steps, &timer_med, &timer_p99);

    /* controller steps, one by one */
    int failed = 0;
    for (long s = -1000; s < steps; ++s) { /* 1000 warm-up steps */
        long i = (s < 0 ? -s : s) % n;
        double step[2];
        double t0 = now_ns();
        int code = controller_step(in + 8 * i, length, tol, step);
        double t1 = now_ns();
        if (s < 0) continue;
        failed |= code != 0;
        samples[s] = t1 - t0 - timer_med;
        step_out[2 * s] = step[0];
        step_out[2 * s + 1] = step[1];
        sink += step[0];
    }
    double step_med, step_p99;
    stats(samples, steps, &step_med, &step_p99);
    /* controller steps on flexjac_batch_flexion_jacobian_one, one by one */
    double *step_o = malloc(sizeof(double) * 2 * (size_t)steps);
    int failed_o = 0;
    for (long s = -1000; s < steps; ++s) {
        long i = (s < 0 ? -s : s) % n;
        double step[2];
        double t0 = now_ns();
        int code = controller_step_one(in + 8 * i, length, tol, step);
        double t1 = now_ns();
        if (s < 0) continue;
        failed_o |= code != 0;
        samples[s] = t1 - t0 - timer_med;
        step_o[2 * s] = step[0];
        step_o[2 * s + 1] = step[1];
    }
    double stepo_med, stepo_p99;
    stats(samples, steps, &stepo_med, &stepo_p99);
    /* and back to back, for the throughput */
    double t0 = now_ns();
    for (long s = 0; s < steps; ++s) {
        double step[2];
        controller_step(in + 8 * (s % n), length, tol, step);
        sink += step[1];
    }
    double step_mean = (now_ns() - t0) / (double)steps;

    FILE *g = fopen(argv[2], "wb");
    if (!g) return 1;
    fwrite(j_scalar, sizeof(double) * 4, (size_t)n, g);
    for (long i = 0; i < n; ++i) {
        double row[4] = {soa[6][i], soa[7][i], soa[8][i], soa[9][i]};
        fwrite(row, sizeof row, 1, g);
    }
    fwrite(step_out, sizeof(double) * 2, (size_t)steps, g);
    fwrite(step_o, sizeof(double) * 2, (size_t)steps, g);
    fwrite(j_one, sizeof(double) * 4, (size_t)n, g);
    fwrite(j_pipe, sizeof(double) * 4, (size_t)n, g);
    fwrite(j_rows, sizeof(double) * 4, (size_t)n, g);
    fclose(g);
    printf(" \"step\": {\"median_ns\": %.4f, \"p99_ns\": %.4f, \"mean_back_to_back_ns\": %.4f,"
           " \"failed\": %d},\n"
           " \"step_one\": {\"median_ns\": %.4f, \"p99_ns\": %.4f, \"failed\": %d},\n"
           " \"timer_ns\": {\"median_ns\": %.4f, \"p99_ns\": %.4f}, \"sink\": %.17g}\n",
           step_med, step_p99, step_mean, failed, stepo_med, stepo_p99, failed_o, timer_med,
           timer_p99, sink);
    return 0;
}
