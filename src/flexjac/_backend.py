"""Load a generated model: the compiled C (fast) or the serialized CasADi functions.

A :class:`Backend` evaluates any function of a model's manifest on a batch:
``evaluate(name, inputs, n) -> (n, n_out)`` with ``inputs`` float64 arrays
of shape (n or 1, n_in).  The compiled backend also exposes the pipeline
``fast_flexion`` that :func:`flexjac.flexion_jacobian` calls directly.
"""

from __future__ import annotations

import json
import os
import sys
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from flexjac._errors import StaleBuildError

DEFAULT_GENERATED = Path(__file__).resolve().parents[2] / "generated"


def default_generated_dir() -> Path:
    return Path(os.environ.get("FLEXJAC_GENERATED", DEFAULT_GENERATED))


def read_manifest(folder: Path) -> dict:
    path = Path(folder) / "manifest.json"
    if not path.exists():
        raise FileNotFoundError(f"{path} not found: run `make regenerate` (or pass the folder "
                                "a `make regenerate MODEL=...` wrote)")
    return json.loads(path.read_text())


@dataclass
class Backend:
    kind: str  # "compiled" or "casadi"
    folder: Path
    manifest: dict
    detail: str  # the .so path, or why the fallback was taken
    _index: dict = field(default_factory=dict)
    _ext: object = None
    _casadi: dict = field(default_factory=dict)
    _maps: dict = field(default_factory=dict)

    @property
    def fast_flexion(self):
        return self._ext.flexion_jacobian if self._ext is not None else None

    @property
    def fast_controller_step(self):
        return self._ext.controller_step if self._ext is not None else None

    def output_names(self, name: str) -> list[str]:
        return self._index[name]["outputs"]

    def evaluate(self, name: str, inputs: list[np.ndarray], n: int) -> np.ndarray:
        spec = self._index[name]
        out = np.empty((n, len(spec["outputs"])))
        if self._ext is not None:
            self._ext.evaluate(spec["_slot"], tuple(inputs), out)
            return out
        f = self._casadi.get(name)
        if f is None:
            import casadi

            f = self._casadi[name] = casadi.Function.load(str(self.folder / spec["casadi"]))
        key = (name, n)
        fmap = self._maps.get(key)
        if fmap is None:
            fmap = self._maps[key] = f.map(n)
        cols = [np.broadcast_to(x, (n, x.shape[1])).T for x in inputs]
        out[:] = np.asarray(fmap(*cols)).reshape(len(spec["outputs"]), n).T
        return out


def load(folder: Path | None = None, *, prefer: str | None = None) -> Backend:
    """Load the model in ``folder`` (default: the paper's model in generated/).

    ``prefer`` (or ``$FLEXJAC_BACKEND``) is "compiled" (default) or "casadi".
    Without a working C compiler the CasADi backend is used, with one warning.
    """
    from flexjac import _build

    folder = Path(folder) if folder is not None else default_generated_dir()
    manifest = read_manifest(folder)
    prefer = prefer or os.environ.get("FLEXJAC_BACKEND", "compiled")
    if prefer not in ("compiled", "casadi"):
        raise ValueError(f"FLEXJAC_BACKEND / prefer must be 'compiled' or 'casadi', not {prefer!r}")
    index = {f["name"]: dict(f) for f in manifest["functions"]}
    if prefer == "compiled":
        c_source = (folder / manifest["c_source"]).resolve()
        try:
            ext = _build.build(c_source, manifest["files"][manifest["c_source"]], manifest["prefix"],
                               progress=lambda msg: print(msg, file=sys.stderr))
        except _build.CompilerUnavailable as exc:
            warnings.warn(f"flexjac: no usable C compiler ({str(exc).splitlines()[0]}); using the "
                          "CasADi backend, about 50x slower per call", RuntimeWarning, stacklevel=3)
            return _casadi_backend(folder, manifest, index, f"fallback: {exc}".splitlines()[0])
        slots = {name: i for i, (name, _, _) in enumerate(ext.functions())}
        for f in index.values():
            if f["symbol"] not in slots:
                raise StaleBuildError(f"compiled library lacks {f['symbol']}: regenerate")
            f["_slot"] = slots[f["symbol"]]
        return Backend("compiled", folder, manifest, ext.__file__, index, ext)
    return _casadi_backend(folder, manifest, index, "requested")


def _casadi_backend(folder, manifest, index, detail) -> Backend:
    import casadi

    if manifest["versions"]["casadi"] != casadi.__version__:
        raise StaleBuildError(f"{folder} was generated with CasADi {manifest['versions']['casadi']}"
                              f" but CasADi {casadi.__version__} is installed: its .casadi files "
                              "may not load; regenerate or install the pinned version")
    return Backend("casadi", folder, manifest, detail, index)
