/* flexjac's compiled runtime: a thin CPython binding over the generated C.
 *
 * Built by flexjac/_build.py with
 *   -DFLEXJAC_MODEL_C="path/to/generated/c/NAME.c"   (one translation unit)
 *   -DFLEXJAC_MODEL_H="path/to/generated/c/NAME.h"
 *   -DFLEXJAC_PREFIX=flexjac_                         (the file's symbol prefix)
 *   -DFLEXJAC_MODULE=_flexjac_ext_<hash>              (module name, unique per build)
 *   -DFLEXJAC_SOURCE_HASH="sha256 of the generated C" (checked against the manifest)
 * It keeps no mutable global state: every call uses stack buffers, so it is
 * re-entrant, and batch calls release the GIL.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <math.h>
#include <string.h>

#include FLEXJAC_MODEL_H
#include FLEXJAC_MODEL_C

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define STR_(a) #a
#define STR(a) STR_(a)
#define FN(name) CAT(FLEXJAC_PREFIX, name)
#define LIST CAT(FLEXJAC_PREFIX, FUNCTION_LIST)

typedef int (*casadi_fn)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef struct {
    const char *name;
    casadi_fn fn;
    casadi_int (*n_in)(void);
    const casadi_int *(*sparsity_in)(casadi_int);
    const casadi_int *(*sparsity_out)(casadi_int);
} entry_t;

#define ENTRY(f) {#f, f, CAT(f, _n_in), CAT(f, _sparsity_in), CAT(f, _sparsity_out)},
static const entry_t TABLE[] = {LIST(ENTRY)};
#define N_TABLE ((Py_ssize_t)(sizeof(TABLE) / sizeof(TABLE[0])))
#define MAX_IN 8
#define MAX_OUT 32

/* Path codes, mirrored in flexjac/_results.py. */
enum { PATH_FLEXION = 0, PATH_HINT_STRAIGHT = 1, PATH_HINT_OUTSIDE = 2, PATH_HINT_NONFINITE = 3,
       PATH_NO_PORT_STRAIGHT = 4, PATH_NO_PORT_OUTSIDE = 5, PATH_NO_PORT_NONFINITE = 6,
       PATH_HINT_AT_WRIST = 7, PATH_NEEDS_PORT = 8 };
#define N_PATHS 9
/* A model whose pipeline takes the port as a 4th input (clamped wrist: the poses
 * cannot locate the port) gets it from port_hint. */
#define PIPE_SZ_ARG CAT(FN(flexion_jacobian), _SZ_ARG)
static const char *PATH_REASON[] = {
    "flexion model: port located from the endpoint poses",
    "straight shaft (|slope difference| <= bending_tol): lever about port_hint",
    "port estimate outside the shaft (a not in (0, L)): lever about port_hint",
    "flexion Jacobian not finite (deflection beyond the model): lever about port_hint",
    "straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint",
    "port estimate outside the shaft (a not in (0, L)); pass port_hint",
    "flexion Jacobian not finite (deflection beyond the model); pass port_hint",
    "port_hint coincides with the wrist: no lever Jacobian",
    "this model (clamped wrist) cannot locate the port from the poses; pass port_hint"};

static PyObject *FlexionError;

static int is_f64_c(PyObject *o) {
    return PyArray_Check(o) && PyArray_TYPE((PyArrayObject *)o) == NPY_DOUBLE &&
           PyArray_IS_C_CONTIGUOUS((PyArrayObject *)o);
}

/* rows of an (n,) or (N, n) float64 array, or -1 with an exception set */
static Py_ssize_t rows_of(PyObject *o, int width, const char *arg) {
    if (!is_f64_c(o)) {
        PyErr_Format(PyExc_TypeError, "%s: expected a C-contiguous float64 array", arg);
        return -1;
    }
    PyArrayObject *a = (PyArrayObject *)o;
    int nd = PyArray_NDIM(a);
    npy_intp *dims = PyArray_DIMS(a);
    if (nd == 1 && dims[0] == width) return 0; /* a single configuration */
    if (nd == 2 && dims[1] == width) return dims[0];
    PyErr_Format(PyExc_ValueError, "%s: expected shape (%d,) or (N, %d), got %s%zd%s", arg, width,
                 width, nd == 2 ? "(N, " : "(", (Py_ssize_t)dims[nd - 1], ")");
    return -1;
}

static int check_finite(PyObject *o, const char *arg, int width) {
    const double *p = (const double *)PyArray_DATA((PyArrayObject *)o);
    npy_intp n = PyArray_SIZE((PyArrayObject *)o);
    for (npy_intp k = 0; k < n; ++k) {
        if (!isfinite(p[k])) {
            PyErr_Format(PyExc_ValueError, "%s: non-finite value at row %zd, column %d", arg,
                         (Py_ssize_t)(k / width), (int)(k % width));
            return -1;
        }
    }
    return 0;
}

/* The paper's pipeline for one configuration; returns the path code. */
static int pipeline_one(const double *wrist, const double *tip, double length, const double *hint,
                        double tol, double *J, double *est) {
    double out[11];
    casadi_real *res[1] = {out};
#if PIPE_SZ_ARG == 4
    if (!hint) {
        J[0] = J[1] = J[2] = J[3] = NAN;
        for (int k = 0; k < 7; ++k) est[k] = NAN;
        return PATH_NEEDS_PORT;
    }
    const casadi_real *arg[4] = {wrist, tip, &length, hint};
    FN(flexion_jacobian)(arg, res, 0, 0, 0);
    memcpy(est, out + 4, 7 * sizeof(double));
    int ok = isfinite(out[0]) && isfinite(out[1]) && isfinite(out[2]) && isfinite(out[3]);
    if (ok && out[4] > 0.0 && out[4] < length) {
        memcpy(J, out, 4 * sizeof(double));
        return PATH_FLEXION;
    }
    J[0] = J[1] = J[2] = J[3] = NAN;
    return ok ? PATH_NO_PORT_OUTSIDE : PATH_NO_PORT_NONFINITE;
#else
    const casadi_real *arg[3] = {wrist, tip, &length};
    FN(flexion_jacobian)(arg, res, 0, 0, 0);
    memcpy(est, out + 4, 7 * sizeof(double));
#endif
    double a = out[4], slope_difference = out[10];
    int finite = isfinite(out[0]) && isfinite(out[1]) && isfinite(out[2]) && isfinite(out[3]);
    int code;
    if (!(fabs(slope_difference) > tol)) code = PATH_HINT_STRAIGHT;
    else if (!(a > 0.0 && a < length)) code = PATH_HINT_OUTSIDE;
    else if (!finite) code = PATH_HINT_NONFINITE;
    else {
        memcpy(J, out, 4 * sizeof(double));
        return PATH_FLEXION;
    }
    if (!hint) {
        J[0] = J[1] = J[2] = J[3] = NAN;
        return code + 3;
    }
    if (hypot(hint[0] - wrist[0], hint[1] - wrist[1]) <= 1e-12 * length) {
        J[0] = J[1] = J[2] = J[3] = NAN;
        return PATH_HINT_AT_WRIST;
    }
    const casadi_real *larg[3] = {wrist, hint, &length};
    casadi_real *lres[1] = {J};
    FN(lever_jacobian)(larg, lres, 0, 0, 0);
    return code;
}

/* The arguments both entry points share, checked once. */
typedef struct {
    const double *wrist, *tip, *hint;
    double length, tol;
    Py_ssize_t nw; /* 0 for one configuration, else N */
    Py_ssize_t n;  /* configurations to evaluate */
    Py_ssize_t nh; /* 0: one port_hint for all */
} pipeline_args;

/* wrist (3,)/(N,3), tip likewise, length > 0, hint None/(2,)/(N,2), tol; finite, and wrist
 * and tip apart.  Returns -1 with an exception set (TypeError for non-float64 arrays, so
 * that the Python layer converts and retries). */
static int parse_pipeline(PyObject *wrist, PyObject *tip, PyObject *length, PyObject *hint,
                          PyObject *tol, pipeline_args *p) {
    Py_ssize_t nt;
    if ((p->nw = rows_of(wrist, 3, "wrist_pose")) < 0 || (nt = rows_of(tip, 3, "tip_pose")) < 0)
        return -1;
    if (p->nw != nt) {
        PyErr_Format(PyExc_ValueError, "wrist_pose has %zd rows but tip_pose has %zd", p->nw, nt);
        return -1;
    }
    p->length = PyFloat_AsDouble(length);
    if (p->length == -1.0 && PyErr_Occurred()) return -1;
    if (!(p->length > 0.0) || !isfinite(p->length)) {
        PyErr_Format(PyExc_ValueError, "length must be a finite number > 0 (m), got %R", length);
        return -1;
    }
    p->tol = PyFloat_AsDouble(tol);
    if (p->tol == -1.0 && PyErr_Occurred()) return -1;
    p->hint = NULL;
    p->nh = 0;
    if (hint != Py_None) {
        if ((p->nh = rows_of(hint, 2, "port_hint")) < 0) return -1;
        if (p->nh != 0 && p->nh != p->nw) {
            PyErr_Format(PyExc_ValueError, "port_hint has %zd rows but the poses have %zd", p->nh, p->nw);
            return -1;
        }
        if (check_finite(hint, "port_hint", 2)) return -1;
        p->hint = (const double *)PyArray_DATA((PyArrayObject *)hint);
    }
    if (check_finite(wrist, "wrist_pose", 3) || check_finite(tip, "tip_pose", 3)) return -1;
    p->n = p->nw ? p->nw : 1;
    p->wrist = (const double *)PyArray_DATA((PyArrayObject *)wrist);
    p->tip = (const double *)PyArray_DATA((PyArrayObject *)tip);
    for (Py_ssize_t i = 0; i < p->n; ++i) {
        const double *w = p->wrist + 3 * i, *t = p->tip + 3 * i;
        if (hypot(t[0] - w[0], t[1] - w[1]) <= 1e-12 * p->length) {
            PyErr_Format(PyExc_ValueError,
                         "wrist_pose and tip_pose coincide at row %zd: the chord angle (eq. 9) is undefined", i);
            return -1;
        }
    }
    return 0;
}

/* flexion_jacobian(wrist, tip, length, hint, tol, codes, estimate) -> J
 * codes: None or int32 (N,) to fill; estimate: None or float64 (N, 7). With
 * codes None an unresolvable configuration raises FlexionError. */
static PyObject *py_flexion_jacobian(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "flexion_jacobian takes 7 arguments");
        return NULL;
    }
    pipeline_args p;
    if (parse_pipeline(args[0], args[1], args[2], args[3], args[4], &p)) return NULL;
    Py_ssize_t n = p.n;
    int *codes = NULL;
    double *est_out = NULL;
    if (args[5] != Py_None) {
        if (!PyArray_Check(args[5]) || PyArray_TYPE((PyArrayObject *)args[5]) != NPY_INT32 ||
            PyArray_SIZE((PyArrayObject *)args[5]) != n || !PyArray_IS_C_CONTIGUOUS((PyArrayObject *)args[5])) {
            PyErr_SetString(PyExc_TypeError, "codes: expected a contiguous int32 array of N entries");
            return NULL;
        }
        codes = (int *)PyArray_DATA((PyArrayObject *)args[5]);
    }
    if (args[6] != Py_None) {
        if (!is_f64_c(args[6]) || PyArray_SIZE((PyArrayObject *)args[6]) != 7 * n) {
            PyErr_SetString(PyExc_TypeError, "estimate: expected a contiguous float64 (N, 7) array");
            return NULL;
        }
        est_out = (double *)PyArray_DATA((PyArrayObject *)args[6]);
    }
    npy_intp dims[3] = {n, 2, 2};
    PyObject *J = p.nw ? PyArray_SimpleNew(3, dims, NPY_DOUBLE) : PyArray_SimpleNew(2, dims + 1, NPY_DOUBLE);
    if (!J) return NULL;
    double *jd = (double *)PyArray_DATA((PyArrayObject *)J);
    Py_ssize_t bad = -1;
    int bad_code = 0;
    Py_BEGIN_ALLOW_THREADS
    double est_local[7];
    for (Py_ssize_t i = 0; i < n; ++i) {
        const double *h = p.hint ? p.hint + (p.nh ? 2 * i : 0) : NULL;
        int code = pipeline_one(p.wrist + 3 * i, p.tip + 3 * i, p.length, h, p.tol, jd + 4 * i,
                                est_out ? est_out + 7 * i : est_local);
        if (codes) codes[i] = code;
        else if (code >= PATH_NO_PORT_STRAIGHT && bad < 0) { bad = i; bad_code = code; }
    }
    Py_END_ALLOW_THREADS
    if (bad >= 0) {
        Py_DECREF(J);
        PyErr_Format(FlexionError, "configuration %zd: %s", bad, PATH_REASON[bad_code]);
        return NULL;
    }
    return J;
}

/* controller_step(wrist, tip, length, target, hint, tol, robot_jacobian) -> joint step
 * Eq. (4): dtheta = (J_i J_r)^-1 (p_desired - p_t), J_r = I when robot_jacobian is None.
 * wrist, tip (3,) or (N, 3); target (2,) or (N, 2); robot_jacobian None, (2, 2) or (N, 2, 2). */
static PyObject *py_controller_step(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "controller_step takes 7 arguments");
        return NULL;
    }
    pipeline_args p;
    if (parse_pipeline(args[0], args[1], args[2], args[4], args[5], &p)) return NULL;
    Py_ssize_t ng, nj = 0, nw = p.nw, n = p.n;
    if ((ng = rows_of(args[3], 2, "target_position")) < 0) return NULL;
    if (ng != nw) {
        PyErr_Format(PyExc_ValueError, "target_position has %zd rows but the poses have %zd", ng, nw);
        return NULL;
    }
    if (check_finite(args[3], "target_position", 2)) return NULL;
    const double *jr = NULL;
    if (args[6] != Py_None) {
        if (!is_f64_c(args[6])) {
            PyErr_SetString(PyExc_TypeError, "robot_jacobian: expected a C-contiguous float64 array");
            return NULL;
        }
        PyArrayObject *a = (PyArrayObject *)args[6];
        int nd = PyArray_NDIM(a);
        npy_intp *d = PyArray_DIMS(a);
        if (!((nd == 2 && d[0] == 2 && d[1] == 2) || (nd == 3 && d[0] == (nw ? nw : 1) && d[1] == 2 && d[2] == 2))) {
            PyErr_SetString(PyExc_ValueError, "robot_jacobian: expected shape (2, 2) or (N, 2, 2)");
            return NULL;
        }
        if (check_finite(args[6], "robot_jacobian", 4)) return NULL;
        nj = nd == 3 ? d[0] : 0;
        jr = (const double *)PyArray_DATA(a);
    }
    const double *t = p.tip;
    const double *g = (const double *)PyArray_DATA((PyArrayObject *)args[3]);
    npy_intp dims[2] = {n, 2};
    PyObject *step = nw ? PyArray_SimpleNew(2, dims, NPY_DOUBLE) : PyArray_SimpleNew(1, dims + 1, NPY_DOUBLE);
    if (!step) return NULL;
    double *sd = (double *)PyArray_DATA((PyArrayObject *)step);
    Py_ssize_t bad = -1;
    int bad_code = 0;
    Py_BEGIN_ALLOW_THREADS
    double J[4], M[4], est[7];
    for (Py_ssize_t i = 0; i < n; ++i) {
        const double *h = p.hint ? p.hint + (p.nh ? 2 * i : 0) : NULL;
        int code = pipeline_one(p.wrist + 3 * i, t + 3 * i, p.length, h, p.tol, J, est);
        if (code >= PATH_NO_PORT_STRAIGHT) { bad = i; bad_code = code; break; }
        if (jr) {
            const double *r = jr + (nj ? 4 * i : 0);
            M[0] = J[0] * r[0] + J[1] * r[2]; M[1] = J[0] * r[1] + J[1] * r[3];
            M[2] = J[2] * r[0] + J[3] * r[2]; M[3] = J[2] * r[1] + J[3] * r[3];
        } else {
            memcpy(M, J, sizeof M);
        }
        double det = M[0] * M[3] - M[1] * M[2];
        double scale = M[0] * M[0] + M[1] * M[1] + M[2] * M[2] + M[3] * M[3];
        if (!(fabs(det) > 1e-14 * scale)) { bad = i; bad_code = -1; break; }
        double ex = g[2 * i] - t[3 * i], ey = g[2 * i + 1] - t[3 * i + 1]; /* p_desired - p_t */
        sd[2 * i] = (M[3] * ex - M[1] * ey) / det;                          /* eq. (4) */
        sd[2 * i + 1] = (-M[2] * ex + M[0] * ey) / det;
    }
    Py_END_ALLOW_THREADS
    if (bad >= 0) {
        Py_DECREF(step);
        if (bad_code < 0)
            PyErr_Format(FlexionError, "configuration %zd: J_i J_r is singular: eq. (4) has no step", bad);
        else
            PyErr_Format(FlexionError, "configuration %zd: %s", bad, PATH_REASON[bad_code]);
        return NULL;
    }
    return step;
}

/* evaluate(index, inputs, out): out[i, :] = f(inputs[0][i or 0], ...). Inputs are
 * float64 C-contiguous 2-D arrays with N or 1 rows; out is (N, n_out). */
static PyObject *py_evaluate(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "evaluate takes 3 arguments");
        return NULL;
    }
    Py_ssize_t idx = PyLong_AsSsize_t(args[0]);
    if (idx < 0 || idx >= N_TABLE) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_IndexError, "no such function");
        return NULL;
    }
    const entry_t *e = &TABLE[idx];
    Py_ssize_t n_in = (Py_ssize_t)e->n_in();
    if (!PyTuple_Check(args[1]) || PyTuple_GET_SIZE(args[1]) != n_in || !is_f64_c(args[2])) {
        PyErr_Format(PyExc_TypeError, "%s: expected a tuple of %zd arrays and a float64 output", e->name, n_in);
        return NULL;
    }
    PyArrayObject *out = (PyArrayObject *)args[2];
    casadi_int n_out = e->sparsity_out(0)[0];
    if (PyArray_NDIM(out) != 2 || PyArray_DIMS(out)[1] != n_out) {
        PyErr_Format(PyExc_ValueError, "%s: output must be (N, %lld)", e->name, (long long)n_out);
        return NULL;
    }
    Py_ssize_t n = PyArray_DIMS(out)[0];
    const double *base[MAX_IN];
    Py_ssize_t stride[MAX_IN];
    for (Py_ssize_t k = 0; k < n_in; ++k) {
        PyObject *o = PyTuple_GET_ITEM(args[1], k);
        casadi_int width = e->sparsity_in(k)[0];
        if (!is_f64_c(o) || PyArray_NDIM((PyArrayObject *)o) != 2 ||
            PyArray_DIMS((PyArrayObject *)o)[1] != width ||
            (PyArray_DIMS((PyArrayObject *)o)[0] != n && PyArray_DIMS((PyArrayObject *)o)[0] != 1)) {
            PyErr_Format(PyExc_ValueError, "%s: input %zd must be float64 (N or 1, %lld)", e->name, k,
                         (long long)width);
            return NULL;
        }
        base[k] = (const double *)PyArray_DATA((PyArrayObject *)o);
        stride[k] = PyArray_DIMS((PyArrayObject *)o)[0] == 1 ? 0 : width;
    }
    double *o = (double *)PyArray_DATA(out);
    Py_BEGIN_ALLOW_THREADS
    const casadi_real *arg[MAX_IN];
    casadi_real *res[1];
    for (Py_ssize_t i = 0; i < n; ++i) {
        for (Py_ssize_t k = 0; k < n_in; ++k) arg[k] = base[k] + i * stride[k];
        res[0] = o + i * n_out;
        e->fn(arg, res, 0, 0, 0);
    }
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

static PyObject *py_functions(PyObject *self, PyObject *unused) {
    PyObject *list = PyList_New(N_TABLE);
    for (Py_ssize_t i = 0; i < N_TABLE; ++i) {
        const entry_t *e = &TABLE[i];
        casadi_int n_in = e->n_in();
        PyObject *sizes = PyTuple_New(n_in);
        for (casadi_int k = 0; k < n_in; ++k)
            PyTuple_SET_ITEM(sizes, k, PyLong_FromLongLong(e->sparsity_in(k)[0]));
        PyList_SET_ITEM(list, i, Py_BuildValue("(sNL)", e->name, sizes, (long long)e->sparsity_out(0)[0]));
    }
    return list;
}

static PyMethodDef METHODS[] = {
    {"flexion_jacobian", (PyCFunction)(void (*)(void))py_flexion_jacobian, METH_FASTCALL, "the pipeline"},
    {"controller_step", (PyCFunction)(void (*)(void))py_controller_step, METH_FASTCALL, "eq. (4)"},
    {"evaluate", (PyCFunction)(void (*)(void))py_evaluate, METH_FASTCALL, "batched generated function"},
    {"functions", py_functions, METH_NOARGS, "(name, input sizes, output size) per function"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, STR(FLEXJAC_MODULE), NULL, -1, METHODS};

PyMODINIT_FUNC CAT(PyInit_, FLEXJAC_MODULE)(void) {
    import_array();
    PyObject *m = PyModule_Create(&MODULE);
    if (!m) return NULL;
    /* The exception class is the runtime's own, so both backends raise the same. */
    PyObject *errors = PyImport_ImportModule("flexjac._errors");
    if (!errors) return NULL;
    FlexionError = PyObject_GetAttrString(errors, "FlexionError");
    Py_DECREF(errors);
    if (!FlexionError) return NULL;
    PyModule_AddStringConstant(m, "source_hash", FLEXJAC_SOURCE_HASH);
    PyModule_AddStringConstant(m, "prefix", STR(FLEXJAC_PREFIX));
    PyObject *reasons = PyTuple_New(N_PATHS);
    for (int i = 0; i < N_PATHS; ++i) PyTuple_SET_ITEM(reasons, i, PyUnicode_FromString(PATH_REASON[i]));
    PyModule_AddObject(m, "path_reasons", reasons);
    return m;
}
