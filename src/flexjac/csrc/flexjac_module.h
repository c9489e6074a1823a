/* Module set-up shared by the four bindings: the preprocessor's name pasting, the method
 * table's cast, and the module made with its constants.
 *
 * The including file includes Python.h before this header. */
#ifndef FLEXJAC_MODULE_H
#define FLEXJAC_MODULE_H

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define STR_(a) #a
#define STR(a) STR_(a)

/* A METH_FASTCALL entry of a method table. */
#define FASTCALL(name, fn, doc) {name, (PyCFunction)(void (*)(void))(fn), METH_FASTCALL, doc}

/* A module constant: the string `text`, or with text NULL the integer `number`. */
typedef struct {
    const char *name, *text;
    long number;
} module_constant;

/* The module of `def` with `constants` (ended by a NULL name) added: a new reference, or NULL
 * with the error set. */
static PyObject *module_create(PyModuleDef *def, const module_constant *constants) {
    PyObject *m = PyModule_Create(def);
    for (; m && constants->name; ++constants)
        if ((constants->text ? PyModule_AddStringConstant(m, constants->name, constants->text)
                             : PyModule_AddIntConstant(m, constants->name, constants->number)) < 0)
            Py_CLEAR(m);
    return m;
}

#endif
