"""The planar model's public functions: the paper's model, shipped with the package.

Every function evaluates :func:`paper_model`, loaded on first use.  ``flexion_jacobian`` and
``controller_step`` are made when their name is first looked up (module ``__getattr__``,
PEP 562): the C entry of the paper binding, which answers the common call without entering
Python, or the Python function where the model has no compiled pipeline.  The others are
the :class:`Model` methods bound to the paper's model (one definition, one docstring).
"""

from __future__ import annotations

import functools
import inspect
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, Concatenate, ParamSpec, TypeVar

from flexjac._runtime import noise as _noise
from flexjac._runtime.constants import BATCH_MIN_ROWS, BENDING_TOL, ONE_THREAD
from flexjac._runtime.errors import ArtifactError, BuildError, MissingExtraError, StaleBuildError
from flexjac._runtime.once import on_first_use
from flexjac.planar.model import Model

if TYPE_CHECKING:
    from numpy import ndarray
    from numpy.typing import ArrayLike

    from flexjac.planar.results import FlexionInfo

__all__ = ["controller_step", "estimate", "fixed_port_jacobian", "flexion_jacobian", "forward",
           "lever_jacobian", "motion_error", "paper_model"]

_P = ParamSpec("_P")
_R = TypeVar("_R")

_ENTRY_LOCK = threading.Lock()


def _with_noise(model: Model, noise: _noise.TrackerNoise | str | None = None) -> Model:
    return model if noise is None else model.with_noise(noise)


def paper_model(noise: _noise.TrackerNoise | str | None = None) -> Model:
    """The paper's model (the artifact shipped with the package), loaded on first use.

    Parameters
    ----------
    noise : flexjac.TrackerNoise or str, optional
        The tracker's noise (or a preset's name, "liberty", "aurora"): the model returned
        carries it as the default ``noise=`` of its calls (:meth:`Model.with_noise`).

    Returns
    -------
    Model
        Without ``noise`` the same object on every call (thread-safe); with it a copy that
        shares the loaded backend.

    Raises
    ------
    ArtifactError
        The shipped artifact is missing a file or does not match its manifest.
    ValueError
        ``noise`` is neither a TrackerNoise, a preset's name nor None.
    """
    return Model()  # made once by on_first_use (without options); noise= is _with_noise's


paper_model = on_first_use(paper_model, vary=_with_noise)


def _on_paper_model(method: Callable[Concatenate[Model, _P], _R]) -> Callable[_P, _R]:
    """``method`` of the paper's model as a module function: its signature less ``self``, its
    docstring, its hints."""
    name = method.__name__

    @functools.wraps(method)
    def function(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        return getattr(paper_model(), name)(*args, **kwargs)

    sig = inspect.signature(method)
    function.__signature__ = sig.replace(parameters=list(sig.parameters.values())[1:])  # type: ignore[attr-defined]
    function.__qualname__ = name
    function.__module__ = __name__
    del function.__wrapped__  # inspect.signature and help() read __signature__, without self
    return function


estimate = _on_paper_model(Model.estimate)
forward = _on_paper_model(Model.forward)
fixed_port_jacobian = _on_paper_model(Model.fixed_port_jacobian)
lever_jacobian = _on_paper_model(Model.lever_jacobian)
motion_error = _on_paper_model(Model.motion_error)
controller_step = _on_paper_model(Model.controller_step)


def flexion_jacobian(wrist_pose: ArrayLike, tip_pose: ArrayLike, length: float, *,
                     port_hint: ArrayLike | None = None, return_info: bool = False,
                     bending_tol: float = BENDING_TOL, workers: int = ONE_THREAD,
                     out: ndarray | None = None,
                     noise: _noise.TrackerNoise | str | None = None) -> ndarray | tuple[ndarray, FlexionInfo]:
    model = paper_model()
    if noise is not None:
        _noise.checked(noise)
    fast = model._fast
    # workers and out (any but the defaults) are the model's to check and honour
    if fast is not None and out is None and workers is ONE_THREAD:
        # the C binding answers a single call or a small batch itself, and hands a large
        # batch back (NotImplemented) for the SIMD loop
        if not return_info:
            J = fast(wrist_pose, tip_pose, length, port_hint, bending_tol, None, None, BATCH_MIN_ROWS)
            if J is not NotImplemented:
                return J
        else:
            r = fast(wrist_pose, tip_pose, length, port_hint, bending_tol, True, None, BATCH_MIN_ROWS)
            if r is not NotImplemented:
                return model._with_info(r, length, bending_tol)
    return model.flexion_jacobian(wrist_pose, tip_pose, length, port_hint=port_hint,
                                  return_info=return_info, bending_tol=bending_tol,
                                  workers=workers, out=out)


flexion_jacobian.__doc__ = Model.flexion_jacobian.__doc__  # one text: the paper's model is a Model

#: The Python function behind the C entry (what the entry hands back to).
_flexion_jacobian = flexion_jacobian
if not TYPE_CHECKING:  # type checkers see the Python function, with its hints
    del flexion_jacobian  # made on first look-up (__getattr__)


def c_entry_of(impl, block: int, module: str, lock: threading.Lock, namespace: dict):
    """The C entry of the paper model's binding for ``impl`` (flexjac._runtime.entry: the
    common call without entering the Python function), stored in ``namespace`` under its name;
    ``impl`` itself where the model has no compiled pipeline or does not load (its call then
    raises what loading raised).  ``block`` 1 is flexion_jacobian's fast path, 0
    controller_step's."""
    name = impl.__name__
    try:
        model = paper_model()
    except (ArtifactError, BuildError, StaleBuildError, MissingExtraError):
        return impl
    with lock:  # one entry, whichever thread looks the name up first
        entry = namespace.get(name)
        if entry is None:
            public = model.backend.public_entry if model._fast is not None else None
            entry = impl
            if public is not None:
                from flexjac._runtime.entry import c_entry

                if block:  # return_info's FlexionInfo is made in C
                    layout = model.backend.layout(model._info_type)
                    entry = c_entry(public, impl, BATCH_MIN_ROWS, module,
                                    extra=(layout, model._estimate_from, model._paths))
                elif model._fast_step is not None:
                    entry = c_entry(public, impl, 0, module)
            namespace[name] = entry
    return entry


def __getattr__(name: str):
    if name == "flexion_jacobian":
        return c_entry_of(_flexion_jacobian, 1, __name__, _ENTRY_LOCK, globals())
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
