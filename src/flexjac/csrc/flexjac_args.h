/* The argument readers the four bindings share (flexjac._core and its kin, flexjac._batch,
 * flexjac._threed, flexjac._wrench_fast): what an array must be for a binding to read it in
 * place, and the count of positional arguments.  Each binding's own readers (conversions,
 * its fast paths' lists and tuples) stay beside the calls that need their semantics.
 *
 * The including file includes Python.h and numpy's arrayobject.h before this header. */
#ifndef FLEXJAC_ARGS_H
#define FLEXJAC_ARGS_H

/* An aligned, native, C-contiguous float64 array: read in place. */
static inline int is_f64_c(PyObject *o) {
    return PyArray_Check(o) && PyArray_TYPE((PyArrayObject *)o) == NPY_DOUBLE &&
           PyArray_ISCARRAY_RO((PyArrayObject *)o) && PyArray_ISNOTSWAPPED((PyArrayObject *)o);
}

/* Such an array of shape (N, width), any N. */
static inline int is_f64_2d(PyObject *o, npy_intp width) {
    return is_f64_c(o) && PyArray_NDIM((PyArrayObject *)o) == 2 &&
           PyArray_DIMS((PyArrayObject *)o)[1] == width;
}

/* A real number as flexjac takes one: a Python int or float, a numpy integer or floating
 * scalar, or a 0-d integer or floating array.  Never a bool (numpy's either), a complex (whose
 * imaginary part a conversion drops), a timedelta (a numpy integer subclass) or text. */
static inline int is_real_number(PyObject *o) {
    if (PyBool_Check(o)) return 0;
    if (PyFloat_Check(o) || PyLong_Check(o)) return 1;
    if (PyArray_IsScalar(o, Timedelta)) return 0;
    if (PyArray_IsScalar(o, Integer) || PyArray_IsScalar(o, Floating)) return 1;
    if (PyArray_Check(o) && PyArray_NDIM((PyArrayObject *)o) == 0) {
        int t = PyArray_TYPE((PyArrayObject *)o);
        return PyTypeNum_ISINTEGER(t) || PyTypeNum_ISFLOAT(t);
    }
    return 0;
}

/* 0 when lo <= nargs <= hi, else -1 with a TypeError that says `usage`. */
static inline int arg_count(Py_ssize_t nargs, Py_ssize_t lo, Py_ssize_t hi, const char *usage) {
    if (nargs >= lo && nargs <= hi) return 0;
    PyErr_SetString(PyExc_TypeError, usage);
    return -1;
}

#endif
