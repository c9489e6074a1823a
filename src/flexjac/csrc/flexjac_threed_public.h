/* public(): a public function of flexjac.threed as a C callable, for flexjac_threed_ext.c (included
 * once, after fast_jacobian() and block_ok()): the common call in C, every other call the Python
 * implementation's.  No state but each function's own, set when public() makes it. */
#ifndef FLEXJAC_THREED_PUBLIC_H
#define FLEXJAC_THREED_PUBLIC_H

/* --- public(): a public function as a C callable -------------------------------------------
 * The builtin function's `self` is a small module object of its own whose state holds the
 * Python implementation, the default bending_tol and the block: a module (not a tuple) so the
 * function's repr, help() and pickling are those of a plain module-level function
 * (pickle by reference to __module__.__name__).  The state is set once when public() makes the
 * function and only read afterwards. */
typedef struct {
    PyObject *impl;
    double tol;
    long block;
} entry_state;

static int entry_traverse(PyObject *m, visitproc visit, void *arg) {
    entry_state *s = PyModule_GetState(m);
    Py_VISIT(s->impl);
    return 0;
}

static int entry_clear(PyObject *m) {
    entry_state *s = PyModule_GetState(m);
    Py_CLEAR(s->impl);
    return 0;
}

/* The common call (three positional arguments the fast path takes, a usable block) in C; every
 * other call, and every configuration the fast path does not answer, is the Python
 * implementation's, so its results, errors and messages are unchanged. */
static PyObject *entry_call(PyObject *self, PyObject *const *args, size_t nargsf, PyObject *kwnames) {
    entry_state *s = PyModule_GetState(self);
    if (!s->impl) { /* cleared: only while the interpreter shuts down */
        PyErr_SetString(PyExc_RuntimeError, "flexjac._threed: the function was finalized");
        return NULL;
    }
    if (PyVectorcall_NARGS(nargsf) == 3 && (!kwnames || !PyTuple_GET_SIZE(kwnames))) {
        int code;
        PyObject *J = fast_jacobian(args[0], args[1], args[2], s->tol, s->block, &code);
        if (J || PyErr_Occurred()) return J;
    }
    return PyObject_Vectorcall(s->impl, args, nargsf, kwnames);
}

/* public(name, python_impl, bending_tol, block, module, doc) -> builtin function.  doc is the
 * ml_doc: a text signature ("name(...)\n--\n\n") and the docstring.  The PyMethodDef, the
 * PyModuleDef of the state module and both strings are allocated here and never freed: the
 * function lives as long as the interpreter (made once per public function at import). */
static PyObject *py_public(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    (void)self;
    if (nargs != 6 || !PyUnicode_Check(args[0]) || !PyCallable_Check(args[1]) ||
        !PyFloat_Check(args[2]) || !PyLong_Check(args[3]) || !PyUnicode_Check(args[4]) ||
        !PyUnicode_Check(args[5])) {
        PyErr_SetString(PyExc_TypeError, "public(name: str, python_impl: callable, bending_tol: float, "
                                         "block: int, module: str, doc: str)");
        return NULL;
    }
    long block = PyLong_AsLong(args[3]);
    if (PyErr_Occurred() || !block_ok(block)) return NULL;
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
    defs->module = (PyModuleDef){PyModuleDef_HEAD_INIT, "flexjac._threed.entry", NULL,
                                 sizeof(entry_state), NULL, NULL, entry_traverse, entry_clear, NULL};
    PyObject *state = PyModule_Create(&defs->module);
    if (!state) return NULL; /* defs leak: an import that fails */
    entry_state *s = PyModule_GetState(state);
    s->impl = Py_NewRef(args[1]);
    s->tol = PyFloat_AS_DOUBLE(args[2]);
    s->block = block;
    PyObject *fn = PyCFunction_NewEx(&defs->method, state, args[4]);
    Py_DECREF(state);
    return fn;
}

#endif
