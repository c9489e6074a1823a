/* flexjac's batch runtime: a CPython binding over generated/c/flexjac_batch.c, the
 * structure-of-arrays loop of the paper's pipeline that gcc vectorizes.
 *
 * Built by flexjac/_runtime/batch_build.py as two objects linked into one extension:
 *   - the generated loop, compiled with -O3 -ffast-math -fopenmp -march=native (libmvec);
 *   - this file, compiled WITHOUT -ffast-math, so that its checks of the inputs
 *     (finite values, wrist and tip apart) mean what they say.  -ffast-math assumes
 *     that no value is NaN or Inf; the loop is therefore only given inputs checked here.
 *   -DFLEXJAC_BATCH_H="path/to/generated/c/flexjac_batch.h"
 *   -DFLEXJAC_BATCH_MODULE=_flexjac_batch_<hash>        (module name, unique per build)
 *   -DFLEXJAC_BATCH_SOURCE_HASH="sha256 of the generated loop" (checked against the manifest)
 *   -DFLEXJAC_BATCH_FLAGS="the loop's compiler flags"   (reported by the module)
 *
 * The (N, 3) pose arrays are deinterleaved chunk by chunk (CHUNK rows, which stay in
 * L1/L2) into stack scratch, the loop runs on the chunk, and the results are
 * interleaved into the (N, 2, 2) output (a new array, or the caller's).  No mutable global
 * state: re-entrant, and the GIL is released for the whole batch, which may be split into
 * contiguous ranges over several threads (flexjac_batch_workers.h).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifdef FLEXJAC_BATCH_H
#include FLEXJAC_BATCH_H
#else
#include "flexjac_batch.h"
#endif

#include "flexjac_module.h" /* CAT, STR, module_create */
#include "flexjac_args.h"   /* is_f64_c, arg_count */

/* Which copy of the loop runs (flexjac_variant.h): built by setup.py, one per CPU level, the
 * best one the CPU supports chosen once, when the module loads ($FLEXJAC_SIMD names one to
 * force it); built on first use (flexjac/_runtime/batch_build.py, -march=native), one copy under the
 * plain names. */
#define VARIANT_A flexjac_batch_flexion_jacobian
#define VARIANT_A_T flexjac_batch_flexion_jacobian_fn
#define VARIANT_B flexjac_batch_flexion_jacobian_info
#define VARIANT_B_T flexjac_batch_flexion_jacobian_info_fn
#define VARIANT_PLAIN
#include "flexjac_variant.h" /* choose_variant */

/* The rows loop of the same copy (flexjac_batch_flexion_jacobian_rows: the first loop reading
 * pose rows and writing J rows itself), found by the copy's name. */
#define ROWS flexjac_batch_flexion_jacobian_rows
typedef flexjac_batch_flexion_jacobian_rows_fn rows_fn;
#if defined(FLEXJAC_VARIANTS)
#define X(v) extern rows_fn VARIANT_SYM(ROWS, v);
FLEXJAC_VARIANTS
#undef X
static rows_fn *rows_of(const char *name) {
#define X(v) if (!strcmp(name, #v)) return VARIANT_SYM(ROWS, v);
    FLEXJAC_VARIANTS
#undef X
    return NULL;
}
#else
static rows_fn *rows_of(const char *name) { (void)name; return ROWS; }
#endif

/* Set once at module initialization, read-only afterwards (the copy's first loop, on one array
 * per coordinate, is for C callers: this binding runs its rows loop instead). */
static flexjac_batch_flexion_jacobian_info_fn *INFO_FN;
static rows_fn *ROWS_FN;
static const char *VARIANT = "native";


#ifndef CHUNK
#define CHUNK 512
#endif
#define N_EST FLEXJAC_BATCH_N_ESTIMATE
#define EXP_MASK 0x7ff0000000000000ULL

/* rows of a float64 (N, width) array whose rows are `*stride` doubles apart and whose
 * columns are adjacent (C-contiguous, or a column slice of a wider log such as M[:, :3]),
 * aligned and native; else 0 (the caller converts and retries) */
static Py_ssize_t rows_2d(PyObject *o, int width, Py_ssize_t *stride) {
    if (!PyArray_Check(o)) return 0;
    PyArrayObject *a = (PyArrayObject *)o;
    if (PyArray_TYPE(a) != NPY_DOUBLE || !PyArray_ISALIGNED(a) || !PyArray_ISNOTSWAPPED(a) ||
        PyArray_NDIM(a) != 2 || PyArray_DIMS(a)[1] != width)
        return 0;
    npy_intp *st = PyArray_STRIDES(a);
    if (st[1] != (npy_intp)sizeof(double) || st[0] < (npy_intp)(width * sizeof(double)) ||
        st[0] % (npy_intp)sizeof(double))
        return 0;
    *stride = st[0] / (npy_intp)sizeof(double);
    return PyArray_DIMS(a)[0];
}

/* a real number, or NAN (and no exception) when it is not one (a bool, a complex: the
 * checked path then refuses it by name) */
static double number(PyObject *o) {
    if (!is_real_number(o)) return NAN;
    double v = PyFloat_AsDouble(o);
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        return NAN;
    }
    return v;
}

typedef struct {
    Py_ssize_t n, cap;
    npy_intp *rows;
} rowlist;

static int rowlist_push(rowlist *r, npy_intp i) {
    if (r->n == r->cap) {
        Py_ssize_t cap = r->cap ? 2 * r->cap : 64;
        npy_intp *p = (npy_intp *)realloc(r->rows, (size_t)cap * sizeof(npy_intp));
        if (!p) return -1;
        r->rows = p;
        r->cap = cap;
    }
    r->rows[r->n++] = i;
    return 0;
}

#include "flexjac_batch_chunks.h" /* load_chunk, store_chunk: the (de)interleaving */

/* One contiguous range of a batch's rows, [off, off + n), run by one thread: the whole arrays
 * with their strides (the range indexes them at its own rows only), its own scratch and its own
 * list of flagged rows.  A range starts on a multiple of CHUNK, so that its chunks are the
 * chunks a single thread would run: every row is computed by the same code wherever the
 * split puts it. */
typedef struct {
    Py_ssize_t off, n;
    const double *w, *t;
    Py_ssize_t sw, st;
    double length, tol, thr2;
    int *codes;         /* NULL, or int32 (N,) */
    double *est;        /* NULL, or float64 (N, 7) or (N, 2) (port_only) */
    int port_only;
    double *jd;         /* J (N, 2, 2) */
    rowlist flagged;    /* this range's rows whose status is not 0, ascending */
    int refused, nomem; /* a row the loop does not take (the caller runs the checked path) */
} range_t;

/* Ask for the next chunk's poses and J rows while the loop computes this one: the loop is
 * arithmetic, the (de)interleaving waits on memory, and without this the two alternate (perf:
 * the deinterleaving of a 10^6-row batch ran at half the core's stream bandwidth). */
static void prefetch_chunk(const range_t *r, Py_ssize_t off, Py_ssize_t m) {
    const char *w = (const char *)(r->w + r->sw * off), *t = (const char *)(r->t + r->st * off);
    const char *j = (const char *)(r->jd + 4 * off);
    const Py_ssize_t bw = (Py_ssize_t)sizeof(double) * r->sw * m, bt = (Py_ssize_t)sizeof(double) * r->st * m;
    for (Py_ssize_t b = 0; b < bw; b += 64) __builtin_prefetch(w + b, 0, 2);
    for (Py_ssize_t b = 0; b < bt; b += 64) __builtin_prefetch(t + b, 0, 2);
    for (Py_ssize_t b = 0; b < (Py_ssize_t)sizeof(double) * 4 * m; b += 64) __builtin_prefetch(j + b, 1, 2);
}

/* Run the range's rows chunk by chunk: deinterleave, the loop, interleave; rows the loop
 * flags get a NaN J and go on the range's list.  Touches only the range's rows. */
static void run_range(range_t *r) {
    /* scratch on the heap, not the stack: a thread with a small stack must not overflow */
    double (*s)[CHUNK] = (double (*)[CHUNK])malloc(sizeof(double[6 + 4 + N_EST][CHUNK]));
    int *st_local = (int *)malloc(sizeof(int[CHUNK]));
    if (!s || !st_local) {
        free(s);
        free(st_local);
        r->nomem = 1;
        return;
    }
    const Py_ssize_t end = r->off + r->n, est_width = r->port_only ? 2 : N_EST;
    for (Py_ssize_t off = r->off; off < end && !r->refused && !r->nomem; off += CHUNK) {
        const Py_ssize_t m = end - off < CHUNK ? end - off : CHUNK;
        int *st = r->codes ? r->codes + off : st_local;
        double *jo = r->jd + 4 * off;
        if (!r->est) { /* J alone: the rows loop, on the caller's rows, checks included */
            if (ROWS_FN(m, r->w + r->sw * off, r->sw, r->t + r->st * off, r->st, r->length, r->tol,
                        jo, st)) {
                r->refused = 1;
                break;
            }
        } else {
            if (load_chunk(r->w, r->sw, r->t, r->st, off, m, r->thr2, s)) {
                r->refused = 1;
                break;
            }
            if (off + m < end) prefetch_chunk(r, off + m, end - off - m < CHUNK ? end - off - m : CHUNK);
            INFO_FN(m, s[0], s[1], s[2], s[3], s[4], s[5], r->length, r->tol, s[6], s[7], s[8],
                    s[9], s[10], s[11], s[12], s[13], s[14], s[15], s[16], st);
            store_chunk(jo, r->est + est_width * off, r->port_only, m, s);
        }
        int any = 0;
        for (Py_ssize_t k = 0; k < m; ++k) any |= st[k];
        if (any) {
            for (Py_ssize_t k = 0; k < m; ++k) {
                if (st[k] == FLEXJAC_BATCH_FLEXION) continue;
                jo[4 * k] = jo[4 * k + 1] = jo[4 * k + 2] = jo[4 * k + 3] = NAN;
                if (rowlist_push(&r->flagged, off + k)) {
                    r->nomem = 1;
                    break;
                }
            }
        }
    }
    free(s);
    free(st_local);
}

#include "flexjac_batch_workers.h" /* run_workers: the ranges over threads */

/* flexion_jacobian(wrist, tip, length, bending_tol, codes, estimate[, workers, out])
 *     -> (J, flagged) or None
 *
 * wrist, tip: C-contiguous float64 (N, 3), N >= 1.  codes: None or int32 (N,) to receive
 * the loop's status per row; estimate: None or float64 (N, 7) to receive the estimate.
 * workers: the thread count (>= 1; fewer where the rows are too few to be worth a thread);
 * out: None, or a writeable C-contiguous float64 array of N x 4 entries that receives J and
 * is returned as it (no new array).
 * Returns J (N, 2, 2) and the int64 indices of the rows whose status is not 0 (their J
 * is NaN: the caller re-evaluates them with the checked scalar path).  Returns None,
 * having computed nothing usable, for anything it does not take (other types or
 * shapes, a non-finite value, wrist and tip within rounding of coinciding): the
 * caller then runs the checked path, which accepts or rejects with its own messages. */
static PyObject *py_flexion_jacobian(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 6 && nargs != 8) {
        PyErr_SetString(PyExc_TypeError, "flexion_jacobian takes 6 or 8 arguments");
        return NULL;
    }
    Py_ssize_t sw = 0, stt = 0;
    Py_ssize_t n = rows_2d(args[0], 3, &sw);
    if (n < 1 || rows_2d(args[1], 3, &stt) != n) Py_RETURN_NONE;
    const double length = number(args[2]), tol = number(args[3]);
    if (!(length > 0.0) || !isfinite(length) || !(tol >= 0.0) || !isfinite(tol)) Py_RETURN_NONE;
    int *codes = NULL;
    double *est = NULL;
    if (args[4] != Py_None) {
        PyArrayObject *c = (PyArrayObject *)args[4];
        if (!PyArray_Check(args[4]) || PyArray_TYPE(c) != NPY_INT32 || PyArray_SIZE(c) != n ||
            !PyArray_IS_C_CONTIGUOUS(c)) {
            PyErr_SetString(PyExc_TypeError, "codes: expected a contiguous int32 array of N entries");
            return NULL;
        }
        codes = (int *)PyArray_DATA(c);
    }
    int port_only = 0;
    if (args[5] != Py_None) {
        const npy_intp size = is_f64_c(args[5]) ? PyArray_SIZE((PyArrayObject *)args[5]) : -1;
        if (size != N_EST * n && size != 2 * n) {
            PyErr_SetString(PyExc_TypeError, "estimate: expected a contiguous float64 (N, 7) array "
                                             "(or (N, 2): the port position alone)");
            return NULL;
        }
        port_only = size == 2 * n && N_EST * n != 2 * n;
        est = (double *)PyArray_DATA((PyArrayObject *)args[5]);
    }
    long workers = 1;
    PyObject *J = NULL;
    if (nargs == 8) {
        workers = PyLong_AsLong(args[6]);
        if (workers == -1 && PyErr_Occurred()) return NULL;
        if (workers < 1) {
            PyErr_SetString(PyExc_ValueError, "workers: expected a thread count >= 1");
            return NULL;
        }
        if (args[7] != Py_None) {
            PyArrayObject *o = (PyArrayObject *)args[7];
            if (!PyArray_Check(args[7]) || PyArray_TYPE(o) != NPY_DOUBLE || PyArray_SIZE(o) != 4 * n ||
                !PyArray_ISCARRAY(o) || !PyArray_ISNOTSWAPPED(o)) {
                PyErr_SetString(PyExc_TypeError, "out: expected a writeable C-contiguous float64 "
                                                 "array of N x 4 entries");
                return NULL;
            }
            J = args[7];
            Py_INCREF(J);
        }
    }
    if (!J) {
        npy_intp dims[3] = {n, 2, 2};
        J = PyArray_SimpleNew(3, dims, NPY_DOUBLE);
        if (!J) return NULL;
    }
    /* the scalar path refuses hypot(dx, dy) <= 1e-12 L; anything near that goes back to it */
    const double thr = 1e-12 * length * (1.0 + 1e-6);
    range_t whole = {0, n, (const double *)PyArray_DATA((PyArrayObject *)args[0]),
                     (const double *)PyArray_DATA((PyArrayObject *)args[1]), sw, stt, length, tol,
                     thr * thr, codes, est, port_only, (double *)PyArray_DATA((PyArrayObject *)J),
                     {0, 0, NULL}, 0, 0};
    Py_BEGIN_ALLOW_THREADS
    run_workers(&whole, workers);
    Py_END_ALLOW_THREADS
    if (whole.refused || whole.nomem) {
        free(whole.flagged.rows);
        Py_DECREF(J);
        if (whole.nomem) return PyErr_NoMemory();
        Py_RETURN_NONE;
    }
    npy_intp nf = whole.flagged.n;
    PyObject *rows = PyArray_SimpleNew(1, &nf, NPY_INTP);
    if (!rows) {
        free(whole.flagged.rows);
        Py_DECREF(J);
        return NULL;
    }
    if (nf) memcpy(PyArray_DATA((PyArrayObject *)rows), whole.flagged.rows, (size_t)nf * sizeof(npy_intp));
    free(whole.flagged.rows);
    return Py_BuildValue("(NN)", J, rows);
}

static PyMethodDef METHODS[] = {
    FASTCALL("flexion_jacobian", py_flexion_jacobian,
             "flexion_jacobian(wrist, tip, length, bending_tol, codes, estimate[, workers, out]) -> "
             "(J, flagged) or None"),
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, STR(FLEXJAC_BATCH_MODULE), NULL, -1, METHODS};

PyMODINIT_FUNC CAT(PyInit_, FLEXJAC_BATCH_MODULE)(void) {
    import_array();
    const variant_t *v = choose_variant();
    if (!v) return NULL;
    INFO_FN = v->b, VARIANT = v->name, ROWS_FN = rows_of(v->name);
    /* the shuffles of the copy that runs (an AVX-512 loop's CPU has AVX2 too) */
    SHUFFLE_LEVEL = !strcmp(VARIANT, "avx512") || (!strcmp(VARIANT, "native") && cpu_supports("avx512"))
                        ? 2 : !strcmp(VARIANT, "avx2") || (!strcmp(VARIANT, "native") && cpu_supports("avx2"));
    return module_create(&MODULE, (module_constant[]){
        {"source_hash", FLEXJAC_BATCH_SOURCE_HASH}, {"flags", FLEXJAC_BATCH_FLAGS},
        {"chunk", NULL, CHUNK}, {"variant", VARIANT}, {"n_estimate", NULL, N_EST},
        {"FLEXION", NULL, FLEXJAC_BATCH_FLEXION},
        {"NO_PORT_STRAIGHT", NULL, FLEXJAC_BATCH_NO_PORT_STRAIGHT},
        {"NO_PORT_OUTSIDE", NULL, FLEXJAC_BATCH_NO_PORT_OUTSIDE},
        {"NO_PORT_NONFINITE", NULL, FLEXJAC_BATCH_NO_PORT_NONFINITE}, {NULL}});
}
