/* The 3-D batch over several threads for flexjac._threed (flexjac_threed_ext.c): each range
 * (flexjac_workers.h) is run_rows's own, with its own chunk buffers; the ranges share nothing
 * but the read-only inputs.  Included by flexjac_threed_ext.c only, after run_rows. */
#ifndef FLEXJAC_THREED_WORKERS_H
#define FLEXJAC_THREED_WORKERS_H

#include "flexjac_workers.h"

typedef struct {
    long n;
    const double *w, *t, *ph, *sh;
    long ph_stride, width;
    double length, tol;
    double *out, *keep_w, *keep_t;
    int *codes;
    int rc;
} range_t;

static void *run_range(void *arg) {
    range_t *r = arg;
    r->rc = run_rows(r->n, r->w, r->t, r->length, r->ph, r->ph_stride, r->sh, r->tol, r->width,
                      r->out, r->codes, r->keep_w, r->keep_t);
    return NULL;
}

/* run_rows over `workers` threads (the caller's among them).  Returns nonzero when a range ran
 * out of memory. */
static int run_workers(long n, const double *w, const double *t, double length, const double *ph,
                       long ph_stride, const double *sh, double tol, long width, double *out,
                       int *codes, long workers, double *keep_w, double *keep_t) {
    long start[FLEXJAC_MAX_WORKERS + 1];
    const long count = flexjac_split_rows(n, workers, CHUNK, start);
    if (count == 1)
        return run_rows(n, w, t, length, ph, ph_stride, sh, tol, width, out, codes, keep_w, keep_t);
    range_t ranges[FLEXJAC_MAX_WORKERS];
    for (long k = 0; k < count; ++k) {
        const long i0 = start[k];
        ranges[k] = (range_t){start[k + 1] - i0, w + 7 * i0, t + 7 * i0,
                              ph ? ph + ph_stride * i0 : NULL, sh, ph_stride, width, length, tol,
                              out + width * i0, keep_w ? keep_w + 7 * i0 : NULL,
                              keep_t ? keep_t + 7 * i0 : NULL, codes + i0, 0};
    }
    flexjac_run_threads(run_range, ranges, sizeof(range_t), count);
    int rc = 0;
    for (long k = 0; k < count; ++k) rc |= ranges[k].rc;
    return rc;
}

#endif
