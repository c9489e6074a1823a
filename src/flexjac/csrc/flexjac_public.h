/* public(): a public Python function as a C callable, for the bindings whose common call is
 * worth a C entry: flexjac._core (flexion_jacobian, controller_step), flexjac._wrench_fast
 * (estimate_from_wrench) and flexjac._threed (flexion_jacobian_3d, orientation_jacobian).  The
 * common call in C, every other call the Python implementation's.  No state but each
 * function's own, set when public() makes it.
 *
 * The including file defines, before including this header:
 *   PUBLIC_STATE_MODULE   the name of the functions' state modules (a string literal);
 * and after it (they are declared here):
 *   public_fast(args, nargs, kwnames, s)
 *                         a call with nargs positional arguments (args[nargs...] the values of
 *                         the keywords kwnames, NULL for none): a new result; or NULL with an
 *                         exception set (the error the Python implementation would raise for
 *                         these arguments); or NULL without one: the call is the Python
 *                         implementation's (every keyword the binding does not take itself);
 *   public_block_ok(b)    1 when `block` (public()'s fourth argument, passed to public_fast in
 *                         s->block) is usable, else 0 with an exception set. */
#ifndef FLEXJAC_PUBLIC_H
#define FLEXJAC_PUBLIC_H
#include <string.h>

/* The builtin function's `self` is a small module object of its own whose state holds the
 * Python implementation, the default bending_tol and the block, as numbers and as the objects
 * public() was given (a binding whose fast path takes Python objects passes those on), and
 * `extra`, public()'s optional seventh argument (the binding's own, None if not given): a
 * module (not a tuple) so the function's repr, help() and pickling are those of a plain
 * module-level function (pickle by reference to __module__.__name__).  The state is set once
 * when public() makes the function and only read afterwards. */
typedef struct {
    PyObject *impl, *tol_obj, *block_obj, *extra;
    double tol;
    long block;
} entry_state;

static PyObject *public_fast(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                             const entry_state *s);

/* key == name: a keyword is an ASCII str (its length, then its bytes, cheaper than
 * PyUnicode_CompareWithASCIIString's general loop); anything else the general comparison */
static inline int key_is(PyObject *key, const char *name) {
    if (!PyUnicode_IS_COMPACT_ASCII(key)) return PyUnicode_CompareWithASCIIString(key, name) == 0;
    const size_t n = strlen(name);
    return (size_t)PyUnicode_GET_LENGTH(key) == n && memcmp(PyUnicode_DATA(key), name, n) == 0;
}

/* The keywords of a call (kwnames; their values at `values`), each one of the n `names`: the
 * value of names[i] into found[i], which is left as it is for a name not given.  0, or -1 at
 * the first keyword not among them: the call is then the Python implementation's. */
static inline int read_keywords(PyObject *kwnames, PyObject *const *values, const char *const *names,
                                int n, PyObject **found) {
    if (!kwnames) return 0;
    const Py_ssize_t nk = PyTuple_GET_SIZE(kwnames);
    for (Py_ssize_t k = 0; k < nk; ++k) {
        PyObject *key = PyTuple_GET_ITEM(kwnames, k);
        int i = 0;
        while (i < n && !key_is(key, names[i])) ++i;
        if (i == n) return -1;
        found[i] = values[k];
    }
    return 0;
}

static int public_block_ok(long block);

/* The state's objects, for the garbage collector's visit and clear. */
#define ENTRY_OBJECTS(X) X(impl) X(tol_obj) X(block_obj) X(extra)

static int entry_traverse(PyObject *m, visitproc visit, void *arg) {
    entry_state *s = PyModule_GetState(m);
#define VISIT_(f) Py_VISIT(s->f);
    ENTRY_OBJECTS(VISIT_)
#undef VISIT_
    return 0;
}

static int entry_clear(PyObject *m) {
    entry_state *s = PyModule_GetState(m);
#define CLEAR_(f) Py_CLEAR(s->f);
    ENTRY_OBJECTS(CLEAR_)
#undef CLEAR_
    return 0;
}

/* The common call (the positional arguments and keywords the binding takes) in C; every other
 * call, and every configuration the fast path does not answer, is the Python implementation's,
 * so its results, errors and messages are unchanged. */
static PyObject *entry_call(PyObject *self, PyObject *const *args, size_t nargsf, PyObject *kwnames) {
    entry_state *s = PyModule_GetState(self);
    if (!s->impl) { /* cleared: only while the interpreter shuts down */
        PyErr_SetString(PyExc_RuntimeError, PUBLIC_STATE_MODULE ": the function was finalized");
        return NULL;
    }
    PyObject *result = public_fast(args, PyVectorcall_NARGS(nargsf),
                                   kwnames && PyTuple_GET_SIZE(kwnames) ? kwnames : NULL, s);
    if (result || PyErr_Occurred()) return result;
    return PyObject_Vectorcall(s->impl, args, nargsf, kwnames);
}

/* public(name, python_impl, bending_tol, block, module, doc[, extra]) -> builtin function.  doc is the
 * ml_doc: a text signature ("name(...)\n--\n\n") and the docstring.  The PyMethodDef, the
 * PyModuleDef of the state module and both strings are allocated here and never freed: the
 * function lives as long as the interpreter (made once per public function). */
static PyObject *py_public(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if ((nargs != 6 && nargs != 7) || !PyUnicode_Check(args[0]) || !PyCallable_Check(args[1]) ||
        !PyFloat_Check(args[2]) || !PyLong_Check(args[3]) || !PyUnicode_Check(args[4]) ||
        !PyUnicode_Check(args[5])) {
        PyErr_SetString(PyExc_TypeError, "public(name: str, python_impl: callable, bending_tol: float, "
                                         "block: int, module: str, doc: str[, extra])");
        return NULL;
    }
    long block = PyLong_AsLong(args[3]);
    if (PyErr_Occurred() || !public_block_ok(block)) return NULL;
    Py_ssize_t n_name, n_doc;
    const char *name = PyUnicode_AsUTF8AndSize(args[0], &n_name);
    const char *doc = PyUnicode_AsUTF8AndSize(args[5], &n_doc);
    if (!name || !doc) return NULL;
    struct {
        PyMethodDef method;
        PyModuleDef module;
    } *defs = PyMem_Calloc(1, sizeof(*defs) + (size_t)n_name + (size_t)n_doc + 2);
    if (!defs) return PyErr_NoMemory();
    char *name_copy = (char *)(defs + 1), *doc_copy = name_copy + n_name + 1;
    memcpy(name_copy, name, (size_t)n_name + 1);
    memcpy(doc_copy, doc, (size_t)n_doc + 1);
    defs->method = (PyMethodDef){name_copy, (PyCFunction)(void (*)(void))entry_call,
                                 METH_FASTCALL | METH_KEYWORDS, doc_copy};
    defs->module = (PyModuleDef){PyModuleDef_HEAD_INIT, PUBLIC_STATE_MODULE, NULL,
                                 sizeof(entry_state), NULL, NULL, entry_traverse, entry_clear, NULL};
    PyObject *state = PyModule_Create(&defs->module);
    if (!state) return NULL; /* defs leak: a public() that fails */
    entry_state *s = PyModule_GetState(state);
    s->impl = Py_NewRef(args[1]);
    s->tol_obj = Py_NewRef(args[2]);
    s->block_obj = Py_NewRef(args[3]);
    s->extra = Py_NewRef(nargs == 7 ? args[6] : Py_None);
    s->tol = PyFloat_AS_DOUBLE(args[2]);
    s->block = block;
    PyObject *fn = PyCFunction_NewEx(&defs->method, state, args[4]);
    Py_DECREF(state);
    return fn;
}

#endif
