/* flexjac._wrench_fast: the thin path of flexjac.estimate_from_wrench (pinned wrist) over
 * generated/wrench/c/flexjac_wrench_batch.c (derive/wrench/simd.py).
 *
 * Built by setup.py: the generated file compiled once per CPU level (-O3 -ffast-math -fopenmp
 * -march=..., libmvec) with its two symbols suffixed per variant, this file WITHOUT
 * -ffast-math (its checks of the inputs mean what they say; -ffast-math assumes finite values,
 * so the generated code is only given inputs checked here).  The best variant the CPU supports
 * is chosen once at import ($FLEXJAC_SIMD forces one, as for flexjac._batch).
 *
 * Two METH_FASTCALL functions; each returns None for anything it does not take as is (lists,
 * other dtypes or layouts, non-finite values, a flagged row for the single call), and the caller
 * then runs the checked path, which raises the canonical error or writes the reason:
 *   pinned_one(layout, empty_reason, wrist(3,), wrench(3,), port(2,), length, ei, moment_sd,
 *              moment_sigmas) -> a flexjac.wrench.WrenchEstimate or None (layout: this
 *              module's layout(WrenchEstimate, fields), csrc/flexjac_slots.h)
 *   pinned_batch(wrist(N,3), wrench(N,3), port(2,)|(N,2), length, ei, moment_limit)
 *              -> (J (N,2,2), a, c, F_p, y_a, phi, tip (N,3), f_tip (N,2), f_ax, F_t/EI,
 *                  wrist residual, mz, status (N,) int32) or None: the order of
 *                  derive/wrench/simd.py's GROUPS
 * Invalid rows of a batch carry NaN in J.  No mutable global state after import: re-entrant,
 * the GIL released for the batch loop.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "flexjac_gil.h" /* FLEXJAC_BEGIN_ROWS: the GIL released for long loops only */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <numpy/arrayscalars.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flexjac_decide.h" /* flexjac_is_finite: the kernel's own finiteness test */
#include "flexjac_wrench_batch.h"
#include "flexjac_slots.h" /* layout: WrenchEstimate made in C */
#include "flexjac_module.h" /* module_create */
#include "flexjac_args.h"   /* is_f64_2d, arg_count */

/* Which copy of the loop runs (flexjac_variant.h): chosen once at import, as for flexjac._batch. */
#define VARIANT_A flexjac_wrench_pinned_one
#define VARIANT_A_T flexjac_wrench_pinned_one_fn
#define VARIANT_B flexjac_wrench_pinned_batch
#define VARIANT_B_T flexjac_wrench_pinned_batch_fn
#define VARIANT_PLAIN
#include "flexjac_variant.h" /* choose_variant */
#ifndef FLEXJAC_WRENCH_BATCH_SOURCE_HASH
#define FLEXJAC_WRENCH_BATCH_SOURCE_HASH ""
#endif

/* Set once at module initialization, read-only afterwards. */
static flexjac_wrench_pinned_one_fn *ONE_FN;
static flexjac_wrench_pinned_batch_fn *BATCH_FN;
static const char *VARIANT = "native";
static PyObject *MODEL_NAME; /* "pinned" */
#define N_FIELDS 15
static PyObject *FIELD[N_FIELDS]; /* WrenchEstimate's field names, interned */
static const char *FIELD_NAMES[N_FIELDS] = {
    "model", "port_arc_length", "port_force_over_ei", "port_force", "port_deflection",
    "chord_angle", "tip_pose", "tip_force", "tip_force_axial", "tip_force_over_ei",
    "clamp_moment", "wrist_angle_residual", "jacobian", "valid", "reason"};

/* n doubles of a float64 1-D array of exactly n elements (any stride), else 0 */
static int vec(PyObject *o, int n, double *out) {
    if (!PyArray_Check(o)) return 0;
    PyArrayObject *a = (PyArrayObject *)o;
    if (PyArray_TYPE(a) != NPY_DOUBLE || PyArray_NDIM(a) != 1 || PyArray_DIM(a, 0) != n ||
        !PyArray_ISALIGNED(a) || !PyArray_ISNOTSWAPPED(a))
        return 0;
    const char *p = PyArray_BYTES(a);
    npy_intp s = PyArray_STRIDE(a, 0);
    for (int k = 0; k < n; ++k) {
        memcpy(out + k, p + k * s, sizeof(double));
        if (!flexjac_is_finite(out[k])) return 0;
    }
    return 1;
}

/* a Python float (np.float64 included), finite, else 0 */
static int num(PyObject *o, double *out) {
    if (!PyFloat_Check(o)) return 0;
    *out = PyFloat_AS_DOUBLE(o);
    return flexjac_is_finite(*out);
}

static PyObject *py_pinned_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (arg_count(nargs, 9, 9, "pinned_one takes 9 arguments")) return NULL;
    const flexjac_layout *l = layout_of(args[0], N_FIELDS);
    if (!l) return NULL;
    double w[3], f[3], p[2], length, ei, sd, sigmas;
    if (!vec(args[2], 3, w) || !vec(args[3], 3, f) || !vec(args[4], 2, p) || !num(args[5], &length) ||
        !num(args[6], &ei) || !num(args[7], &sd) || !num(args[8], &sigmas) || !(length > 0) ||
        !(ei > 0) || !(sd > 0) || !(sigmas > 0)) /* the rest: the checked path, its errors */
        Py_RETURN_NONE;
    double o[FLEXJAC_WRENCH_N_OUT];
    if (ONE_FN(w, f, p, length, ei, sigmas * sd, o) != FLEXJAC_WRENCH_STATUS_VALID) Py_RETURN_NONE;
    npy_intp d3 = 3, d2 = 2, d22[2] = {2, 2};
    PyObject *v[N_FIELDS]; /* WrenchEstimate's fields in FIELD_NAMES order */
    v[0] = Py_NewRef(MODEL_NAME);
    for (int k = 0; k < 5; ++k) v[1 + k] = result_float64(o[4 + k]); /* a, c, F_p, y_a, phi */
    v[6] = result_array(1, &d3, o + 9);
    v[7] = result_array(1, &d2, o + 12);
    v[8] = result_float64(o[14]);
    v[9] = result_float64(o[16]);
    v[10] = result_float64(f[2]);
    v[11] = result_float64(o[15]);
    v[12] = result_array(2, d22, o);
    v[13] = Py_NewRef(PyArrayScalar_True);
    v[14] = Py_NewRef(args[1]);
    return layout_make(l, v);
}

/* rows of a C-contiguous, aligned, native float64 (N, width) array with N >= 1, else 0 */
static npy_intp rows(PyObject *o, int width) {
    return is_f64_2d(o, width) ? PyArray_DIM((PyArrayObject *)o, 0) : 0;
}

static int all_finite(const double *x, npy_intp n) {
    int bad = 0; /* no early exit: a branch-free loop over the whole input */
    for (npy_intp k = 0; k < n; ++k) bad |= !flexjac_is_finite(x[k]);
    return !bad;
}

#define N_ARRAYS 13
static PyObject *py_pinned_batch(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (arg_count(nargs, 6, 6, "pinned_batch takes 6 arguments")) return NULL;
    double length, ei, limit;
    npy_intp n = rows(args[0], 3);
    if (!n || rows(args[1], 3) != n || !num(args[3], &length) || !num(args[4], &ei) ||
        !num(args[5], &limit) || !(length > 0) || !(ei > 0))
        Py_RETURN_NONE;
    long port_rows;
    npy_intp np_ = rows(args[2], 2);
    double port1[2];
    const double *port;
    if (np_ == n) {
        port_rows = 1;
        port = (const double *)PyArray_DATA((PyArrayObject *)args[2]);
        if (!all_finite(port, 2 * n)) Py_RETURN_NONE;
    } else if (vec(args[2], 2, port1)) {
        port_rows = 0;
        port = port1;
    } else {
        Py_RETURN_NONE;
    }
    const double *w = (const double *)PyArray_DATA((PyArrayObject *)args[0]);
    const double *f = (const double *)PyArray_DATA((PyArrayObject *)args[1]);
    if (!all_finite(w, 3 * n) || !all_finite(f, 3 * n)) Py_RETURN_NONE;
    /* the outputs: J (N, 2, 2), 5 (N,), tip (N, 3), f_tip (N, 2), 5 (N,), status */
    /* the loop stores a k-column output as (k, N) planes: J (2, 2, N), tip (3, N), f_tip (2, N),
     * returned as their transposes (N, 2, 2), (N, 3), (N, 2) (views, no copy) */
    npy_intp dJ[3] = {2, 2, n}, d1[1] = {n}, d3[2] = {3, n}, d2[2] = {2, n};
    PyObject *out[N_ARRAYS] = {0};
    out[0] = PyArray_SimpleNew(3, dJ, NPY_DOUBLE);
    for (int k = 1; k <= 5; ++k) out[k] = PyArray_SimpleNew(1, d1, NPY_DOUBLE);
    out[6] = PyArray_SimpleNew(2, d3, NPY_DOUBLE);
    out[7] = PyArray_SimpleNew(2, d2, NPY_DOUBLE);
    for (int k = 8; k <= 11; ++k) out[k] = PyArray_SimpleNew(1, d1, NPY_DOUBLE);
    out[12] = PyArray_SimpleNew(1, d1, NPY_INT32);
    for (int k = 0; k < N_ARRAYS; ++k)
        if (!out[k]) {
            for (int j = 0; j < N_ARRAYS; ++j) Py_XDECREF(out[j]);
            return NULL;
        }
    double *D[12];
    for (int k = 0; k < 12; ++k) D[k] = (double *)PyArray_DATA((PyArrayObject *)out[k]);
    int *st = (int *)PyArray_DATA((PyArrayObject *)out[12]);
    FLEXJAC_BEGIN_ROWS(n)
    BATCH_FN((long)n, w, f, port, port_rows, length, ei, limit, D[0], D[1], D[2], D[3], D[4],
             D[5], D[6], D[7], D[8], D[9], D[10], D[11], st);
    for (npy_intp k = 0; k < n; ++k)
        if (st[k] != FLEXJAC_WRENCH_STATUS_VALID)
            D[0][k] = D[0][n + k] = D[0][2 * n + k] = D[0][3 * n + k] = NAN;
    FLEXJAC_END_ROWS
    npy_intp permJ[3] = {2, 0, 1}, perm2[2] = {1, 0};
    PyArray_Dims pJ = {permJ, 3}, p2 = {perm2, 2};
    PyObject *views[3] = {PyArray_Transpose((PyArrayObject *)out[0], &pJ),
                          PyArray_Transpose((PyArrayObject *)out[6], &p2),
                          PyArray_Transpose((PyArrayObject *)out[7], &p2)};
    const int at[3] = {0, 6, 7};
    if (!views[0] || !views[1] || !views[2]) {
        for (int k = 0; k < 3; ++k) Py_XDECREF(views[k]);
        for (int j = 0; j < N_ARRAYS; ++j) Py_DECREF(out[j]);
        return NULL;
    }
    for (int k = 0; k < 3; ++k) Py_SETREF(out[at[k]], views[k]); /* the view holds its base */
    PyObject *t = PyTuple_New(N_ARRAYS);
    if (!t) {
        for (int j = 0; j < N_ARRAYS; ++j) Py_DECREF(out[j]);
        return NULL;
    }
    for (int k = 0; k < N_ARRAYS; ++k) PyTuple_SET_ITEM(t, k, out[k]);
    return t;
}

/* public(): flexjac.estimate_from_wrench as a C callable (flexjac._runtime.entry.c_entry makes it).  A
 * call (wrist_pose, wrist_wrench, port_position, length, ei) with at most the keywords model
 * ("pinned" only), moment_sd and moment_sigmas is what the Python function does with them:
 * pinned_one(layout, no_reason, ..., moment_sd, moment_sigmas), whose None hands the call back
 * (the checked path).  extra = (WrenchEstimate's layout, the empty reason, the default
 * moment_sigmas); the state's tol is the default moment_sd. */
#define PUBLIC_STATE_MODULE "flexjac._wrench_fast.entry"
#include "flexjac_public.h" /* py_public */

/* estimate_from_wrench's keywords: moment_sd, moment_sigmas (pinned_one's arguments 7-8), model */
static const char *const FAST_KEYWORDS[3] = {"moment_sd", "moment_sigmas", "model"};

static PyObject *public_fast(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                             const entry_state *s) {
    if (nargs != 5 || !PyTuple_Check(s->extra) || PyTuple_GET_SIZE(s->extra) != 3) return NULL;
    PyObject *all[9] = {PyTuple_GET_ITEM(s->extra, 0), PyTuple_GET_ITEM(s->extra, 1), args[0], args[1],
                        args[2], args[3], args[4], s->tol_obj, PyTuple_GET_ITEM(s->extra, 2)};
    PyObject *kw[3] = {all[7], all[8], NULL};
    /* other keywords, the clamped model: the Python function's (its TypeError, its inversion) */
    if (read_keywords(kwnames, args + 5, FAST_KEYWORDS, 3, kw)) return NULL;
    PyObject *model = kw[2];
    if (model && (!PyUnicode_CheckExact(model) || !key_is(model, "pinned"))) return NULL;
    all[7] = kw[0], all[8] = kw[1];
    PyObject *est = py_pinned_one(NULL, all, 9);
    if (est == Py_None) {
        Py_DECREF(est);
        return NULL;
    }
    return est;
}

static int public_block_ok(long block) {
    (void)block;
    return 1;
}

static PyMethodDef METHODS[] = {
    FASTCALL("public", py_public, "estimate_from_wrench as a C callable: the common call in C, the "
                                  "rest the Python implementation's"),
    FASTCALL("pinned_one", py_pinned_one,
             "pinned_one(layout, empty_reason, wrist, wrench, port, length, ei, moment_sd, "
             "moment_sigmas) -> an instance of the layout's class (WrenchEstimate) or None"),
    LAYOUT_METHOD,
    FASTCALL("pinned_batch", py_pinned_batch,
             "pinned_batch(wrist, wrench, port, length, ei, moment_limit) -> tuple of 13 arrays or None"),
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, "_wrench_fast", NULL, -1, METHODS};

PyMODINIT_FUNC PyInit__wrench_fast(void) {
    import_array();
    MODEL_NAME = PyUnicode_InternFromString("pinned");
    if (!MODEL_NAME) return NULL;
    for (int k = 0; k < N_FIELDS; ++k)
        if (!(FIELD[k] = PyUnicode_InternFromString(FIELD_NAMES[k]))) return NULL;
    const variant_t *v = choose_variant();
    if (!v) return NULL;
    ONE_FN = v->a, BATCH_FN = v->b, VARIANT = v->name;
    PyObject *m = module_create(&MODULE, (module_constant[]){
        {"source_hash", FLEXJAC_WRENCH_BATCH_SOURCE_HASH}, {"variant", VARIANT},
        {"n_out", NULL, FLEXJAC_WRENCH_N_OUT}, {NULL}});
    if (!m) return NULL;
    PyObject *names = PyTuple_New(N_FIELDS);
    if (!names) return NULL;
    for (int k = 0; k < N_FIELDS; ++k) PyTuple_SET_ITEM(names, k, Py_NewRef(FIELD[k]));
    PyModule_AddObject(m, "fields", names); /* the caller checks them against the dataclass */
    return m;
}
