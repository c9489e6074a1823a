"""Evaluate a model artifact: through compiled C (fast) or through CasADi.

A :class:`Backend` evaluates any function of an artifact's manifest on a batch:
``evaluate(name, inputs, n) -> (n, n_out)`` with ``inputs`` float64 arrays of shape
(n or 1, n_in).  The compiled backend also exposes the pipeline entry points
(``fast_flexion``, ``fast_controller_step``, ``public_entry``) of its C binding.

Which library: the shipped artifacts use the extensions built with the package
(``flexjac._core`` for the paper's model, ``flexjac._wrench`` for generated/wrench: see
:data:`PREBUILT`); any other artifact (a model a user regenerated), or a source checkout
whose built extension does not match its generated C, is compiled on first use
(:mod:`flexjac._runtime.build`).  Without any C compiler the CasADi backend is used, with one
warning; a compiler that fails raises :class:`~flexjac.BuildError` with its message.
"""

from __future__ import annotations

import dataclasses
import importlib
import logging
import os
import warnings
from dataclasses import dataclass, field

import numpy as np

from flexjac._runtime import artifact as _artifact
from flexjac._runtime.errors import MissingExtraError, StaleBuildError, reraise_interrupt

log = logging.getLogger("flexjac")


@dataclass
class Backend:
    kind: str  # "compiled" or "casadi"
    artifact: _artifact.Artifact
    detail: str  # the library's path, or why CasADi is used
    _ext: object = None
    _slots: dict = field(default_factory=dict)
    _casadi: dict = field(default_factory=dict)
    _maps: dict = field(default_factory=dict)

    @property
    def manifest(self) -> dict:
        return self.artifact.manifest

    @property
    def folder(self):
        return self.artifact.folder

    @property
    def fast_flexion(self):
        return getattr(self._ext, "flexion_jacobian", None)

    @property
    def fast_controller_step(self):
        return getattr(self._ext, "controller_step", None)

    @property
    def public_entry(self):
        """The binding's ``public`` (csrc/flexjac_public.h), which makes flexjac.flexion_jacobian's
        C entry; None without a compiled pipeline."""
        return getattr(self._ext, "public", None)

    def layout(self, cls):
        """The binding's layout of the dataclass ``cls`` (slots=True; csrc/flexjac_slots.h), with
        which its C entry makes ``cls``'s instances; None without a compiled pipeline."""
        make = getattr(self._ext, "layout", None)
        return make(cls, tuple(f.name for f in dataclasses.fields(cls))) if make else None

    def has(self, name: str) -> bool:
        return name in self.artifact.functions

    def spec(self, name: str) -> dict:
        return self.artifact.functions[name]

    def evaluate(self, name: str, inputs: list[np.ndarray], n: int) -> np.ndarray:
        spec = self.artifact.functions[name]
        out = np.empty((n, len(spec["outputs"])))
        if n == 0:
            return out
        if self._ext is not None:
            self._ext.evaluate(self._slots[name], tuple(inputs), out)
            return out
        fmap = self._maps.get((name, n))
        if fmap is None:
            fmap = self._maps[(name, n)] = self.casadi_function(name).map(n)
        cols = [np.broadcast_to(x, (n, x.shape[1])).T for x in inputs]
        out[:] = np.asarray(fmap(*cols)).reshape(len(spec["outputs"]), n).T
        return out

    @property
    def can_call(self) -> bool:
        """The binding checks user inputs itself (:meth:`call`): the compiled backend only."""
        return self._ext is not None and hasattr(self._ext, "call")

    def call(self, name: str, inputs: tuple) -> tuple[np.ndarray, bool]:
        """``(out (N, n_out), batched)`` of ``name`` on its inputs as users give them (lists,
        arrays, numbers), shapes and finiteness checked in C (errors name the input)."""
        return self._ext.call(self._slots[name], inputs)

    def casadi_function(self, name: str):
        """The casadi.Function of ``name`` (its serialized cache when it was written by the
        installed CasADi, else rebuilt from the generated graph source)."""
        f = self._casadi.get(name)
        if f is None:
            f = self._casadi[name] = casadi_function(self.artifact, name)
        return f


def _casadi():
    try:
        return importlib.import_module("casadi")
    except ImportError as exc:
        reraise_interrupt(exc)
        raise MissingExtraError("this needs CasADi: pip install 'flexjac[casadi]'") from None


def casadi_function(artifact: _artifact.Artifact, name: str):
    spec = artifact.functions[name]
    return load_casadi(artifact, spec["symbol"], spec["casadi"], artifact.manifest.get("casadi_source"))


def load_casadi(artifact: _artifact.Artifact, symbol: str, cache: str, source: str | None):
    """The casadi.Function ``symbol``: its serialized ``cache`` when the installed CasADi wrote
    it, else rebuilt from the generated graph ``source`` (both paths in the artifact)."""
    ca = _casadi()
    if artifact.manifest["versions"].get("casadi") == ca.__version__:
        return ca.Function.load(str(artifact.path(cache)))
    if source is None:
        raise StaleBuildError(f"{artifact.folder} was generated with CasADi "
                              f"{artifact.manifest['versions'].get('casadi')} and carries no graph "
                              f"source to rebuild its functions on CasADi {ca.__version__}: "
                              "regenerate it")
    return _graph_module(artifact, source).build(symbol)


def _graph_module(artifact: _artifact.Artifact, source: str | None = None):
    import importlib.util

    rel = source or artifact.manifest["casadi_source"]
    path = artifact.path(rel)
    # the source's manifest hash in the key: an artifact regenerated in place at the same
    # path has other graphs, and the module first imported from there would be stale
    digest = artifact.manifest["files"].get(rel, "")
    key = f"_flexjac_graphs_{abs(hash((str(path), digest)))}"
    module = _GRAPHS.get(key)
    if module is None:
        spec = importlib.util.spec_from_file_location(key, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        _GRAPHS[key] = module
    return module


_GRAPHS: dict = {}


def _build_sanitizing() -> bool:
    from flexjac._runtime import build as _build

    return _build.sanitizing()


#: The extension setup.py builds for each shipped artifact (by the manifest's model name).
PREBUILT = {_artifact.PAPER: "flexjac._core", "wrench": "flexjac._wrench",
            _artifact.CATALOGUE: "flexjac._catalogue"}


def _prebuilt(artifact: _artifact.Artifact):
    """The extension built with the package for a shipped artifact, if it matches."""
    module = PREBUILT.get(artifact.name)
    if module is None or _build_sanitizing():
        return None
    try:
        ext = importlib.import_module(module)
    except ImportError as exc:
        reraise_interrupt(exc)
        return None
    files = artifact.manifest["files"]
    if (ext.source_hash != files[artifact.manifest["c_source"]]
            or getattr(ext, "api_hash", "") != files.get("c/flexjac_api.c", "")):  # the C API too
        if artifact.folder != _artifact.shipped(artifact.name).resolve():
            return None  # another artifact (a copy a user regenerated): compiled on first use
        log.warning("flexjac: the installed extension %s was built from other generated C than "
                    "%s holds (regenerated without reinstalling?): compiling that C instead; "
                    "`make install` rebuilds the extension", ext.__file__, artifact.folder)
        return None
    return ext


def load(folder=None, *, prefer: str | None = None) -> Backend:
    """A backend for the artifact in ``folder`` (default: the paper's model).

    ``prefer`` (or ``$FLEXJAC_BACKEND``) is "compiled" (default) or "casadi".
    """
    from flexjac._runtime import build as _build

    art = _artifact.load(folder if folder is not None else _artifact.shipped(_artifact.PAPER))
    source = "prefer='casadi'" if prefer else "FLEXJAC_BACKEND=casadi"
    prefer = prefer or os.environ.get("FLEXJAC_BACKEND", "compiled")
    if prefer not in ("compiled", "casadi"):
        raise ValueError(f"FLEXJAC_BACKEND / prefer must be 'compiled' or 'casadi', not {prefer!r}")
    if prefer == "casadi":
        try:
            _casadi()
        except MissingExtraError as exc:
            raise MissingExtraError(f"{source}: {exc} (or ask for the compiled backend)") from None
        return Backend("casadi", art, "requested")
    ext = _prebuilt(art)
    if ext is None:
        c_source = art.path(art.manifest["c_source"])
        try:
            ext = _build.build(c_source, art.manifest["files"][art.manifest["c_source"]],
                               art.manifest["prefix"],
                               pipeline={"flexion_jacobian", "lever_jacobian"} <= set(art.functions))
        except _build.CompilerUnavailable as exc:
            try:
                _casadi()
            except MissingExtraError:
                raise MissingExtraError(f"{exc}, and CasADi (the fallback) is not installed: "
                                        "install a C compiler, or pip install 'flexjac[casadi]'") from None
            warnings.warn(f"flexjac: {exc}; using the CasADi backend for {art.folder.name}, about "
                          "50x slower per call", RuntimeWarning, stacklevel=3)
            return Backend("casadi", art, f"fallback: {exc}")
    slots = {name: i for i, (name, _, _) in enumerate(ext.functions())}
    index = {}
    for f in art.manifest["functions"]:
        if f["symbol"] not in slots:
            raise StaleBuildError(f"compiled library {ext.__file__} lacks {f['symbol']}: rebuild it")
        index[f["name"]] = slots[f["symbol"]]
    return Backend("compiled", art, ext.__file__, ext, index)
