/* The planar batch over several threads for flexjac._batch (flexjac_batch_ext.c): the rows
 * split into contiguous ranges of whole chunks, one per worker, each run_range's own (its own
 * scratch and list of flagged rows; the generated loop keeps no mutable state, so the ranges
 * share nothing but the read-only inputs, and each writes only its own rows of J, codes and
 * the estimate).  A row's answer does not depend on the split: the same code runs on it.
 * Included by flexjac_batch_ext.c only, after run_range. */
#ifndef FLEXJAC_BATCH_WORKERS_H
#define FLEXJAC_BATCH_WORKERS_H

#include <pthread.h>

/* Fewer rows per worker than this and a thread costs more than it saves (a thread start is
 * ~30-60 us here; 8192 rows are ~0.2 ms of work). */
#define MIN_ROWS_PER_WORKER 8192
#define MAX_WORKERS 64

static void *run_range_thread(void *arg) {
    run_range((range_t *)arg);
    return NULL;
}

/* The ranges' flagged rows appended to `into`'s in order (the ranges ascend, so the list does);
 * nonzero when out of memory. */
static int append_rows(rowlist *into, const rowlist *from) {
    for (Py_ssize_t i = 0; i < from->n; ++i)
        if (rowlist_push(into, from->rows[i])) return -1;
    return 0;
}

/* run_range over `whole`'s rows with `workers` threads (the caller's among them); a thread that
 * cannot be started has its range run by the caller.  `whole` receives the merged result: its
 * flagged rows in ascending order, refused or nomem if any range's was. */
static void run_workers(range_t *whole, long workers) {
    const Py_ssize_t n = whole->n;
    if (workers > n / MIN_ROWS_PER_WORKER) workers = (long)(n / MIN_ROWS_PER_WORKER);
    if (workers > MAX_WORKERS) workers = MAX_WORKERS;
    if (workers <= 1) {
        run_range(whole);
        return;
    }
    range_t ranges[MAX_WORKERS];
    pthread_t threads[MAX_WORKERS];
    int started[MAX_WORKERS];
    /* whole chunks per range (the last one takes the rest): the chunks of one thread */
    const Py_ssize_t per = (n / workers + CHUNK - 1) / CHUNK * CHUNK;
    Py_ssize_t i0 = whole->off;
    for (long k = 0; k < workers; ++k) {
        const Py_ssize_t left = whole->off + n - i0;
        ranges[k] = *whole;
        ranges[k].off = i0;
        ranges[k].n = k == workers - 1 ? left : (per < left ? per : left);
        ranges[k].flagged = (rowlist){0, 0, NULL};
        i0 += ranges[k].n;
    }
    for (long k = 1; k < workers; ++k)
        started[k] = pthread_create(&threads[k], NULL, run_range_thread, &ranges[k]) == 0;
    run_range(&ranges[0]);
    for (long k = 1; k < workers; ++k) {
        if (started[k])
            pthread_join(threads[k], NULL);
        else
            run_range(&ranges[k]);
    }
    for (long k = 0; k < workers; ++k) {
        whole->refused |= ranges[k].refused;
        whole->nomem |= ranges[k].nomem;
        if (!whole->refused && !whole->nomem && append_rows(&whole->flagged, &ranges[k].flagged))
            whole->nomem = 1;
        free(ranges[k].flagged.rows);
    }
}

#endif
