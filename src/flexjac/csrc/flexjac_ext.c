/* flexjac's compiled runtime: a thin CPython binding over the generated C.
 *
 * Built at install (setup.py: the paper's model, module flexjac._core) or on first use by
 * flexjac/_runtime/build.py (a model a user regenerated) with
 *   -I path/to/artifact/c                             (NAME.c, NAME.h, flexjac_decide.h)
 *   -DFLEXJAC_MODEL_C="NAME.c" -DFLEXJAC_MODEL_H="NAME.h"  (one translation unit)
 *   -DFLEXJAC_PREFIX=flexjac_                         (the file's symbol prefix)
 *   -DFLEXJAC_MODULE=_flexjac_ext_<hash>              (module name, unique per build)
 *   -DFLEXJAC_SOURCE_HASH="sha256 of the generated C" (checked against the manifest)
 *   -DFLEXJAC_API_HASH="sha256 of its flexjac_api.c"  (likewise; "" for a model without one)
 * It keeps no mutable global state: every call uses stack buffers, so it is
 * re-entrant, and batch calls release the GIL.  The path decisions are the generated
 * flexjac_decide.h's (derive/planar/decisions.py): none is written here.
 *
 * Inputs: anything numpy converts to float64 (lists, tuples, other dtypes, strided or
 * byte-swapped arrays) is converted once; an aligned, native, C-contiguous float64
 * array is used in place.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "flexjac_gil.h" /* FLEXJAC_BEGIN_ROWS: the GIL released for long loops only */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <float.h>
#include <math.h>
#include <string.h>

#include FLEXJAC_MODEL_H
#include FLEXJAC_MODEL_C
#include "flexjac_decide.h"

#include "flexjac_module.h" /* CAT, STR, module_create */
#include "flexjac_args.h"   /* is_f64_c, is_f64_2d */
#define FN(name) CAT(FLEXJAC_PREFIX, name)
#define FLEXJAC_TABLE_LIST CAT(FLEXJAC_PREFIX, FUNCTION_LIST)
#include "flexjac_table.h" /* TABLE: the generated functions; table_inputs, table_rows */

/* FLEXJAC_HAS_PIPELINE (set by the builder when the model has "flexion_jacobian" and
 * "lever_jacobian"): the pipeline entry points exist.  A model whose pipeline takes the
 * port as a 4th input (clamped wrist: the poses cannot locate the port) gets it from
 * port_hint (the generated flexjac_api.c of its artifact). */
#ifndef FLEXJAC_HAS_PIPELINE
#define FLEXJAC_HAS_PIPELINE 1
#endif
#ifndef FLEXJAC_API_HASH
#define FLEXJAC_API_HASH ""
#endif

static PyObject *FlexionError;

/* An input as an aligned, native, C-contiguous float64 array: a new reference (the object
 * itself when it already is one, else a converted copy), or NULL with a ValueError that
 * names the argument. */
static PyArrayObject *as_f64(PyObject *o, const char *arg) {
    if (is_f64_c(o)) {
        Py_INCREF(o);
        return (PyArrayObject *)o;
    }
    /* first as what it is, so that complex, boolean, text or objects are refused, not cast */
    PyObject *raw = PyArray_FromAny(o, NULL, 0, 0, 0, NULL);
    if (!raw) {
        PyObject *type, *value, *tb;
        PyErr_Fetch(&type, &value, &tb);
        /* numpy fails here on a ragged list above all (the rest converts, then is refused by
         * its dtype below) */
        PyErr_Format(PyExc_ValueError, "%s: expected a rectangular array of numbers (real), got "
                     "%R (rows of different lengths: a ragged list?)", arg, o);
        Py_XDECREF(type);
        Py_XDECREF(value);
        Py_XDECREF(tb);
        return NULL;
    }
    PyArrayObject *r = (PyArrayObject *)raw;
    if (!(PyArray_ISINTEGER(r) || PyArray_ISFLOAT(r)) || PyArray_ISBOOL(r)) {
        PyErr_Format(PyExc_ValueError, "%s: expected numbers (real), got dtype %R", arg,
                     (PyObject *)PyArray_DESCR(r));
        Py_DECREF(raw);
        return NULL;
    }
    PyObject *a = PyArray_FromAny(raw, PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
                                  NPY_ARRAY_CARRAY_RO | NPY_ARRAY_FORCECAST, NULL);
    Py_DECREF(raw);
    return (PyArrayObject *)a;
}

/* The shape of an array as text, "(2, 3, 4)", into buf. */
static const char *shape_text(PyArrayObject *a, char *buf, size_t size) {
    int nd = PyArray_NDIM(a), k;
    size_t used = (size_t)snprintf(buf, size, "(");
    for (k = 0; k < nd && used < size; ++k)
        used += (size_t)snprintf(buf + used, size - used, k ? ", %lld" : "%lld%s",
                                 (long long)PyArray_DIMS(a)[k], nd == 1 ? "," : "");
    if (used < size) snprintf(buf + used, size - used, ")");
    return buf;
}

/* rows of an (n,) or (N, n) array: sets *batched; -1 with an exception set */
static Py_ssize_t rows_of(PyArrayObject *a, int width, const char *arg, int *batched) {
    int nd = PyArray_NDIM(a);
    npy_intp *dims = PyArray_DIMS(a);
    if (nd == 1 && dims[0] == width) {
        *batched = 0;
        return 1;
    }
    if (nd == 2 && dims[1] == width) {
        *batched = 1;
        return dims[0];
    }
    char buf[160];
    PyErr_Format(PyExc_ValueError, "%s: expected shape (%d,) or (N, %d), got shape %s", arg, width,
                 width, shape_text(a, buf, sizeof buf));
    return -1;
}

static int check_finite_data(const double *p, npy_intp n, const char *arg, int width) {
    for (npy_intp k = 0; k < n; ++k) {
        if (!isfinite(p[k])) {
            PyObject *v = PyFloat_FromDouble(p[k]);
            PyErr_Format(PyExc_ValueError, "%s: non-finite value %R at row %zd, column %d", arg, v,
                         (Py_ssize_t)(k / width), (int)(k % width));
            Py_XDECREF(v);
            return -1;
        }
    }
    return 0;
}

static int check_finite(PyArrayObject *a, const char *arg, int width) {
    return check_finite_data((const double *)PyArray_DATA(a), PyArray_SIZE(a), arg, width);
}

/* One input of shape (width,) or (N, width).  A list or tuple of `width` Python floats or
 * ints (one configuration, as users write them) is read straight into `buf`, without
 * numpy; anything else goes through as_f64. */
typedef struct {
    PyArrayObject *arr; /* owned, or NULL when read into buf */
    double buf[4];
    const double *data;
    Py_ssize_t n;
    int batched;
} input_t;

static int read_input(PyObject *o, int width, const char *arg, input_t *in) {
    in->arr = NULL;
    if ((PyList_CheckExact(o) || PyTuple_CheckExact(o)) && PySequence_Fast_GET_SIZE(o) == width &&
        width <= 4) {
        PyObject **items = PySequence_Fast_ITEMS(o);
        int k;
        for (k = 0; k < width; ++k) {
            PyObject *x = items[k];
            if (PyFloat_CheckExact(x)) in->buf[k] = PyFloat_AS_DOUBLE(x);
            else if (PyLong_CheckExact(x)) {
                in->buf[k] = PyLong_AsDouble(x);
                if (in->buf[k] == -1.0 && PyErr_Occurred()) break; /* too large: numpy says so */
            } else break;
        }
        if (k == width) {
            in->data = in->buf;
            in->n = 1;
            in->batched = 0;
            return 0;
        }
        PyErr_Clear();
    }
    if (!(in->arr = as_f64(o, arg))) return -1;
    if ((in->n = rows_of(in->arr, width, arg, &in->batched)) < 0) return -1;
    in->data = (const double *)PyArray_DATA(in->arr);
    return 0;
}

/* A real number (flexjac_args.h is_real_number): never a bool, a complex or a timedelta. */
static int number_arg(PyObject *o, const char *arg, double *value) {
    if (!is_real_number(o)) {
        PyErr_Format(PyExc_ValueError, "%s must be a number (real: not a bool, complex or text), got %R",
                     arg, o);
        return -1;
    }
    *value = PyFloat_AsDouble(o);
    if (*value == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        PyErr_Format(PyExc_ValueError, "%s must be a real number, got %R", arg, o);
        return -1;
    }
    return 0;
}

#if FLEXJAC_HAS_PIPELINE
/* The pipeline and eq. (4) are the generated C API's (derive/planar/c_api.py): the binding
 * checks and converts its arguments, then calls FN(pipeline) and FN(step) per row. */
#include "flexjac_api.c"
#include "flexjac_slots.h" /* layout: FlexionInfo made in C */

/* The arguments both entry points share, checked once.  Owns its converted arrays. */
typedef struct {
    input_t w, t, h;
    const double *wrist, *tip, *hint;
    double length, tol;
    int batched;   /* the poses had a leading axis */
    Py_ssize_t n;  /* configurations to evaluate (0 for an empty batch) */
    Py_ssize_t nh; /* 0: one port_hint for all, else one per row */
} pipeline_args;

/* Row i's port_hint: none, the one for every row, or row i's own. */
static inline const double *hint_row(const pipeline_args *p, Py_ssize_t i) {
    return p->hint ? p->hint + (p->nh ? 2 * i : 0) : NULL;
}

static void release(pipeline_args *p) {
    Py_XDECREF(p->w.arr);
    Py_XDECREF(p->t.arr);
    Py_XDECREF(p->h.arr);
}

/* wrist (3,)/(N,3), tip likewise, length > 0, hint None/(2,)/(N,2), tol >= 0; all finite,
 * wrist and tip apart.  Returns -1 with a ValueError naming the argument. */
static int parse_pipeline(PyObject *wrist, PyObject *tip, PyObject *length, PyObject *hint,
                          PyObject *tol, pipeline_args *p) {
    p->w.arr = p->t.arr = p->h.arr = NULL;
    p->hint = NULL;
    p->nh = 0;
    Py_ssize_t nt;
    int bt;
    if (number_arg(length, "length", &p->length)) return -1;
    if (!(p->length > 0.0) || !isfinite(p->length)) {
        PyErr_Format(PyExc_ValueError, "length must be a finite number > 0 (m), got %R", length);
        return -1;
    }
    if (number_arg(tol, "bending_tol", &p->tol)) return -1;
    if (!(p->tol >= 0.0) || !isfinite(p->tol)) {
        PyErr_Format(PyExc_ValueError, "bending_tol must be a finite number >= 0, got %R", tol);
        return -1;
    }
    if (read_input(wrist, 3, "wrist_pose", &p->w) || read_input(tip, 3, "tip_pose", &p->t)) return -1;
    p->n = p->w.n, p->batched = p->w.batched, nt = p->t.n, bt = p->t.batched;
    if (p->batched != bt || p->n != nt) {
        PyErr_Format(PyExc_ValueError, "wrist_pose has %s but tip_pose has %s",
                     p->batched ? "a leading batch axis" : "one pose",
                     bt ? "a leading batch axis" : "one pose");
        if (p->batched && bt)
            PyErr_Format(PyExc_ValueError, "wrist_pose has %zd rows but tip_pose has %zd", p->n, nt);
        return -1;
    }
    if (hint != Py_None) {
        int bh;
        if (read_input(hint, 2, "port_hint", &p->h)) return -1;
        p->nh = p->h.n, bh = p->h.batched;
        if (!bh) p->nh = 0;
        else if (!p->batched || p->nh != p->n) {
            PyErr_Format(PyExc_ValueError, "port_hint has %zd rows but the poses have %zd", p->nh,
                         p->batched ? p->n : (Py_ssize_t)0);
            return -1;
        }
        if (check_finite_data(p->h.data, 2 * p->h.n, "port_hint", 2)) return -1;
        p->hint = p->h.data;
    }
    if (check_finite_data(p->w.data, 3 * p->n, "wrist_pose", 3) ||
        check_finite_data(p->t.data, 3 * p->n, "tip_pose", 3))
        return -1;
    p->wrist = p->w.data;
    p->tip = p->t.data;
    for (Py_ssize_t i = 0; i < p->n; ++i) {
        const double *w = p->wrist + 3 * i, *t = p->tip + 3 * i;
        double chord = hypot(t[0] - w[0], t[1] - w[1]);
        if (chord <= 1e-12 * p->length) {
            PyObject *c = PyFloat_FromDouble(chord), *l = PyFloat_FromDouble(p->length);
            if (chord == 0.0)
                PyErr_Format(PyExc_ValueError, "wrist_pose and tip_pose coincide at row %zd: the "
                             "chord angle (eq. 9) is undefined", i);
            else  /* e.g. a length in mm: say both numbers */
                PyErr_Format(PyExc_ValueError, "wrist_pose and tip_pose are %R m apart at row %zd, "
                             "less than 1e-12 of length %R m: the chord angle (eq. 9) is undefined "
                             "(is length in m?)", c, i, l);
            Py_XDECREF(c);
            Py_XDECREF(l);
            return -1;
        }
    }
    return 0;
}

/* An optional output buffer: None, or a writeable aligned native C-contiguous array of
 * `type` with `size` entries. */
static int out_buffer(PyObject *o, int type, npy_intp size, const char *what, void **data) {
    *data = NULL;
    if (o == Py_None) return 0;
    PyArrayObject *a = (PyArrayObject *)o;
    if (!PyArray_Check(o) || PyArray_TYPE(a) != type || PyArray_SIZE(a) != size ||
        !PyArray_ISCARRAY(a) || !PyArray_ISNOTSWAPPED(a)) {
        PyErr_Format(PyExc_TypeError, "%s: expected a writeable contiguous array of %zd entries",
                     what, (Py_ssize_t)size);
        return -1;
    }
    *data = PyArray_DATA(a);
    return 0;
}

/* flexion_jacobian(wrist, tip, length, hint, tol, codes, estimate[, defer_rows]) -> J
 * codes: None or int32 (N,) to fill; estimate: None or float64 (N, 7). With
 * codes None an unresolvable configuration raises FlexionError.  defer_rows > 0: a batch
 * of at least that many rows given as one C-contiguous float64 array returns
 * NotImplemented at once (the caller sends it through the SIMD loop), so that the
 * single-call path needs no dispatch test in Python. */
static PyObject *py_flexion_jacobian(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 7 && nargs != 8) {
        PyErr_SetString(PyExc_TypeError, "flexion_jacobian takes 7 or 8 arguments");
        return NULL;
    }
    /* codes True: "info mode": the codes, their validity, the pivot port and the estimate
     * are allocated and returned here, (J, codes, valid, port, estimate, batched), so that
     * return_info=True costs one call */
    const int info = args[5] == Py_True;
    if (nargs == 8 && (args[5] == Py_None || info)) {
        Py_ssize_t defer = PyLong_AsSsize_t(args[7]), rows = -1;
        if (defer == -1 && PyErr_Occurred()) return NULL;
        PyObject *w = args[0];
        if (PyArray_Check(w) && PyArray_NDIM((PyArrayObject *)w) == 2)
            rows = PyArray_DIMS((PyArrayObject *)w)[0];
        else if (PyList_CheckExact(w) || PyTuple_CheckExact(w))
            rows = PySequence_Fast_GET_SIZE(w);
        if (defer > 0 && rows >= defer) Py_RETURN_NOTIMPLEMENTED;
    }
    pipeline_args p;
    if (parse_pipeline(args[0], args[1], args[2], args[3], args[4], &p)) {
        release(&p);
        return NULL;
    }
    Py_ssize_t n = p.n;
    int *codes;
    double *est_out;
    PyObject *codes_arr = NULL, *est_arr = NULL, *port_arr = NULL, *valid_arr = NULL;
    npy_bool *valid = NULL;
    int code_local[1];
    if (info) {
        npy_intp cd[1] = {n}, ed[2] = {n, 7}, pd[2] = {n, 2};
        /* one configuration: its code comes back as a number, no array for it */
        codes_arr = p.batched ? PyArray_SimpleNew(1, cd, NPY_INT32) : Py_None;
        valid_arr = p.batched ? PyArray_SimpleNew(1, cd, NPY_BOOL) : Py_None;
        if (!p.batched) {
            Py_INCREF(Py_None);
            Py_INCREF(Py_None);
        }
        est_arr = PyArray_SimpleNew(2, ed, NPY_DOUBLE);
        port_arr = p.batched ? PyArray_SimpleNew(2, pd, NPY_DOUBLE) : PyArray_SimpleNew(1, pd + 1, NPY_DOUBLE);
        if (!codes_arr || !valid_arr || !est_arr || !port_arr) {
            Py_XDECREF(codes_arr);
            Py_XDECREF(valid_arr);
            Py_XDECREF(est_arr);
            Py_XDECREF(port_arr);
            release(&p);
            return NULL;
        }
        if (p.batched) valid = (npy_bool *)PyArray_DATA((PyArrayObject *)valid_arr);
        codes = p.batched ? (int *)PyArray_DATA((PyArrayObject *)codes_arr) : code_local;
        est_out = (double *)PyArray_DATA((PyArrayObject *)est_arr);
    } else if (out_buffer(args[5], NPY_INT32, n, "codes", (void **)&codes) ||
               out_buffer(args[6], NPY_DOUBLE, 7 * n, "estimate", (void **)&est_out)) {
        release(&p);
        return NULL;
    }
    npy_intp dims[3] = {n, 2, 2};
    PyObject *J = p.batched ? PyArray_SimpleNew(3, dims, NPY_DOUBLE) : PyArray_SimpleNew(2, dims + 1, NPY_DOUBLE);
    if (!J) {
        release(&p);
        return NULL;
    }
    double *jd = (double *)PyArray_DATA((PyArrayObject *)J);
    Py_ssize_t bad = -1;
    int bad_code = 0;
    FLEXJAC_BEGIN_ROWS(n)
    for (Py_ssize_t i = 0; i < n; ++i) {
        int code = FN(pipeline)(p.wrist + 3 * i, p.tip + 3 * i, p.length, hint_row(&p, i), p.tol,
                                jd + 4 * i, est_out ? est_out + 7 * i : NULL);
        if (codes) codes[i] = code;
        else if (!flexjac_path_valid(code) && bad < 0) { bad = i; bad_code = code; }
    }
    FLEXJAC_END_ROWS
    if (info) { /* the port each Jacobian pivots about (flexjac_pivot) and whether it is valid */
        double *port = (double *)PyArray_DATA((PyArrayObject *)port_arr);
        for (Py_ssize_t i = 0; i < n; ++i) {
            const int pivot = flexjac_pivot(codes[i]);
            const double *h = hint_row(&p, i);
            const double *src = pivot == FLEXJAC_PIVOT_ESTIMATE ? est_out + 7 * i + 3
                                : pivot == FLEXJAC_PIVOT_HINT ? h : NULL;
            port[2 * i] = src ? src[0] : NAN;
            port[2 * i + 1] = src ? src[1] : NAN;
            if (valid) valid[i] = (npy_bool)flexjac_path_valid(codes[i]);
        }
    }
    const int batched = p.batched;
    release(&p);
    if (bad >= 0) {
        Py_DECREF(J);
        PyErr_Format(FlexionError, "configuration %zd: %s", bad, FN(status_reason)(bad_code));
        return NULL;
    }
    if (info) {
        PyObject *code_out = codes_arr, *valid_out = valid_arr;
        if (!batched) { /* one configuration: the code as a number, valid as a bool */
            code_out = PyLong_FromLong(codes[0]);
            valid_out = PyBool_FromLong(flexjac_path_valid(codes[0]));
            Py_DECREF(codes_arr);
            Py_DECREF(valid_arr);
        }
        return Py_BuildValue("(NNNNNO)", J, code_out, valid_out, port_arr, est_arr,
                             batched ? Py_True : Py_False);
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
    input_t g;
    PyArrayObject *ar = NULL;
    PyObject *step = NULL;
    g.arr = NULL;
    if (parse_pipeline(args[0], args[1], args[2], args[4], args[5], &p)) goto done;
    Py_ssize_t nj = 0, n = p.n;
    if (read_input(args[3], 2, "target_position", &g)) goto done;
    if (g.batched != p.batched || g.n != n) {
        PyErr_Format(PyExc_ValueError, "target_position has %zd rows but the poses have %zd",
                     g.batched ? g.n : (Py_ssize_t)0, p.batched ? n : (Py_ssize_t)0);
        goto done;
    }
    if (check_finite_data(g.data, 2 * g.n, "target_position", 2)) goto done;
    const double *jr = NULL;
    if (args[6] != Py_None) {
        if (!(ar = as_f64(args[6], "robot_jacobian"))) goto done;
        int nd = PyArray_NDIM(ar);
        npy_intp *d = PyArray_DIMS(ar);
        if (!((nd == 2 && d[0] == 2 && d[1] == 2) ||
              (nd == 3 && p.batched && d[0] == n && d[1] == 2 && d[2] == 2))) {
            char buf[160];
            PyErr_Format(PyExc_ValueError, "robot_jacobian: expected shape (2, 2) or (N, 2, 2) with "
                         "N = %zd, got shape %s", n, shape_text(ar, buf, sizeof buf));
            goto done;
        }
        if (check_finite(ar, "robot_jacobian", 4)) goto done;
        nj = nd == 3 ? d[0] : 0;
        jr = (const double *)PyArray_DATA(ar);
    }
    const double *t = p.tip;
    const double *gd = g.data;
    npy_intp dims[2] = {n, 2};
    step = p.batched ? PyArray_SimpleNew(2, dims, NPY_DOUBLE) : PyArray_SimpleNew(1, dims + 1, NPY_DOUBLE);
    if (!step) goto done;
    double *sd = (double *)PyArray_DATA((PyArrayObject *)step);
    Py_ssize_t bad = -1;
    int bad_code = 0;
    FLEXJAC_BEGIN_ROWS(n)
    for (Py_ssize_t i = 0; i < n; ++i) {
        const double *h = hint_row(&p, i);
        const double *r = jr ? jr + (nj ? 4 * i : 0) : NULL;
        int code = FN(step)(p.wrist + 3 * i, t + 3 * i, gd + 2 * i, p.length, h, p.tol, r,
                            sd + 2 * i, NULL);
        if (!flexjac_path_valid(code)) { bad = i; bad_code = code; break; }
    }
    FLEXJAC_END_ROWS
    if (bad >= 0) {
        Py_CLEAR(step);
        PyErr_Format(FlexionError, "configuration %zd: %s", bad, FN(status_reason)(bad_code));
    }
done:
    release(&p);
    Py_XDECREF(g.arr);
    Py_XDECREF(ar);
    return step;
}

/* public(): flexjac.flexion_jacobian and flexjac.controller_step as C callables
 * (flexjac._runtime.entry.c_entry makes them; the block says which: >= 1 flexion_jacobian, whose large
 * batches of `block` rows or more go back to Python for the SIMD loop, 0 controller_step).
 *
 * flexion_jacobian: a call (wrist, tip, length) with at most the keywords port_hint,
 * bending_tol and return_info (True or False) is what the Python function does with them:
 * flexion_jacobian(wrist, tip, length, port_hint, bending_tol, info, None, min_rows), whose
 * NotImplemented hands the call back; with return_info=True the info-mode tuple becomes
 * (J, FlexionInfo) as Model._with_info makes it, from `extra` = (FlexionInfo's layout
 * (csrc/flexjac_slots.h), Model._estimate_from, the path table) of the paper model.
 *
 * controller_step: a call (wrist, tip, target, length) with at most robot_jacobian, port_hint
 * and bending_tol is controller_step(wrist, tip, length, target, port_hint, bending_tol,
 * robot_jacobian), as the Python function calls it; a tip_pose None and the wrench keywords
 * (wrist_wrench, port_position, ei) are the Python function's.
 *
 * Any other keyword or value (workers, out, a return_info that is not a bool) is the Python
 * function's. */
#define PUBLIC_STATE_MODULE "flexjac._core.entry"
#include "flexjac_public.h" /* py_public */


/* controller_step's keywords, in the order of its arguments 4-6 */
static const char *const STEP_KEYWORDS[3] = {"port_hint", "bending_tol", "robot_jacobian"};

static PyObject *public_step(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                             const entry_state *s) {
    if (nargs != 4 || args[1] == Py_None) return NULL;
    PyObject *all[7] = {args[0], args[1], args[3], args[2], Py_None, s->tol_obj, Py_None};
    /* the wrench keywords, unknown names: the Python function's */
    if (read_keywords(kwnames, args + 4, STEP_KEYWORDS, 3, all + 4)) return NULL;
    return py_controller_step(NULL, all, 7);
}

/* flexion_jacobian's keywords: port_hint, bending_tol (its arguments 3-4), return_info */
static const char *const FAST_KEYWORDS[3] = {"port_hint", "bending_tol", "return_info"};

static PyObject *public_fast(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                             const entry_state *s) {
    if (s->block == 0) return public_step(args, nargs, kwnames, s);
    if (nargs != 3) return NULL;
    PyObject *all[8] = {args[0], args[1], args[2], Py_None, s->tol_obj, Py_None, Py_None, s->block_obj};
    PyObject *found[3] = {all[3], all[4], Py_False};
    /* other keywords, a return_info that is not a bool: the Python function's (its TypeError) */
    if (read_keywords(kwnames, args + 3, FAST_KEYWORDS, 3, found) ||
        (found[2] != Py_True && found[2] != Py_False))
        return NULL;
    all[3] = found[0], all[4] = found[1];
    const int info = found[2] == Py_True;
    const flexjac_layout *info_layout = NULL;
    if (info) {
        if (!PyTuple_Check(s->extra) || PyTuple_GET_SIZE(s->extra) != 3) return NULL;
        if (!(info_layout = layout_of(PyTuple_GET_ITEM(s->extra, 0), 6))) {
            PyErr_Clear(); /* no layout: the Python implementation makes the FlexionInfo */
            return NULL;
        }
        all[5] = Py_True;
    }
    PyObject *r = py_flexion_jacobian(NULL, all, 8);
    if (r == Py_NotImplemented) {
        Py_DECREF(r);
        return NULL;
    }
    if (!info || !r) return r;
    /* (J, FlexionInfo(codes, valid, port, (estimate_from, estimate, length, bending_tol,
     * batched), paths, None)): Model._with_info's construction, written into the slots */
    PyObject *v[6] = {Py_NewRef(PyTuple_GET_ITEM(r, 1)), Py_NewRef(PyTuple_GET_ITEM(r, 2)),
                      Py_NewRef(PyTuple_GET_ITEM(r, 3)),
                      PyTuple_Pack(5, PyTuple_GET_ITEM(s->extra, 1), PyTuple_GET_ITEM(r, 4), args[2], all[4],
                                   PyTuple_GET_ITEM(r, 5)),
                      Py_NewRef(PyTuple_GET_ITEM(s->extra, 2)), Py_NewRef(Py_None)};
    PyObject *info_obj = layout_make(info_layout, v), *pair = NULL;
    if (info_obj) pair = PyTuple_Pack(2, PyTuple_GET_ITEM(r, 0), info_obj);
    Py_XDECREF(info_obj);
    Py_DECREF(r);
    return pair;
}

static int public_block_ok(long block) {
    if (block < 0) {
        PyErr_SetString(PyExc_ValueError, "public: block must be >= 1 (flexion_jacobian's large batch) "
                                          "or 0 (controller_step)");
        return 0;
    }
    return 1;
}

#endif /* FLEXJAC_HAS_PIPELINE */

/* The function table entry args[0] names, after checking there are `want` arguments;
 * NULL with TypeError / IndexError set.  Shared by evaluate and call. */
static const entry_t *entry_of(PyObject *const *args, Py_ssize_t nargs, Py_ssize_t want,
                               const char *what) {
    if (nargs != want) {
        PyErr_Format(PyExc_TypeError, "%s takes %zd arguments", what, want);
        return NULL;
    }
    Py_ssize_t idx = PyLong_AsSsize_t(args[0]);
    if (idx < 0 || idx >= N_TABLE) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_IndexError, "no such function");
        return NULL;
    }
    return &TABLE[idx];
}

/* evaluate(index, inputs, out): out[i, :] = f(inputs[0][i or 0], ...). Inputs are
 * float64 C-contiguous 2-D arrays with N or 1 rows; out is (N, n_out). */
static PyObject *py_evaluate(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    const entry_t *e = entry_of(args, nargs, 3, "evaluate");
    if (!e) return NULL;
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
    npy_intp stride[MAX_IN];
    if (table_inputs(e, args[1], n_in, n, base, stride)) return NULL;
    table_rows(e, n_in, base, stride, (double *)PyArray_DATA(out), n_out, n);
    Py_RETURN_NONE;
}

/* call(index, inputs) -> (out, batched): the function `index` on its inputs as users give
 * them, checked here: each is (width,) or (N, width) real numbers (list, tuple or array; a
 * number where width is 1), all finite; the inputs with a leading axis share N, the others
 * are broadcast.  out is float64 (N, n_out), N = 1 and batched False when no input has an
 * axis.  A ValueError names the input (its name in the generated C), the row, the column.
 * The one-call path of the runtime (flexjac.wrench): no numpy conversion of a list input. */
static PyObject *py_call(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    const entry_t *e = entry_of(args, nargs, 2, "call");
    if (!e) return NULL;
    Py_ssize_t n_in = (Py_ssize_t)e->n_in(), used = 0, n = 1;
    if (!PyTuple_Check(args[1]) || PyTuple_GET_SIZE(args[1]) != n_in || n_in > MAX_IN) {
        PyErr_Format(PyExc_TypeError, "%s: expected a tuple of %zd inputs", e->name, n_in);
        return NULL;
    }
    input_t in[MAX_IN];
    const char *first = NULL;
    int batched = 0;
    PyObject *result = NULL;
    const double *base[MAX_IN];
    npy_intp stride[MAX_IN];
    for (Py_ssize_t k = 0; k < n_in; ++k) {
        PyObject *o = PyTuple_GET_ITEM(args[1], k);
        int width = (int)e->sparsity_in(k)[0];
        const char *name = e->name_in(k);
        in[k].arr = NULL;
        used = k + 1;
        if (width == 1 && !PyList_Check(o) && !PyTuple_Check(o) &&
            !(PyArray_Check(o) && PyArray_NDIM((PyArrayObject *)o) > 0)) {
            if (number_arg(o, name, in[k].buf)) goto done;
            in[k].data = in[k].buf, in[k].n = 1, in[k].batched = 0;
        } else if (read_input(o, width, name, &in[k])) {
            goto done;
        }
        if (check_finite_data(in[k].data, (npy_intp)width * in[k].n, name, width)) goto done;
        base[k] = in[k].data;
        stride[k] = in[k].batched ? width : 0;
        if (in[k].batched) {
            if (batched && in[k].n != n) {
                PyErr_Format(PyExc_ValueError, "%s has %zd rows but %s has %zd", name, in[k].n,
                             first, n);
                goto done;
            }
            batched = 1, n = in[k].n, first = name;
        }
    }
    casadi_int n_out = e->sparsity_out(0)[0];
    npy_intp dims[2] = {n, n_out};
    PyObject *out = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
    if (!out) goto done;
    table_rows(e, n_in, base, stride, (double *)PyArray_DATA((PyArrayObject *)out), n_out, n);
    result = Py_BuildValue("(NO)", out, batched ? Py_True : Py_False);
done:
    for (Py_ssize_t k = 0; k < used; ++k) Py_XDECREF(in[k].arr);
    return result;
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
#if FLEXJAC_HAS_PIPELINE
    FASTCALL("flexion_jacobian", py_flexion_jacobian, "the pipeline"),
    FASTCALL("controller_step", py_controller_step, "eq. (4)"),
    FASTCALL("public", py_public, "flexion_jacobian or controller_step as a C callable: the common "
                                  "call in C, the rest the Python implementation's"),
    LAYOUT_METHOD,
#endif
    FASTCALL("evaluate", py_evaluate, "batched generated function"),
    FASTCALL("call", py_call, "checked call on user inputs"),
    {"functions", py_functions, METH_NOARGS, "(name, input sizes, output size) per function"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, STR(FLEXJAC_MODULE), NULL, -1, METHODS};

PyMODINIT_FUNC CAT(PyInit_, FLEXJAC_MODULE)(void) {
    import_array();
    PyObject *m = module_create(&MODULE, (module_constant[]){{"source_hash", FLEXJAC_SOURCE_HASH},
                                                             {"api_hash", FLEXJAC_API_HASH},
                                                             {"prefix", STR(FLEXJAC_PREFIX)},
                                                             {NULL}});
    if (!m) return NULL;
    /* The exception class is the runtime's own, so both backends raise the same. */
    PyObject *errors = PyImport_ImportModule("flexjac._runtime.errors");
    if (!errors) return NULL;
    FlexionError = PyObject_GetAttrString(errors, "FlexionError");
    Py_DECREF(errors);
    if (!FlexionError) return NULL;
    PyObject *reasons = PyTuple_New(FLEXJAC_N_PATHS);
    for (int i = 0; i < FLEXJAC_N_PATHS; ++i)
        PyTuple_SET_ITEM(reasons, i, PyUnicode_FromString(flexjac_path_reason(i)));
    PyModule_AddObject(m, "path_reasons", reasons);
    return m;
}
