/* The batch over several threads for flexjac._threed (flexjac_threed_ext.c): the rows split
 * into contiguous ranges of whole chunks, one per worker, each range run_batch's own (its own
 * chunk buffers; the generated C keeps no mutable state, so the ranges share nothing but the
 * read-only inputs).  A row's answer does not depend on the split: the same code runs on it.
 * Included by flexjac_threed_ext.c only, after run_batch. */
#ifndef FLEXJAC_THREED_WORKERS_H
#define FLEXJAC_THREED_WORKERS_H

#include <pthread.h>

/* Fewer rows per worker than this and a thread costs more than it saves (a thread start is
 * ~30-60 us here; 8192 rows are ~0.3 ms of work). */
#define MIN_ROWS_PER_WORKER 8192
#define MAX_WORKERS 64

typedef struct {
    long n;
    const double *w, *t, *ph, *sh;
    long ph_stride, width;
    double length, tol;
    double *out;
    int *codes;
    int rc;
} range_t;

static void *run_range(void *arg) {
    range_t *r = arg;
    r->rc = run_batch(r->n, r->w, r->t, r->length, r->ph, r->ph_stride, r->sh, r->tol, r->width,
                      r->out, r->codes);
    return NULL;
}

/* run_batch over `workers` threads (the caller's among them); a thread that cannot be started
 * has its range run by the caller.  Returns nonzero when a range ran out of memory. */
static int run_workers(long n, const double *w, const double *t, double length, const double *ph,
                       long ph_stride, const double *sh, double tol, long width, double *out,
                       int *codes, long workers) {
    if (workers > n / MIN_ROWS_PER_WORKER) workers = n / MIN_ROWS_PER_WORKER;
    if (workers > MAX_WORKERS) workers = MAX_WORKERS;
    if (workers <= 1)
        return run_batch(n, w, t, length, ph, ph_stride, sh, tol, width, out, codes);
    range_t ranges[MAX_WORKERS];
    pthread_t threads[MAX_WORKERS];
    int started[MAX_WORKERS];
    long per = (n / workers + CHUNK - 1) / CHUNK * CHUNK, i0 = 0;
    for (long k = 0; k < workers; ++k) {
        long m = k == workers - 1 ? n - i0 : (per < n - i0 ? per : n - i0);
        ranges[k] = (range_t){m, w + 7 * i0, t + 7 * i0, ph ? ph + ph_stride * i0 : NULL, sh,
                              ph_stride, width, length, tol, out + width * i0, codes + i0, 0};
        i0 += m;
    }
    for (long k = 1; k < workers; ++k)
        started[k] = pthread_create(&threads[k], NULL, run_range, &ranges[k]) == 0;
    run_range(&ranges[0]);
    int rc = ranges[0].rc;
    for (long k = 1; k < workers; ++k) {
        if (started[k])
            pthread_join(threads[k], NULL);
        else
            run_range(&ranges[k]);
        rc |= ranges[k].rc;
    }
    return rc;
}

#endif
