/* flexjac._wrench3d: flexjac.estimate_from_wrench_3d over
 * generated/wrench/c/flexjac_wrench3d_batch.c (derive/wrench/simd3d.py), the 3-D pinned wrench
 * inversion from the wrist pose, the 6-axis wrist wrench, the calibrated port and EI.
 *
 * Built by setup.py as flexjac._wrench_fast is: the generated file compiled once per CPU level
 * (-O3 -ffast-math -fopenmp -march=..., libmvec) with its two symbols suffixed per variant, this
 * file WITHOUT -ffast-math (its checks of the inputs mean what they say).  The best variant the
 * CPU supports is chosen once at import ($FLEXJAC_SIMD forces one).
 *
 * Two METH_FASTCALL functions; each returns None for anything it does not take as is (lists,
 * other dtypes or layouts, non-finite values, a quaternion whose norm is not 1 within 1e-6, a
 * flagged row for the single call), and the caller then runs its checked path, which raises the
 * error naming the argument or writes the reason:
 *   pinned_one(layout, empty_reason, wrist(7,), wrench(6,), port(3,), length, ei, sensor,
 *              moment_sd, moment_sigmas) -> a flexjac.wrench.WrenchEstimate3D or None
 *   pinned_batch(wrist(N,7), wrench(N,6), port(3,)|(N,3), length, ei, sensor, moment_limit)
 *              -> (out (N, K), status (N,) int32) or None; out's columns are the kernel's
 *              outputs (derive/wrench/threed.py's KERNEL_OUT), a transposed view of its (K, N)
 *              planes
 * sensor: 1.0 for a wrench in the wrist sensor's frame, 0.0 for the world frame.  No mutable
 * global state after import: re-entrant, the GIL released for long batch loops.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "flexjac_gil.h" /* FLEXJAC_BEGIN_ROWS: the GIL released for long loops only */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <numpy/arrayscalars.h>
#include <math.h>
#include <string.h>

#include "flexjac_decide.h" /* flexjac_is_finite */
#include "flexjac_wrench3d_batch.h"
#include "flexjac_slots.h"  /* layout: WrenchEstimate3D made in C */
#include "flexjac_module.h" /* module_create */
#include "flexjac_args.h"   /* is_f64_2d, arg_count */

#define VARIANT_A flexjac_wrench3d_pinned_one
#define VARIANT_A_T flexjac_wrench3d_pinned_one_fn
#define VARIANT_B flexjac_wrench3d_pinned_batch
#define VARIANT_B_T flexjac_wrench3d_pinned_batch_fn
#define VARIANT_PLAIN
#include "flexjac_variant.h" /* choose_variant */
#ifndef FLEXJAC_WRENCH3D_BATCH_SOURCE_HASH
#define FLEXJAC_WRENCH3D_BATCH_SOURCE_HASH ""
#endif

/* the status of a valid row (derive/wrench/simd.py's STATUS, shared by the 3-D kernel) */
#define STATUS_VALID 0
/* the dataset contract's unit quaternion: norm 1 within this (flexjac.dataset.threed) */
#define QUATERNION_NORM_TOL 1e-6

static flexjac_wrench3d_pinned_one_fn *ONE_FN;
static flexjac_wrench3d_pinned_batch_fn *BATCH_FN;
static const char *VARIANT = "native";
static PyObject *MODEL_NAME; /* "pinned" */
#define N_FIELDS 15
static const char *FIELD_NAMES[N_FIELDS] = {
    "model", "port_arc_length", "port_force_over_ei", "port_force", "port_deflection",
    "tip_pose", "tip_force", "tip_force_axial", "in_plane_normal", "plane_normal",
    "wrist_moment", "wrist_tangent_residual", "jacobian", "valid", "reason"};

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

static int num(PyObject *o, double *out) {
    if (!PyFloat_Check(o)) return 0;
    *out = PyFloat_AS_DOUBLE(o);
    return flexjac_is_finite(*out);
}

static int unit_quaternion(const double *q) {
    const double norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return fabs(norm - 1.0) <= QUATERNION_NORM_TOL;
}

static PyObject *py_pinned_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (arg_count(nargs, 10, 10, "pinned_one takes 10 arguments")) return NULL;
    const flexjac_layout *l = layout_of(args[0], N_FIELDS);
    if (!l) return NULL;
    double w[7], f[6], p[3], length, ei, sensor, sd, sigmas;
    if (!vec(args[2], 7, w) || !vec(args[3], 6, f) || !vec(args[4], 3, p) || !num(args[5], &length) ||
        !num(args[6], &ei) || !num(args[7], &sensor) || !num(args[8], &sd) || !num(args[9], &sigmas) ||
        !(length > 0) || !(ei > 0) || !(sd > 0) || !(sigmas > 0) || !(sensor == 0.0 || sensor == 1.0) ||
        !unit_quaternion(w + 3)) /* the rest: the checked path, its errors */
        Py_RETURN_NONE;
    double o[FLEXJAC_WRENCH3D_N_OUT];
    if (ONE_FN(w, f, p, length, ei, sensor, sigmas * sd, o) != STATUS_VALID) Py_RETURN_NONE;
    npy_intp d7 = 7, d3 = 3, d33[2] = {3, 3};
    PyObject *v[N_FIELDS]; /* WrenchEstimate3D's fields in FIELD_NAMES order */
    v[0] = Py_NewRef(MODEL_NAME);
    for (int k = 0; k < 4; ++k) v[1 + k] = result_float64(o[9 + k]); /* a, c, F_p, y_a */
    v[5] = result_array(1, &d7, o + 13);
    v[6] = result_array(1, &d3, o + 20);
    v[7] = result_float64(o[23]);
    v[8] = result_array(1, &d3, o + 24);
    v[9] = result_array(1, &d3, o + 27);
    v[10] = result_array(1, &d3, o + 30);
    v[11] = result_float64(o[33]);
    v[12] = result_array(2, d33, o);
    v[13] = Py_NewRef(PyArrayScalar_True);
    v[14] = Py_NewRef(args[1]);
    return layout_make(l, v);
}

static npy_intp rows(PyObject *o, int width) {
    return is_f64_2d(o, width) ? PyArray_DIM((PyArrayObject *)o, 0) : 0;
}

static int all_finite(const double *x, npy_intp n) {
    int bad = 0; /* no early exit: a branch-free loop over the whole input */
    for (npy_intp k = 0; k < n; ++k) bad |= !flexjac_is_finite(x[k]);
    return !bad;
}

static int all_unit(const double *wrist, npy_intp n) {
    int bad = 0;
    for (npy_intp k = 0; k < n; ++k) bad |= !unit_quaternion(wrist + 7 * k + 3);
    return !bad;
}

static PyObject *py_pinned_batch(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (arg_count(nargs, 7, 7, "pinned_batch takes 7 arguments")) return NULL;
    double length, ei, sensor, limit;
    npy_intp n = rows(args[0], 7);
    if (!n || rows(args[1], 6) != n || !num(args[3], &length) || !num(args[4], &ei) ||
        !num(args[5], &sensor) || !num(args[6], &limit) || !(length > 0) || !(ei > 0) ||
        !(sensor == 0.0 || sensor == 1.0))
        Py_RETURN_NONE;
    long port_stride;
    double port1[3];
    const double *port;
    if (rows(args[2], 3) == n) {
        port_stride = 3;
        port = (const double *)PyArray_DATA((PyArrayObject *)args[2]);
        if (!all_finite(port, 3 * n)) Py_RETURN_NONE;
    } else if (vec(args[2], 3, port1)) {
        port_stride = 0;
        port = port1;
    } else {
        Py_RETURN_NONE;
    }
    const double *w = (const double *)PyArray_DATA((PyArrayObject *)args[0]);
    const double *f = (const double *)PyArray_DATA((PyArrayObject *)args[1]);
    if (!all_finite(w, 7 * n) || !all_finite(f, 6 * n) || !all_unit(w, n)) Py_RETURN_NONE;
    npy_intp dims[2] = {FLEXJAC_WRENCH3D_N_OUT, n}, d1[1] = {n};
    PyObject *out = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
    PyObject *status = out ? PyArray_SimpleNew(1, d1, NPY_INT32) : NULL;
    if (!status) {
        Py_XDECREF(out);
        return NULL;
    }
    double *o = (double *)PyArray_DATA((PyArrayObject *)out);
    int *st = (int *)PyArray_DATA((PyArrayObject *)status);
    FLEXJAC_BEGIN_ROWS(n)
    BATCH_FN((long)n, w, 7, f, 6, port, port_stride, length, ei, sensor, limit, o, st);
    FLEXJAC_END_ROWS
    PyObject *view = PyArray_Transpose((PyArrayObject *)out, NULL); /* (N, K), holds its base */
    Py_DECREF(out);
    if (!view) {
        Py_DECREF(status);
        return NULL;
    }
    return Py_BuildValue("(NN)", view, status);
}

/* public(): flexjac.estimate_from_wrench_3d as a C callable (flexjac._runtime.entry.c_entry makes
 * it).  A call (wrist_pose, wrist_wrench, port_position, length, ei) with at most the keywords
 * frame ("world" or "sensor"), moment_sd and moment_sigmas is pinned_one(layout, no_reason, ...),
 * whose None hands the call back (the checked path, its errors and reasons).  extra = (the
 * layout, the empty reason, the default moment_sigmas); the state's tol is the default
 * moment_sd. */
#define PUBLIC_STATE_MODULE "flexjac._wrench3d.entry"
#include "flexjac_public.h" /* py_public */

static const char *const FAST_KEYWORDS[3] = {"moment_sd", "moment_sigmas", "frame"};

static PyObject *public_fast(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                             const entry_state *s) {
    if (nargs != 5 || !PyTuple_Check(s->extra) || PyTuple_GET_SIZE(s->extra) != 3) return NULL;
    PyObject *all[10] = {PyTuple_GET_ITEM(s->extra, 0), PyTuple_GET_ITEM(s->extra, 1), args[0],
                         args[1], args[2], args[3], args[4], NULL, s->tol_obj,
                         PyTuple_GET_ITEM(s->extra, 2)};
    PyObject *kw[3] = {all[8], all[9], NULL};
    if (read_keywords(kwnames, args + 5, FAST_KEYWORDS, 3, kw)) return NULL;
    PyObject *frame = kw[2];
    double sensor = 0.0;
    if (frame) { /* anything but the two names: the Python function's (its ValueError) */
        if (!PyUnicode_CheckExact(frame)) return NULL;
        if (key_is(frame, "sensor")) sensor = 1.0;
        else if (!key_is(frame, "world")) return NULL;
    }
    PyObject *flag = PyFloat_FromDouble(sensor);
    if (!flag) return NULL;
    all[7] = flag, all[8] = kw[0], all[9] = kw[1];
    PyObject *est = py_pinned_one(NULL, all, 10);
    Py_DECREF(flag);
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
    FASTCALL("public", py_public, "estimate_from_wrench_3d as a C callable: the common call in C, "
                                  "the rest the Python implementation's"),
    FASTCALL("pinned_one", py_pinned_one,
             "pinned_one(layout, empty_reason, wrist, wrench, port, length, ei, sensor, moment_sd, "
             "moment_sigmas) -> an instance of the layout's class (WrenchEstimate3D) or None"),
    LAYOUT_METHOD,
    FASTCALL("pinned_batch", py_pinned_batch,
             "pinned_batch(wrist, wrench, port, length, ei, sensor, moment_limit) -> (out (N, K), "
             "status (N,)) or None"),
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, "_wrench3d", NULL, -1, METHODS};

PyMODINIT_FUNC PyInit__wrench3d(void) {
    import_array();
    MODEL_NAME = PyUnicode_InternFromString("pinned");
    if (!MODEL_NAME) return NULL;
    const variant_t *v = choose_variant();
    if (!v) return NULL;
    ONE_FN = v->a, BATCH_FN = v->b, VARIANT = v->name;
    PyObject *m = module_create(&MODULE, (module_constant[]){
        {"source_hash", FLEXJAC_WRENCH3D_BATCH_SOURCE_HASH}, {"variant", VARIANT},
        {"n_out", NULL, FLEXJAC_WRENCH3D_N_OUT}, {NULL}});
    if (!m) return NULL;
    PyObject *names = PyTuple_New(N_FIELDS);
    if (!names) return NULL;
    for (int k = 0; k < N_FIELDS; ++k) {
        PyObject *s = PyUnicode_InternFromString(FIELD_NAMES[k]);
        if (!s) return NULL;
        PyTuple_SET_ITEM(names, k, s);
    }
    PyModule_AddObject(m, "fields", names); /* the caller checks them against the dataclass */
    return m;
}
