/* flexjac._threed: the CPython binding of the 3-D artifact (generated/threed/c).
 *
 * One translation unit with CasADi's C of the 3-D functions and the generated C API
 * (flexjac_threed_api.c: the checked pipeline with the decisions of
 * flexjac_threed_decide.h); the SIMD loop (flexjac_threed_batch.c) is compiled apart, once per
 * CPU level (setup.py), with suffixed symbols, and picked when the module loads.
 * No mutable global state besides the kernel pointers set once at import (and each public()
 * function's state, set when it is made); batch calls of 32 rows or more release the GIL
 * (flexjac_gil.h).  No decision is made here: codes come from the generated C.
 *
 *   jacobian(wrist, tip, length, bending_tol, block) -> (3, 3) ndarray, or the int path code /
 *       refusal when the block is not usable, or None for input this fast path does not take
 *       (anything but two 7-vectors: float64 1-D arrays, lists or tuples of floats).
 *   public(name, python_impl, bending_tol, block, module, doc[, extra]) -> a builtin function:
 *       a public function whose common call (three positional arguments, with port_hint,
 *       bending_tol and, for flexion_jacobian_3d, return_info) runs in C, every other call the
 *       Python implementation's (flexjac.threed).
 *   layout(cls, names) -> the slots layout FlexionInfo3D and Estimate3D are made with
 *       (csrc/flexjac_slots.h).
 *   pipeline(wrist, tip, length, port_hint, sign_hint, bending_tol, width[, workers[, out]])
 *       -> (out, codes): wrist, tip float64 C-contiguous (N, 7); port_hint None or (N or 1, 3);
 *       sign_hint None or (3,); out (N, width) = the first `width` outputs of the pipeline's
 *       layout (9: J only), codes int32 (N,); workers >= 1 threads (default 1), fewer where
 *       the rows are few (flexjac_threed_workers.h); out: None (a new array) or a caller's
 *       float64 C-contiguous writeable array of N * width values, filled and returned (the
 *       caller has checked that it overlaps no input); keep: None or a float64 C-contiguous
 *       writeable (2, N, 7) array that receives copies of wrist and tip, made in the same pass.
 *   evaluate(index, inputs, out): out[i] = function index of the table on row i of inputs
 *       (float64 C-contiguous (N or 1, width) each), for the forward model and the lever.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "flexjac_gil.h" /* FLEXJAC_BEGIN_ROWS: the GIL released for long loops only */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include "flexjac_slots.h" /* layout: FlexionInfo3D and Estimate3D made in C */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flexjac_threed.h"
#include "flexjac_threed.c"
#include "flexjac_threed_api.c"
#include "flexjac_threed_batch.h"

#include "flexjac_module.h" /* CAT, STR, module_create */
#include "flexjac_args.h"   /* is_f64_2d, arg_count */
#define FLEXJAC_TABLE_LIST flexjac_threed_FUNCTION_LIST
#include "flexjac_table.h" /* TABLE: the generated functions; table_inputs, table_rows */
#ifndef FLEXJAC_THREED_SOURCE_HASH
#define FLEXJAC_THREED_SOURCE_HASH ""
#endif
#ifndef FLEXJAC_THREED_API_HASH
#define FLEXJAC_THREED_API_HASH ""
#endif
#ifndef FLEXJAC_THREED_BATCH_HASH
#define FLEXJAC_THREED_BATCH_HASH ""
#endif

typedef void kernel_fn(long, const double *, const double *, double, const double *, double,
                       double *, int *);
/* Which copy of the loop runs (flexjac_variant.h), as in flexjac._batch and flexjac._wrench_fast;
 * without a loop built ("none", or FLEXJAC_SIMD=none) every row takes the checked scalar path. */
#define VARIANT_A flexjac_threed_batch
#define VARIANT_A_T kernel_fn
#define VARIANT_B flexjac_threed_batch_j
#define VARIANT_B_T kernel_fn
#define VARIANT_NONE "none"
#include "flexjac_variant.h" /* choose_variant */

/* Set once at module initialization, read-only afterwards (NULL: no SIMD loop built). */
static kernel_fn *KERNEL_FULL, *KERNEL_J;
static const char *VARIANT = "none";
static int AVX2_TRANSPOSE; /* the batch's chunk transposes with AVX2 (set with the variant) */


/* An n-vector argument of the fast paths: a float64 (n,) array (C-contiguous, native order) or a
 * list / tuple of n real numbers (is_real_number); 1 with v filled, 0 when the fast path does not
 * take it (no exception set: the Python implementation checks and words it). */
static int vector_n(PyObject *o, int n, double *v) {
    if (PyArray_Check(o)) {
        PyArrayObject *a = (PyArrayObject *)o;
        if (PyArray_NDIM(a) != 1 || PyArray_DIMS(a)[0] != n || PyArray_TYPE(a) != NPY_DOUBLE ||
            !PyArray_ISCARRAY_RO(a) || !PyArray_ISNOTSWAPPED(a))
            return 0;
        memcpy(v, PyArray_DATA(a), (size_t)n * sizeof(double));
        return 1;
    }
    if ((PyList_Check(o) || PyTuple_Check(o)) && PySequence_Fast_GET_SIZE(o) == n) {
        PyObject **items = PySequence_Fast_ITEMS(o);
        for (int k = 0; k < n; ++k) {
            if (!is_real_number(items[k])) return 0;
            v[k] = PyFloat_AsDouble(items[k]);
            if (v[k] == -1.0 && PyErr_Occurred()) {
                PyErr_Clear();
                return 0;
            }
        }
        return 1;
    }
    return 0;
}

/* A pose (finiteness and the quaternion's norm are the generated C's checks). */
static int pose7(PyObject *o, double v[7]) { return vector_n(o, 7, v); }

/* One configuration's arguments as the fast paths take them: two 7-vectors (pose7) and a
 * length that is a Python float or int; 1 with w, t, *length filled, else 0 (no exception set:
 * the Python implementation then checks and words them). */
static int one_configuration(PyObject *wo, PyObject *to, PyObject *lo, double w[7], double t[7],
                             double *length) {
    if (!pose7(wo, w) || !pose7(to, t) || !is_real_number(lo)) return 0;
    *length = PyFloat_AsDouble(lo);
    if (*length == -1.0 && PyErr_Occurred()) { /* an int too large for a double */
        PyErr_Clear();
        return 0;
    }
    return 1;
}

static int run_batch(long n, const double *w, const double *t, double length, const double *ph,
                     long ph_stride, const double *sh, double tol, long width, double *out,
                     int *codes);

/* The fast path of one configuration: a new (3, 3) ndarray (the 9 outputs at `block`), or NULL
 * with *code = the path code / refusal when the block is not usable, or *code = NOT_TAKEN for
 * input this path does not take; NULL with an exception only when allocation fails.  The row is
 * computed as a batch of one computes it (run_batch: the SIMD loop's row, the checked entry
 * point for a row it flags), so that one pose and a batch of one agree to the bit. */
#define NOT_TAKEN 1000
static PyObject *fast_jacobian(PyObject *wo, PyObject *to, PyObject *lo, double tol, long block,
                               int *code) {
    double w[7], t[7], out[FLEXJAC_THREED_N_OUT], length;
    *code = NOT_TAKEN;
    if (!one_configuration(wo, to, lo, w, t, &length)) return NULL;
    if (run_batch(1, w, t, length, NULL, 0, NULL, tol, block + 9, out, code))
        return PyErr_NoMemory();
    if (*code < 0 || !flexjac_threed_path_valid(*code)) return NULL;
    npy_intp dims[2] = {3, 3};
    PyObject *J = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
    if (J) memcpy(PyArray_DATA((PyArrayObject *)J), out + block, 9 * sizeof(double));
    return J;
}

static int block_ok(long block) {
    if (block < 0 || block > FLEXJAC_THREED_OUT_ESTIMATE - 9) {
        PyErr_SetString(PyExc_ValueError, "jacobian: block offset out of range");
        return 0;
    }
    return 1;
}

static PyObject *py_jacobian(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (arg_count(nargs, 5, 5, "jacobian(wrist, tip, length, bending_tol, block)")) return NULL;
    if (!is_real_number(args[3])) Py_RETURN_NONE; /* a bool or anything else: the Python checks */
    double tol = PyFloat_AsDouble(args[3]);
    long block = PyLong_AsLong(args[4]);
    if (PyErr_Occurred()) {
        PyErr_Clear();
        Py_RETURN_NONE;
    }
    if (!block_ok(block)) return NULL;
    int code;
    PyObject *J = fast_jacobian(args[0], args[1], args[2], tol, block, &code);
    if (J || PyErr_Occurred()) return J;
    if (code == NOT_TAKEN) Py_RETURN_NONE;
    return PyLong_FromLong(code);
}

#define PUBLIC_STATE_MODULE "flexjac._threed.entry"
#include "flexjac_public.h" /* py_public */

/* flexion_jacobian_3d(wrist, tip, length, return_info=True[, port_hint]) for one configuration: (J,
 * FlexionInfo3D) as the Python implementation makes them, or NULL without an exception for
 * what it answers itself (a refusal, which it words; input the fast path does not take; an
 * `extra` that is not this entry's).  extra = (FlexionInfo3D's layout (path_code, valid,
 * estimate), Estimate3D's layout (its row fields in the order of `columns`, then path_code,
 * valid), columns: int32 pairs (column of the pipeline row, width 1 or 3), one per row field:
 * flexjac.threed._EST_FIELDS, the table its Python _estimate reads too). */
#define EST_ROW_FIELDS 11
static PyObject *fast_info(PyObject *const *args, PyObject *extra, double tol, const double *hint) {
    if (!PyTuple_Check(extra) || PyTuple_GET_SIZE(extra) != 3) return NULL;
    const flexjac_layout *info_l = layout_of(PyTuple_GET_ITEM(extra, 0), 3);
    const flexjac_layout *est_l = info_l ? layout_of(PyTuple_GET_ITEM(extra, 1), EST_ROW_FIELDS + 2) : NULL;
    PyObject *columns = PyTuple_GET_ITEM(extra, 2);
    if (!est_l || !PyBytes_CheckExact(columns) ||
        PyBytes_GET_SIZE(columns) != (Py_ssize_t)(2 * EST_ROW_FIELDS * sizeof(int))) {
        PyErr_Clear();
        return NULL;
    }
    int col[2 * EST_ROW_FIELDS];
    memcpy(col, PyBytes_AS_STRING(columns), sizeof(col));
    for (int f = 0; f < EST_ROW_FIELDS; ++f)
        if (col[2 * f] < 0 || (col[2 * f + 1] != 1 && col[2 * f + 1] != 3) ||
            col[2 * f] + col[2 * f + 1] > FLEXJAC_THREED_N_OUT)
            return NULL;
    double w[7], t[7], out[FLEXJAC_THREED_N_OUT], length;
    if (!one_configuration(args[0], args[1], args[2], w, t, &length)) return NULL;
    /* the row as the Python implementation computes it (pipeline(), one row: the SIMD loop,
     * the checked entry point for a row it flags), so the two agree to the bit: J and the code
     * from the J run (the plain call's J), the estimate from the full pipeline's run */
    int code, code_full;
    double j[9];
    if (run_batch(1, w, t, length, hint, 0, NULL, tol, 9, j, &code) ||
        run_batch(1, w, t, length, hint, 0, NULL, tol, FLEXJAC_THREED_N_OUT, out, &code_full))
        return PyErr_NoMemory();
    (void)code_full; /* the same checks refuse the same input; the info's code is the J run's */
    if (code < 0) return NULL; /* refused: the Python implementation's error names the input */
    /* the rows without a Jacobian (codes 4-11) carry NaN blocks from the generated C */
    npy_intp d3 = 3, d33[2] = {3, 3};
    PyObject *ev[EST_ROW_FIELDS + 2];
    for (int f = 0; f < EST_ROW_FIELDS; ++f)
        ev[f] = col[2 * f + 1] == 1 ? result_float64(out[col[2 * f]]) : result_array(1, &d3, out + col[2 * f]);
    PyObject *code64 = PyArrayScalar_New(Int64); /* codes.astype(int)[0] */
    if (code64) PyArrayScalar_ASSIGN(code64, Int64, code);
    ev[EST_ROW_FIELDS] = code64;
    ev[EST_ROW_FIELDS + 1] = Py_NewRef(code == 0 ? PyArrayScalar_True : PyArrayScalar_False);
    PyObject *iv[3] = {PyLong_FromLong(code), Py_NewRef(flexjac_threed_path_valid(code) ? Py_True : Py_False),
                       layout_make(est_l, ev)};
    PyObject *info = layout_make(info_l, iv);
    PyObject *J = info ? result_array(2, d33, j) : NULL;
    PyObject *pair = J ? PyTuple_Pack(2, J, info) : NULL;
    Py_XDECREF(J);
    Py_XDECREF(info);
    return pair;
}

/* One configuration with a port_hint: the J / W block as the Python implementation computes it
 * (pipeline(), one row of `block + 9` outputs: the SIMD loop, the checked entry point with the
 * hint for a row it flags, e.g. a straight shaft's lever), or NULL without an exception where
 * the Python implementation answers (no Jacobian: its FlexionError; a refusal: its ValueError). */
static PyObject *fast_hinted(PyObject *const *args, double tol, long block, const double *hint) {
    double w[7], t[7], out[FLEXJAC_THREED_N_OUT], length;
    if (!one_configuration(args[0], args[1], args[2], w, t, &length)) return NULL;
    int code;
    if (run_batch(1, w, t, length, hint, 0, NULL, tol, block + 9, out, &code)) return PyErr_NoMemory();
    if (code < 0 || !flexjac_threed_path_valid(code)) return NULL;
    npy_intp d33[2] = {3, 3};
    return result_array(2, d33, out + block);
}

/* A port_hint the C path takes: a 3-vector (vector_n), all finite (the Python implementation
 * words a non-finite one). */
static int hint3(PyObject *o, double v[3]) {
    return vector_n(o, 3, v) && isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* public()'s common call: the fast path at the function's block, with at most the keywords
 * port_hint and bending_tol, and for flexion_jacobian_3d (block J, with its `extra`)
 * return_info=True/False.  NULL without an exception: the Python implementation answers, as for
 * every other keyword or value and every configuration the fast path declines. */
static const char *const FAST_KEYWORDS[3] = {"return_info", "port_hint", "bending_tol"};

static PyObject *public_fast(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                             const entry_state *s) {
    if (nargs != 3) return NULL;
    double tol = s->tol, hint[3];
    const double *h = NULL;
    PyObject *kw[3] = {NULL, Py_None, NULL}; /* return_info, port_hint, bending_tol */
    /* other keywords and values: the Python implementation's (its keywords, checks, TypeError) */
    if (read_keywords(kwnames, args + 3, FAST_KEYWORDS, 3, kw)) return NULL;
    if (kw[0] && !(s->block == FLEXJAC_THREED_OUT_J && (kw[0] == Py_True || kw[0] == Py_False)))
        return NULL;
    const int info = kw[0] == Py_True;
    if (kw[1] != Py_None) {
        if (!hint3(kw[1], hint)) return NULL;
        h = hint;
    }
    if (kw[2]) {
        if (!PyFloat_CheckExact(kw[2]) || !(PyFloat_AS_DOUBLE(kw[2]) >= 0.0) ||
            !isfinite(PyFloat_AS_DOUBLE(kw[2])))
            return NULL;
        tol = PyFloat_AS_DOUBLE(kw[2]);
    }
    if (info) return fast_info(args, s->extra, tol, h);
    if (h) return fast_hinted(args, tol, s->block, h);
    int code;
    return fast_jacobian(args[0], args[1], args[2], tol, s->block, &code);
}

static int public_block_ok(long block) { return block_ok(block); }

#include "flexjac_threed_chunks.h" /* CHUNK, load_chunk, store_chunk, the AVX2 transposes */

/* Rows [0, n) through the SIMD loop in chunks (transposed to structure of arrays and back);
 * rows it flags (and every row when there is no loop, or length / bending_tol are refused) go
 * through the checked scalar entry point, with the port_hint.  keep_w, keep_t: NULL, or (n, 7)
 * buffers that receive a copy of the poses, each chunk's while it is in cache (return_info's
 * inputs of the estimate made later: one more write of the poses, not another read). */
static int run_rows(long n, const double *w, const double *t, double length, const double *ph,
                    long ph_stride, const double *sh, double tol, long width, double *out,
                    int *codes, double *keep_w, double *keep_t) {
    static const double up[3] = {0.0, 0.0, 1.0};
    int j_only = width <= 9;
    kernel_fn *kernel = j_only ? KERNEL_J : KERNEL_FULL;
    long kw = j_only ? 9 : FLEXJAC_THREED_N_OUT;
    double row[FLEXJAC_THREED_N_OUT];
    const int checked_only = !kernel || !(length > 0.0) || !(tol >= 0.0) || !isfinite(length) ||
                             !isfinite(tol);
    if (keep_w && n > 0 && (checked_only || n == 1)) { /* the paths below without chunks */
        memcpy(keep_w, w, (size_t)n * 7 * sizeof(double));
        memcpy(keep_t, t, (size_t)n * 7 * sizeof(double));
    }
    if (checked_only) {
        for (long i = 0; i < n; ++i) {
            codes[i] = flexjac_threed_flexion_jacobian(w + 7 * i, t + 7 * i, length,
                                                       ph ? ph + ph_stride * i : NULL, sh, tol, row);
            memcpy(out + width * i, row, width * sizeof(double));
        }
        return 0;
    }
    if (n == 1) { /* one row is its own structure of arrays (stride 1): no chunk buffers */
        double so1[FLEXJAC_THREED_N_OUT];
        int kc1;
        kernel(1, w, t, length, sh ? sh : up, tol, so1, &kc1);
        if (kc1 == 0) {
            codes[0] = 0;
            memcpy(out, so1, width * sizeof(double));
        } else {
            codes[0] = flexjac_threed_flexion_jacobian(w, t, length, ph, sh, tol, row);
            memcpy(out, row, width * sizeof(double));
        }
        return 0;
    }
    double *buf = malloc(sizeof(double) * (size_t)CHUNK * (14 + kw));
    int *kc = malloc(sizeof(int) * CHUNK);
    if (!buf || !kc) {
        free(buf);
        free(kc);
        return -1;
    }
    double *sw = buf, *st = buf + 7 * CHUNK, *so = buf + 14 * CHUNK;
    for (long i0 = 0; i0 < n; i0 += CHUNK) {
        long m = n - i0 < CHUNK ? n - i0 : CHUNK;
        if (keep_w) {
            memcpy(keep_w + 7 * i0, w + 7 * i0, (size_t)m * 7 * sizeof(double));
            memcpy(keep_t + 7 * i0, t + 7 * i0, (size_t)m * 7 * sizeof(double));
        }
#ifdef HAVE_AVX2_TRANSPOSE
        if (AVX2_TRANSPOSE) {
            load_pose_avx2(w + 7 * i0, m, sw);
            load_pose_avx2(t + 7 * i0, m, st);
        } else
#endif
            load_chunk(w, t, i0, m, sw, st);
        kernel(m, sw, st, length, sh ? sh : up, tol, so, kc);
#ifdef HAVE_AVX2_TRANSPOSE
        if (AVX2_TRANSPOSE && width == 9 && j_only)
            store_j_avx2(so, m, out + 9 * i0);
        else
#endif
            store_chunk(so, kc, m, width, out + width * i0);
        for (long r = 0; r < m; ++r) {
            long i = i0 + r;
            if (kc[r] == 0) {
                codes[i] = 0;
            } else {
                codes[i] = flexjac_threed_flexion_jacobian(w + 7 * i, t + 7 * i, length,
                                                           ph ? ph + ph_stride * i : NULL, sh, tol, row);
                memcpy(out + width * i, row, width * sizeof(double));
            }
        }
    }
    free(buf);
    free(kc);
    return 0;
}

/* run_rows without the copies: every single row, and a batch without return_info. */
static int run_batch(long n, const double *w, const double *t, double length, const double *ph,
                     long ph_stride, const double *sh, double tol, long width, double *out,
                     int *codes) {
    return run_rows(n, w, t, length, ph, ph_stride, sh, tol, width, out, codes, NULL, NULL);
}

#include "flexjac_threed_workers.h" /* run_workers */

static PyObject *py_pipeline(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (nargs < 7 || nargs > 10) {
        PyErr_SetString(PyExc_TypeError, "pipeline(wrist, tip, length, port_hint, sign_hint, "
                                         "bending_tol, width[, workers[, out[, keep]]])");
        return NULL;
    }
    if (!is_f64_2d(args[0], 7) || !is_f64_2d(args[1], 7) ||
        PyArray_DIMS((PyArrayObject *)args[0])[0] != PyArray_DIMS((PyArrayObject *)args[1])[0]) {
        PyErr_SetString(PyExc_TypeError, "pipeline: wrist and tip must be float64 C-contiguous (N, 7)");
        return NULL;
    }
    npy_intp n = PyArray_DIMS((PyArrayObject *)args[0])[0];
    const double *ph = NULL, *sh = NULL;
    long ph_stride = 0;
    if (args[3] != Py_None) {
        if (!is_f64_2d(args[3], 3) || (PyArray_DIMS((PyArrayObject *)args[3])[0] != n &&
                                       PyArray_DIMS((PyArrayObject *)args[3])[0] != 1)) {
            PyErr_SetString(PyExc_TypeError, "pipeline: port_hint must be float64 (N or 1, 3)");
            return NULL;
        }
        ph = PyArray_DATA((PyArrayObject *)args[3]);
        ph_stride = PyArray_DIMS((PyArrayObject *)args[3])[0] == 1 ? 0 : 3;
    }
    if (args[4] != Py_None) {
        if (!PyArray_Check(args[4]) || PyArray_TYPE((PyArrayObject *)args[4]) != NPY_DOUBLE ||
            PyArray_SIZE((PyArrayObject *)args[4]) != 3 || !PyArray_ISCARRAY_RO((PyArrayObject *)args[4])) {
            PyErr_SetString(PyExc_TypeError, "pipeline: sign_hint must be float64 (3,)");
            return NULL;
        }
        sh = PyArray_DATA((PyArrayObject *)args[4]);
    }
    double length = PyFloat_AsDouble(args[2]), tol = PyFloat_AsDouble(args[5]);
    long width = PyLong_AsLong(args[6]), workers = nargs >= 8 ? PyLong_AsLong(args[7]) : 1;
    if (PyErr_Occurred()) return NULL;
    if (width < 1 || width > FLEXJAC_THREED_N_OUT || workers < 1) {
        PyErr_SetString(PyExc_ValueError, "pipeline: width or workers out of range");
        return NULL;
    }
    npy_intp dims[2] = {n, width};
    PyObject *out, *given = nargs >= 9 ? args[8] : Py_None, *keep = nargs == 10 ? args[9] : Py_None;
    double *keep_w = NULL, *keep_t = NULL;
    if (keep != Py_None) { /* (2, N, 7): the copy of the poses return_info's estimate reads later */
        PyArrayObject *k = (PyArrayObject *)keep;
        if (!PyArray_Check(keep) || PyArray_TYPE(k) != NPY_DOUBLE || !PyArray_ISCARRAY(k) ||
            !PyArray_ISNOTSWAPPED(k) || PyArray_SIZE(k) != 2 * n * 7) {
            PyErr_SetString(PyExc_TypeError, "pipeline: keep must be a writeable float64 C-contiguous "
                                             "array of 2 * N * 7 values");
            return NULL;
        }
        keep_w = PyArray_DATA(k), keep_t = keep_w + 7 * n;
    }
    if (given != Py_None) { /* the caller's buffer: no allocation, no first-touch page faults */
        PyArrayObject *a = (PyArrayObject *)given;
        if (!PyArray_Check(given) || PyArray_TYPE(a) != NPY_DOUBLE || !PyArray_ISCARRAY(a) ||
            !PyArray_ISNOTSWAPPED(a) || PyArray_SIZE(a) != n * width) {
            PyErr_SetString(PyExc_TypeError, "pipeline: out must be a writeable float64 C-contiguous "
                                             "array of N * width values");
            return NULL;
        }
        Py_INCREF(given);
        out = given;
    } else {
        out = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
    }
    PyObject *codes = PyArray_SimpleNew(1, dims, NPY_INT32);
    if (!out || !codes) {
        Py_XDECREF(out);
        Py_XDECREF(codes);
        return NULL;
    }
    const double *w = PyArray_DATA((PyArrayObject *)args[0]), *t = PyArray_DATA((PyArrayObject *)args[1]);
    double *o = PyArray_DATA((PyArrayObject *)out);
    int *c = PyArray_DATA((PyArrayObject *)codes), rc;
    FLEXJAC_BEGIN_ROWS(n)
    rc = run_workers((long)n, w, t, length, ph, ph_stride, sh, tol, width, o, c, workers, keep_w,
                     keep_t);
    FLEXJAC_END_ROWS
    if (rc) {
        Py_DECREF(out);
        Py_DECREF(codes);
        return PyErr_NoMemory();
    }
    return Py_BuildValue("(NN)", out, codes);
}

static PyObject *py_evaluate(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (arg_count(nargs, 3, 3, "evaluate(index, inputs, out)")) return NULL;
    long idx = PyLong_AsLong(args[0]);
    if (PyErr_Occurred()) return NULL;
    if (idx < 0 || idx >= N_TABLE) {
        PyErr_SetString(PyExc_IndexError, "evaluate: no such function");
        return NULL;
    }
    const entry_t *e = &TABLE[idx];
    Py_ssize_t n_in = (Py_ssize_t)e->n_in();
    casadi_int n_out = e->sparsity_out(0)[0];
    if (!PyTuple_Check(args[1]) || PyTuple_GET_SIZE(args[1]) != n_in || n_in > MAX_IN ||
        !is_f64_2d(args[2], n_out)) {
        PyErr_Format(PyExc_TypeError, "%s: expected a tuple of %zd arrays and a float64 (N, %lld) output",
                     e->name, n_in, (long long)n_out);
        return NULL;
    }
    npy_intp n = PyArray_DIMS((PyArrayObject *)args[2])[0];
    const double *base[MAX_IN];
    npy_intp stride[MAX_IN];
    if (table_inputs(e, args[1], n_in, n, base, stride)) return NULL;
    table_rows(e, n_in, base, stride, PyArray_DATA((PyArrayObject *)args[2]), n_out, n);
    Py_RETURN_NONE;
}

/* The SIMD loop alone on n rows, without the recheck (tests): kernel(wrist, tip, length,
 * sign_hint (3,), bending_tol, full) -> (out (n, 67 or 9), loop codes (n,)); None without a loop. */
static PyObject *py_kernel(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (nargs != 6 || !is_f64_2d(args[0], 7) || !is_f64_2d(args[1], 7) ||
        PyArray_DIMS((PyArrayObject *)args[0])[0] != PyArray_DIMS((PyArrayObject *)args[1])[0] ||
        !PyArray_Check(args[3]) || PyArray_TYPE((PyArrayObject *)args[3]) != NPY_DOUBLE ||
        PyArray_SIZE((PyArrayObject *)args[3]) != 3 || !PyArray_ISCARRAY_RO((PyArrayObject *)args[3])) {
        PyErr_SetString(PyExc_TypeError, "kernel(wrist (N, 7), tip (N, 7), length, sign_hint (3,), "
                                         "bending_tol, full)");
        return NULL;
    }
    double length = PyFloat_AsDouble(args[2]), tol = PyFloat_AsDouble(args[4]);
    int full = PyObject_IsTrue(args[5]);
    if (PyErr_Occurred()) return NULL;
    kernel_fn *kernel = full ? KERNEL_FULL : KERNEL_J;
    if (!kernel) Py_RETURN_NONE;
    npy_intp n = PyArray_DIMS((PyArrayObject *)args[0])[0];
    long kw = full ? FLEXJAC_THREED_N_OUT : 9;
    double *buf = malloc(sizeof(double) * (size_t)(n ? n : 1) * (14 + kw));
    npy_intp dims[2] = {n, kw};
    PyObject *out = PyArray_SimpleNew(2, dims, NPY_DOUBLE), *codes = PyArray_SimpleNew(1, dims, NPY_INT32);
    if (!buf || !out || !codes) {
        free(buf);
        Py_XDECREF(out);
        Py_XDECREF(codes);
        return PyErr_NoMemory();
    }
    const double *w = PyArray_DATA((PyArrayObject *)args[0]), *t = PyArray_DATA((PyArrayObject *)args[1]);
    double *sw = buf, *st = buf + 7 * n, *so = buf + 14 * n, *o = PyArray_DATA((PyArrayObject *)out);
    /* the batch's own (de)interleaving routines, so that this test entry covers them too */
#ifdef HAVE_AVX2_TRANSPOSE
    if (AVX2_TRANSPOSE) {
        load_pose_avx2(w, (long)n, sw);
        load_pose_avx2(t, (long)n, st);
    } else
#endif
        load_chunk(w, t, 0, (long)n, sw, st);
    kernel((long)n, sw, st, length, PyArray_DATA((PyArrayObject *)args[3]), tol, so,
           PyArray_DATA((PyArrayObject *)codes));
#ifdef HAVE_AVX2_TRANSPOSE
    if (AVX2_TRANSPOSE && kw == 9)
        store_j_avx2(so, (long)n, o);
    else
#endif
        for (npy_intp r = 0; r < n; ++r)
            for (long k = 0; k < kw; ++k) o[kw * r + k] = so[k * n + r];
    free(buf);
    return Py_BuildValue("(NN)", out, codes);
}

static PyObject *py_functions(PyObject *self, PyObject *unused) {
    (void)self, (void)unused;
    PyObject *list = PyList_New(N_TABLE);
    for (long i = 0; i < N_TABLE; ++i)
        PyList_SET_ITEM(list, i, PyUnicode_FromString(TABLE[i].name));
    return list;
}

static PyObject *py_reason(PyObject *self, PyObject *arg) {
    (void)self;
    long code = PyLong_AsLong(arg);
    if (PyErr_Occurred()) return NULL;
    return PyUnicode_FromString(flexjac_threed_status_reason((int)code));
}

static PyMethodDef METHODS[] = {
    FASTCALL("jacobian", py_jacobian, "one configuration, fast"),
    FASTCALL("public", py_public, "a public function as a C callable: the common call in C, the rest "
                                  "the Python implementation's"),
    FASTCALL("pipeline", py_pipeline, "N configurations"),
    FASTCALL("evaluate", py_evaluate, "a generated function on rows"),
    FASTCALL("kernel", py_kernel, "the SIMD loop alone (tests)"),
    {"functions", py_functions, METH_NOARGS, "the function table's names (symbols)"},
    {"reason", py_reason, METH_O, "the sentence of a path code or refusal (generated C)"},
    LAYOUT_METHOD,
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, "_threed", NULL, -1, METHODS};

PyMODINIT_FUNC PyInit__threed(void) {
    import_array();
    const variant_t *v = choose_variant();
    if (!v) return NULL;
    KERNEL_FULL = v->a, KERNEL_J = v->b, VARIANT = v->name;
    AVX2_TRANSPOSE = !strcmp(VARIANT, "avx2") || !strcmp(VARIANT, "avx512");
    return module_create(&MODULE, (module_constant[]){{"source_hash", FLEXJAC_THREED_SOURCE_HASH},
                                                      {"api_hash", FLEXJAC_THREED_API_HASH},
                                                      {"batch_hash", FLEXJAC_THREED_BATCH_HASH},
                                                      {"variant", VARIANT},
                                                      {"n_out", NULL, FLEXJAC_THREED_N_OUT},
                                                      {"n_estimate", NULL, FLEXJAC_THREED_N_ESTIMATE},
                                                      {NULL}});
}
