/* A result dataclass (slots=True) made in C: its instance allocated and its slots written
 * directly, as its generated __init__ writes them, without a Python frame.
 *
 * Why: a single call's result object cost more than its computation: a dataclass __init__
 * and an instance dict are Python work per field (docs/performance.md has the profile).
 *
 * layout(cls, names) -> a capsule: where each named field lives in cls's instances, checked once
 * (each name a member slot of cls itself, an object slot inside the instance).  The capsule holds
 * cls; a call is given the capsule, so there is no state but the caller's.
 *
 * The including file defines nothing; it adds LAYOUT_METHOD to its method table, and includes
 * numpy's arrayobject.h before this header. */
#ifndef FLEXJAC_SLOTS_H
#define FLEXJAC_SLOTS_H
#include <Python.h>
#include <structmember.h>
#include <string.h>
#include <numpy/arrayscalars.h> /* after numpy/arrayobject.h, which the including file has */

#if PY_VERSION_HEX >= 0x030C0000
#define FLEXJAC_T_OBJECT_EX Py_T_OBJECT_EX
#else
#define FLEXJAC_T_OBJECT_EX T_OBJECT_EX
#endif

#define FLEXJAC_LAYOUT_MAX 16
#define FLEXJAC_LAYOUT_NAME "flexjac.layout"

typedef struct {
    PyTypeObject *cls; /* a strong reference */
    Py_ssize_t n;
    Py_ssize_t offset[FLEXJAC_LAYOUT_MAX];
} flexjac_layout;

static void layout_free(PyObject *capsule) {
    flexjac_layout *l = PyCapsule_GetPointer(capsule, FLEXJAC_LAYOUT_NAME);
    if (!l) return;
    Py_XDECREF(l->cls);
    PyMem_Free(l);
}

static PyObject *py_layout(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (nargs != 2 || !PyType_Check(args[0]) || !PyTuple_Check(args[1]) ||
        PyTuple_GET_SIZE(args[1]) > FLEXJAC_LAYOUT_MAX) {
        PyErr_Format(PyExc_TypeError, "layout(cls, names): a class and a tuple of at most %d names",
                     FLEXJAC_LAYOUT_MAX);
        return NULL;
    }
    PyTypeObject *cls = (PyTypeObject *)args[0];
    const Py_ssize_t n = PyTuple_GET_SIZE(args[1]);
    flexjac_layout *l = PyMem_Calloc(1, sizeof *l);
    if (!l) return PyErr_NoMemory();
    l->n = n;
    for (Py_ssize_t k = 0; k < n; ++k) {
        PyObject *name = PyTuple_GET_ITEM(args[1], k);
        PyObject *d = PyUnicode_Check(name) ? PyDict_GetItemWithError(cls->tp_dict, name) : NULL;
        const PyMemberDef *m = d && Py_IS_TYPE(d, &PyMemberDescr_Type)
                                   ? ((PyMemberDescrObject *)d)->d_member : NULL;
        if (!m || m->type != FLEXJAC_T_OBJECT_EX || (m->flags & READONLY) ||
            m->offset < (Py_ssize_t)sizeof(PyObject) ||
            m->offset + (Py_ssize_t)sizeof(PyObject *) > cls->tp_basicsize ||
            m->offset % (Py_ssize_t)sizeof(PyObject *)) {
            if (!PyErr_Occurred())
                PyErr_Format(PyExc_TypeError, "layout: %R is not an object slot of %s (a dataclass "
                             "with slots=True)", name, cls->tp_name);
            PyMem_Free(l);
            return NULL;
        }
        l->offset[k] = m->offset;
    }
    l->cls = (PyTypeObject *)Py_NewRef(cls);
    PyObject *capsule = PyCapsule_New(l, FLEXJAC_LAYOUT_NAME, layout_free);
    if (!capsule) {
        Py_DECREF(cls);
        PyMem_Free(l);
    }
    return capsule;
}

#define LAYOUT_METHOD                                                                         \
    {"layout", (PyCFunction)(void (*)(void))py_layout, METH_FASTCALL,                         \
     "layout(cls, names) -> capsule: where the named slots of the dataclass cls (slots=True) " \
     "are, for the C functions that make its instances"}

/* The layout of n fields in the capsule, else NULL (TypeError set). */
static const flexjac_layout *layout_of(PyObject *capsule, Py_ssize_t n) {
    const flexjac_layout *l = PyCapsule_CheckExact(capsule)
                                  ? PyCapsule_GetPointer(capsule, FLEXJAC_LAYOUT_NAME) : NULL;
    if (l && l->n == n) return l;
    PyErr_Clear();
    PyErr_Format(PyExc_TypeError, "expected a layout() capsule of %zd fields", n);
    return NULL;
}

/* The field values of the result objects, as the Python implementations make them: a numpy
 * float64 scalar, a new float64 array of `n` values with shape `dims` (ndim 1 or 2).  NULL with
 * the error set when allocation fails (layout_make then fails too). */
static PyObject *result_float64(double v) {
    PyObject *o = PyArrayScalar_New(Double);
    if (o) PyArrayScalar_ASSIGN(o, Double, v);
    return o;
}

static PyObject *result_array(int nd, npy_intp *dims, const double *v) {
    PyObject *o = PyArray_SimpleNew(nd, dims, NPY_DOUBLE);
    if (o) memcpy(PyArray_DATA((PyArrayObject *)o), v, (size_t)PyArray_SIZE((PyArrayObject *)o) * sizeof(double));
    return o;
}

/* An instance of l->cls with its slots set to values[0..n) (new references, all taken, also
 * on failure: NULL with the error set). */
static PyObject *layout_make(const flexjac_layout *l, PyObject **values) {
    PyObject *obj = l->cls->tp_alloc(l->cls, 0); /* zeroed: every slot NULL until set */
    for (Py_ssize_t k = 0; k < l->n; ++k) {
        if (obj && values[k]) *(PyObject **)((char *)obj + l->offset[k]) = values[k];
        else Py_XDECREF(values[k]);
    }
    if (!obj) return NULL;
    for (Py_ssize_t k = 0; k < l->n; ++k)
        if (!values[k]) { /* a value that could not be made: its error is set */
            Py_DECREF(obj);
            return NULL;
        }
    return obj;
}

#endif
