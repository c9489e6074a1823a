"""A public function as a C entry (csrc/flexjac_public.h): its common call, three positional
arguments, runs in the binding without entering Python; every other call is the Python
implementation's, so results, errors and messages are unchanged.  The entry carries the
implementation's name, text signature (inspect.signature, help) and docstring, and pickles by
reference as a module-level function.  ~150-230 ns less per common call than a Python function
in front of the same fast path (bench rows 1 and 12)."""

from __future__ import annotations

import inspect
from collections.abc import Callable


def c_entry(public: Callable, impl: Callable, block: int, module: str) -> Callable:
    """``impl`` as the builtin ``public(name, impl, bending_tol, block, module, doc)`` makes it
    (a binding's ``public``); the entry's default bending_tol is ``impl``'s, ``block`` the
    binding's own parameter of its fast path."""
    name = impl.__name__
    sig = inspect.signature(impl)
    bare = sig.replace(parameters=[p.replace(annotation=p.empty) for p in sig.parameters.values()],
                       return_annotation=sig.empty)
    return public(name, impl, float(sig.parameters["bending_tol"].default), block, module,
                  f"{name}{bare}\n--\n\n{impl.__doc__}")
