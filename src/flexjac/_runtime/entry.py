"""A public function as a C entry (csrc/flexjac_public.h): its common call (the positional
arguments and keywords the binding takes itself: flexjac.flexion_jacobian's three with
port_hint, bending_tol and return_info; controller_step's four with robot_jacobian, port_hint
and bending_tol; estimate_from_wrench's five with model="pinned", moment_sd and moment_sigmas;
the 3-D functions' three with port_hint, bending_tol and, for flexion_jacobian_3d,
return_info) runs in the binding
without entering the Python function; every other call is the Python implementation's, so
results, errors and messages are unchanged.  The entry carries the implementation's name, text
signature (inspect.signature, help) and docstring, and pickles by reference as a module-level
function.  A Python function in front of the same fast path would add its frame and its own
argument handling to every common call, a large share of a call this short (docs/performance.md,
"Figures behind the code's choices")."""

from __future__ import annotations

import inspect
from collections.abc import Callable


def c_entry(public: Callable, impl: Callable, block: int, module: str, *,
            extra: object = None, tol: str = "bending_tol") -> Callable:
    """``impl`` as the builtin ``public(name, impl, default, block, module, doc, extra)`` makes
    it (a binding's ``public``): ``default`` is the default of ``impl``'s parameter ``tol`` (a
    float: bending_tol, or estimate_from_wrench's moment_sd), ``block`` and ``extra`` the
    binding's own parameters of its fast path."""
    name = impl.__name__
    sig = inspect.signature(impl)
    bare = sig.replace(parameters=[p.replace(annotation=p.empty) for p in sig.parameters.values()],
                       return_annotation=sig.empty)
    return public(name, impl, float(sig.parameters[tol].default), block, module,
                  f"{name}{bare}\n--\n\n{impl.__doc__}", extra)
