/* The planar batch over several threads for flexjac._batch (flexjac_batch_ext.c): the rows
 * split into contiguous ranges of whole chunks, one per worker, each run_range's own (its own
 * scratch and list of flagged rows; the generated loop keeps no mutable state, so the ranges
 * share nothing but the read-only inputs, and each writes only its own rows of J, codes and
 * the estimate).  A row's answer does not depend on the split: the same code runs on it.
 * Included by flexjac_batch_ext.c only, after run_range; the split and the threads are
 * flexjac_workers.h's. */
#ifndef FLEXJAC_BATCH_WORKERS_H
#define FLEXJAC_BATCH_WORKERS_H

#include "flexjac_workers.h"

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

/* run_range over `whole`'s rows with `workers` threads (the caller's among them).  `whole`
 * receives the merged result: its flagged rows in ascending order, refused or nomem if any
 * range's was. */
static void run_workers(range_t *whole, long workers) {
    long start[FLEXJAC_MAX_WORKERS + 1];
    const long count = flexjac_split_rows((long)whole->n, workers, CHUNK, start);
    if (count == 1) {
        run_range(whole);
        return;
    }
    range_t ranges[FLEXJAC_MAX_WORKERS];
    for (long k = 0; k < count; ++k) {
        ranges[k] = *whole;
        ranges[k].off = whole->off + start[k];
        ranges[k].n = start[k + 1] - start[k];
        ranges[k].flagged = (rowlist){0, 0, NULL};
    }
    flexjac_run_threads(run_range_thread, ranges, sizeof(range_t), count);
    for (long k = 0; k < count; ++k) {
        whole->refused |= ranges[k].refused;
        whole->nomem |= ranges[k].nomem;
        if (!whole->refused && !whole->nomem && append_rows(&whole->flagged, &ranges[k].flagged))
            whole->nomem = 1;
        free(ranges[k].flagged.rows);
    }
}

#endif
