/* The GIL around a loop over configurations: released only when the loop is long enough to
 * repay it.  Dropping and retaking it is two mutex round trips and a condition signal, as
 * much as one configuration's whole computation (docs/performance.md has the figure); other Python threads gain nothing from a
 * release that short.  From FLEXJAC_GIL_ROWS rows on, the loop runs without it as before. */
#ifndef FLEXJAC_GIL_H
#define FLEXJAC_GIL_H
#include <Python.h>

#define FLEXJAC_GIL_ROWS 32

#define FLEXJAC_BEGIN_ROWS(n)                                                       \
    {                                                                               \
        PyThreadState *flexjac_gil_save_ = (n) >= FLEXJAC_GIL_ROWS ? PyEval_SaveThread() : NULL;
#define FLEXJAC_END_ROWS                                                            \
        if (flexjac_gil_save_) PyEval_RestoreThread(flexjac_gil_save_);             \
    }

#endif
