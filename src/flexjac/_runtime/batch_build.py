"""The SIMD batch loop: send large batches of :meth:`flexjac.Model.flexion_jacobian`
through it.

The loop (written by ``derive/planar/simd.py``) is built with the package (``flexjac._batch``,
setup.py: one copy per CPU level, chosen when it loads).  Where that extension is missing
or was built from other generated C (a source checkout after `make regenerate`), it is
compiled here on first use with ``-O3 -ffast-math -fopenmp
-march=native`` and linked with glibc's vector math (``-lmvec``); the binding
(``csrc/flexjac_batch_ext.c``) is compiled without -ffast-math and checks the
inputs before the loop sees them.  The two are linked with a plain ``-shared``: a
link with -ffast-math would add gcc's crtfastmath.o, which switches the whole
process to flush-denormals-to-zero when the library loads.

The build is cached like the scalar extension's (``flexjac._runtime.build.cache_dir``),
keyed on the generated loop's hash, the binding source, every flag, the compiler
and its version, the CPU that ``-march=native`` resolves to, Python and NumPy.

Dispatch: batches of at least :data:`MIN_ROWS` configurations go through the loop;
every row it flags (status not 0: straight shaft, port outside (0, L), J not
finite, or within rounding of one of those thresholds) is evaluated again by the
checked scalar path, which also applies the port_hint lever.  The result is the
scalar path's (same codes, same errors), with the J of the other rows from the
fast loop (agreeing with the scalar path to about 1e-12 relative on bent
configurations).  Set ``FLEXJAC_BATCH=0`` to turn the loop off.
"""

from __future__ import annotations

import hashlib
import importlib
import logging
import os
import platform
import subprocess
import sys
import sysconfig
import threading
import warnings
from pathlib import Path

import numpy as np

from flexjac._runtime.build import (
    CompilerUnavailable,
    cached_build,
    check_source,
    find_compiler,
    load_extension,
    run_compiler,
    sanitize_flags,
    sanitizing,
    simd_error,
)
from flexjac._runtime.constants import BATCH_MIN_ROWS
from flexjac._runtime.errors import BuildError, FlexionError, reraise_interrupt
from flexjac.csrc import extensions as _extensions

log = logging.getLogger("flexjac")

#: How the loop and its binding are built here: csrc/extensions.json's "runtime" entry.
_RUNTIME = _extensions.table()["runtime"]["batch"]
BINDING = _extensions.HERE / _RUNTIME["binding"]
#: The headers the binding includes from its own folder (part of the build key).
BINDING_HEADERS = _extensions.headers(BINDING)
#: Flags of the generated loop (the only code built with -ffast-math).
KERNEL_FLAGS = tuple(_RUNTIME["kernel_flags"])
#: Flags of the binding: no -ffast-math, so that its isfinite() checks hold.
BINDING_FLAGS = tuple(_RUNTIME["flags"])
LINK_FLAGS = tuple(_RUNTIME["link_flags"])
#: pthread: the batch's workers (flexjac_batch_workers.h)
LIBS = tuple("-l" + lib for lib in _RUNTIME["libraries"])
#: Batches of at least this many rows use the loop (below it the scalar path is as fast).
MIN_ROWS = BATCH_MIN_ROWS

_UNSET = object()
_LOCK = threading.Lock()
_WARNED: set[str] = set()


def _native_target(compiler: str) -> str:
    """What -march=native means here: the CPU model and flags, and gcc's resolution of it."""
    cpu = ""
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith(("model name", "flags")):
                    cpu += line
                if line.strip() == "":
                    break
    except OSError:
        cpu = platform.processor()
    try:
        proc = subprocess.run([*compiler.split(), "-march=native", "-Q", "--help=target"],
                              capture_output=True, text=True, timeout=30)
        resolved = "".join(ln for ln in proc.stdout.splitlines(True) if "-march=" in ln)
    except (OSError, subprocess.SubprocessError):
        resolved = ""
    return cpu + resolved


def _compiler_version(compiler: str) -> str:
    try:
        return subprocess.run([*compiler.split(), "--version"], capture_output=True, text=True,
                              timeout=30).stdout.splitlines()[0]
    except (OSError, subprocess.SubprocessError, IndexError):
        return ""


def build_key(c_source: Path, source_hash: str, compiler: str) -> str:
    """Hash of everything that determines the binary (see the module docstring)."""
    h = hashlib.sha256()
    for part in (source_hash, compiler, _compiler_version(compiler), " ".join(sanitize_flags()),
                 " ".join(KERNEL_FLAGS),
                 " ".join(BINDING_FLAGS), " ".join(LINK_FLAGS), " ".join(LIBS),
                 _native_target(compiler), sys.version, np.__version__,
                 sysconfig.get_config_var("EXT_SUFFIX") or ""):
        h.update(part.encode() + b"\0")
    h.update(BINDING.read_bytes())
    for header in BINDING_HEADERS:
        h.update(header.read_bytes())
    h.update(c_source.with_suffix(".h").read_bytes())
    h.update((c_source.parent / "flexjac_decide.h").read_bytes())
    return h.hexdigest()[:16]


def build(c_source: Path, source_hash: str):
    """The loaded batch extension for ``c_source`` (compiled on first use, then cached).

    ``source_hash`` is the manifest's sha256 of ``c_source``; a file that does not
    match it is refused (StaleBuildError), as for the scalar extension.
    """
    c_source = Path(c_source)
    check_source(c_source, source_hash)
    compiler = find_compiler()
    module = f"_flexjac_batch_{build_key(c_source, source_hash, compiler)}"

    def compile_into(out: Path) -> None:
        tmp = out.parent
        flags = " ".join(KERNEL_FLAGS)
        san = sanitize_flags()
        run_compiler([*compiler.split(), *KERNEL_FLAGS, *san, "-c", str(c_source),
                      f"-I{c_source.parent}", "-o", str(tmp / "kernel.o")], compiler)
        macros = _extensions.defines(BINDING.name, {"module": module, "batch_sha256": source_hash,
                                                    "kernel_flags": flags})
        run_compiler([*compiler.split(), *BINDING_FLAGS, *san, "-c", str(BINDING),
                      f"-I{sysconfig.get_paths()['include']}", f"-I{np.get_include()}",
                      f"-I{c_source.parent}", *(f"-D{name}={value}" for name, value in macros),
                      "-o", str(tmp / "binding.o")], compiler)
        run_compiler([*compiler.split(), *LINK_FLAGS, *san, str(tmp / "kernel.o"),
                      str(tmp / "binding.o"), "-o", str(out), *LIBS], compiler)

    target = cached_build(module, compile_into, f"{c_source.name} ({compiler}, SIMD)")
    return load_extension(module, target, source_hash)


def load(backend):
    """The batch extension of a compiled backend, or None (CasADi backend, no "batch"
    entry in the manifest, FLEXJAC_BATCH=0, or no compiler that builds it)."""
    if backend.kind != "compiled" or os.environ.get("FLEXJAC_BATCH", "1") == "0":
        return None
    entry = backend.manifest.get("batch")
    if not entry:
        return None
    c_source = (Path(backend.folder) / entry["c_source"]).resolve()
    source_hash = backend.manifest["files"][entry["c_source"]]
    try:
        ext = importlib.import_module("flexjac._batch")
    except ImportError as exc:
        reraise_interrupt(exc)
        if str(exc).startswith("FLEXJAC_SIMD="):  # the setting is wrong: no build mends it
            raise simd_error(str(exc)) from None
        ext = None
    if ext is not None and ext.source_hash == source_hash and not sanitizing():
        return ext
    try:
        return build(c_source, source_hash)
    except (CompilerUnavailable, BuildError) as exc:
        msg = str(exc).splitlines()[0]
        if msg not in _WARNED:
            _WARNED.add(msg)
            warnings.warn(f"flexjac: SIMD batch loop unavailable ({msg}); batches use the scalar "
                          "path", RuntimeWarning, stacklevel=3)
        return None


def kernel_for(model):
    """The model's batch extension (loaded once, thread-safely), or None."""
    ext = getattr(model, "_batch_kernel", _UNSET)
    if ext is _UNSET:
        with _LOCK:
            ext = getattr(model, "_batch_kernel", _UNSET)
            if ext is _UNSET:
                ext = load(model.backend)
                model._batch_kernel = ext
    return ext


def is_large_batch(poses) -> bool:
    """A batch of at least MIN_ROWS poses (an array, or a list/tuple of poses), decided from
    the input's type and length alone: the SIMD loop is worth its setup there."""
    kind = type(poses)
    if kind is np.ndarray:
        return poses.ndim == 2 and len(poses) >= MIN_ROWS
    return (kind is list or kind is tuple) and len(poses) >= MIN_ROWS


def as_rows(x, name: str) -> np.ndarray:
    """A float64 array as it is (the loop reads any row stride with adjacent columns), anything
    else as a C-contiguous float64 copy (refused by name if it is not real numbers)."""
    if type(x) is np.ndarray and x.dtype == np.float64 and x.flags.aligned:
        return x  # (an unaligned one is copied: the loop reads only aligned rows, same bits)
    from flexjac._runtime import validate as _validate

    return _validate.as_array(x, name)


def _recheck_rows(x: np.ndarray, rows: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(x[rows])


def _hint_usable(hint, n: int) -> bool:
    """port_hint as the scalar path takes it without conversion: float64 (2,) or (N, 2), finite."""
    if hint is None:
        return True
    if not (isinstance(hint, np.ndarray) and hint.dtype == np.float64 and hint.flags.c_contiguous
            and hint.shape in ((2,), (n, 2))):
        return False
    return bool(np.isfinite(hint).all())


def _recheck(fast, wrist, tip, length, hint, tol, J, rows, codes, est) -> np.ndarray:
    """Re-evaluate ``rows`` with the checked scalar path; returns their codes."""
    sub_hint = hint if hint is None or hint.ndim == 1 else np.ascontiguousarray(hint[rows])
    sub_codes = np.empty(len(rows), dtype=np.int32)
    sub_est = np.empty((len(rows), 7))
    sub_J = fast(_recheck_rows(wrist, rows), _recheck_rows(tip, rows), length,
                 sub_hint, tol, sub_codes, sub_est)
    J[rows] = sub_J.reshape(len(rows), 2, 2)
    if codes is not None:
        codes[rows] = sub_codes
    if est is not None:  # the whole estimate, or the port position alone (N, 2)
        est[rows] = sub_est if est.shape[1] == sub_est.shape[1] else sub_est[:, 3:5]
    return sub_codes


def flexion(model, wrist, tip, length, hint, tol, workers=1, out=None):
    """J (N, 2, 2) of a batch through the loop, raising FlexionError as the scalar path
    does; or None when the call is one for the checked path (any input the loop does
    not take as given: other types or shapes, non-finite values, coinciding poses).
    ``workers`` threads split the rows (the same numbers); a checked ``out`` (N, 2, 2)
    receives J and is returned."""
    ext = kernel_for(model)
    if ext is None or not _hint_usable(hint, len(wrist)):
        return None
    res = ext.flexion_jacobian(wrist, tip, length, tol, None, None, workers, out)
    if res is None and wrist.ndim == 2 and not (wrist.flags.c_contiguous and tip.flags.c_contiguous):
        # a layout the loop does not read in place (Fortran order, strided columns): copied once
        wrist, tip = np.ascontiguousarray(wrist), np.ascontiguousarray(tip)
        res = ext.flexion_jacobian(wrist, tip, length, tol, None, None, workers, out)
    if res is None:
        return None
    J, rows = res
    if rows.size:
        codes = _recheck(model._fast, wrist, tip, length, hint, tol, J, rows, None, None)
        bad = ~model.decide.path_valid(codes)
        if bad.any():
            i = int(np.argmax(bad))
            raise FlexionError(f"configuration {rows[i]}: {model.decide.PATHS[codes[i]][4]}")
    return J


def flexion_into(model, wrist, tip, length, hint, tol, codes, est, workers=1, out=None):
    """The same for validated arrays, filling ``codes`` (N,) and ``est`` (N, 7) as the
    scalar path does; returns J (N, 2, 2) (``out`` when given), or None when the loop is
    unavailable."""
    ext = kernel_for(model)
    if ext is None:
        return None
    res = ext.flexion_jacobian(wrist, tip, length, tol, codes, est, workers, out)
    if res is None:
        return None
    J, rows = res
    if rows.size:
        _recheck(model._fast, wrist, tip, length, hint, tol, J, rows, codes, est)
    return J
