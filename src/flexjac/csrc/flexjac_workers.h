/* The batch bindings' threads (flexjac._batch, flexjac._threed): a batch's rows split into
 * contiguous ranges of whole chunks, one per worker, each run on a thread of its own.  Each
 * binding's ranges hold their own buffers and write only their own rows, and the generated C
 * keeps no mutable state, so a row's answer does not depend on the split.  Static, no state. */
#ifndef FLEXJAC_WORKERS_H
#define FLEXJAC_WORKERS_H

#include <pthread.h>
#include <stddef.h>

/* Fewer rows per worker than this and a thread costs more than it saves: creating and joining
 * one took 33 us (median; p90 41 us) on the AMD EPYC VM of docs/performance.md, and 8192 rows
 * are 0.16 ms (planar) to 0.3 ms (3-D) of one thread's work. */
#define FLEXJAC_MIN_ROWS_PER_WORKER 8192
#define FLEXJAC_MAX_WORKERS 64

/* The ranges of n rows for `workers` threads: returns their count and fills start[0..count]
 * (range k is [start[k], start[k + 1]), start[count] = n); whole chunks of `chunk` rows but the
 * last, at least FLEXJAC_MIN_ROWS_PER_WORKER rows each (fewer rows, fewer ranges; at least 1). */
static long flexjac_split_rows(long n, long workers, long chunk, long start[FLEXJAC_MAX_WORKERS + 1]) {
    if (workers > n / FLEXJAC_MIN_ROWS_PER_WORKER) workers = n / FLEXJAC_MIN_ROWS_PER_WORKER;
    if (workers > FLEXJAC_MAX_WORKERS) workers = FLEXJAC_MAX_WORKERS;
    if (workers < 1) workers = 1;
    const long per = (n / workers + chunk - 1) / chunk * chunk;
    start[0] = 0;
    for (long k = 1; k < workers; ++k) start[k] = start[k - 1] + per < n ? start[k - 1] + per : n;
    start[workers] = n;
    return workers;
}

/* fn(item k) for k < count, the items `size` bytes apart from `items`: item 0 on the calling
 * thread, every other on a thread of its own, or on the caller's where one cannot be started. */
static void flexjac_run_threads(void *(*fn)(void *), void *items, size_t size, long count) {
    pthread_t threads[FLEXJAC_MAX_WORKERS];
    int started[FLEXJAC_MAX_WORKERS];
    char *base = (char *)items;
    for (long k = 1; k < count; ++k)
        started[k] = pthread_create(&threads[k], NULL, fn, base + (size_t)k * size) == 0;
    fn(base);
    for (long k = 1; k < count; ++k) {
        if (started[k])
            pthread_join(threads[k], NULL);
        else
            fn(base + (size_t)k * size);
    }
}

#endif
