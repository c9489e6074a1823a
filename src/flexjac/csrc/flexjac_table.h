/* The generated functions of an artifact (CasADi's C: its FUNCTION_LIST) as a table, and the
 * loop that runs one of them on rows: for the bindings that evaluate them by index
 * (flexjac_ext.c, flexjac_threed_ext.c).
 *
 * The including file defines FLEXJAC_TABLE_LIST (the generated <prefix>FUNCTION_LIST) and
 * includes the generated C, flexjac_gil.h and flexjac_args.h before this header. */
#ifndef FLEXJAC_TABLE_H
#define FLEXJAC_TABLE_H

typedef int (*casadi_fn)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef struct {
    const char *name;
    casadi_fn fn;
    casadi_int (*n_in)(void);
    const casadi_int *(*sparsity_in)(casadi_int);
    const casadi_int *(*sparsity_out)(casadi_int);
    const char *(*name_in)(casadi_int);
} entry_t;

#define ENTRY(f) {#f, f, CAT(f, _n_in), CAT(f, _sparsity_in), CAT(f, _sparsity_out), CAT(f, _name_in)},
static const entry_t TABLE[] = {FLEXJAC_TABLE_LIST(ENTRY)};
#define N_TABLE ((Py_ssize_t)(sizeof(TABLE) / sizeof(TABLE[0])))
#define MAX_IN 8

/* The n_in inputs of `inputs` (a tuple) for n rows: each float64 C-contiguous (n or 1, width),
 * its data in base[k], its row stride in stride[k] (0 for one row shared by all).  0, or -1
 * with a ValueError that names the input. */
static int table_inputs(const entry_t *e, PyObject *inputs, Py_ssize_t n_in, npy_intp n,
                        const double **base, npy_intp *stride) {
    for (Py_ssize_t k = 0; k < n_in; ++k) {
        PyObject *o = PyTuple_GET_ITEM(inputs, k);
        casadi_int width = e->sparsity_in(k)[0];
        if (!is_f64_2d(o, width) ||
            (PyArray_DIMS((PyArrayObject *)o)[0] != n && PyArray_DIMS((PyArrayObject *)o)[0] != 1)) {
            PyErr_Format(PyExc_ValueError, "%s: input %zd must be float64 (N or 1, %lld)", e->name, k,
                         (long long)width);
            return -1;
        }
        base[k] = (const double *)PyArray_DATA((PyArrayObject *)o);
        stride[k] = PyArray_DIMS((PyArrayObject *)o)[0] == 1 ? 0 : width;
    }
    return 0;
}

/* out[i, :] = e(row i of each input) for i < n (base and stride as table_inputs makes them),
 * without the GIL from FLEXJAC_GIL_ROWS rows on. */
static void table_rows(const entry_t *e, Py_ssize_t n_in, const double *const *base,
                       const npy_intp *stride, double *out, casadi_int n_out, npy_intp n) {
    FLEXJAC_BEGIN_ROWS(n)
    const casadi_real *arg[MAX_IN];
    casadi_real *res[1];
    for (npy_intp i = 0; i < n; ++i) {
        for (Py_ssize_t k = 0; k < n_in; ++k) arg[k] = base[k] + i * stride[k];
        res[0] = out + i * n_out;
        e->fn(arg, res, 0, 0, 0);
    }
    FLEXJAC_END_ROWS
}

#endif
