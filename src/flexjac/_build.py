"""Compile the generated C into a CPython extension, once per source hash.

The build is keyed on a hash of everything that determines the binary:
the generated C (whose hash the manifest records), the binding source,
the compiler flags, and the Python and NumPy ABI.  An existing build with
that key is loaded without recompiling.  Builds live in
``$FLEXJAC_CACHE_DIR`` or ``$XDG_CACHE_HOME/flexjac`` (default
``~/.cache/flexjac``); the compiler is ``$CC`` or ``cc``/``gcc``.
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

import numpy as np

from flexjac._errors import StaleBuildError

BINDING = Path(__file__).resolve().parent / "csrc" / "flexjac_ext.c"
CFLAGS = ("-O3", "-fPIC", "-shared", "-fno-strict-aliasing", "-Wall", "-Wno-unused-function",
          "-Wno-unused-variable")


class CompilerUnavailable(RuntimeError):
    """No working C compiler: the runtime falls back to CasADi."""


def cache_dir() -> Path:
    if os.environ.get("FLEXJAC_CACHE_DIR"):
        return Path(os.environ["FLEXJAC_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "flexjac"


def find_compiler() -> str:
    """``$CC`` if set (and only it), else the first of cc, gcc on PATH."""
    wanted = os.environ.get("CC")
    for cand in ([wanted] if wanted else ["cc", "gcc"]):
        if shutil.which(cand.split()[0]):
            return cand
    raise CompilerUnavailable(f"no C compiler found ({'CC=' + wanted if wanted else 'cc, gcc'})")


def build_key(c_source: Path, source_hash: str, prefix: str, compiler: str) -> str:
    h = hashlib.sha256()
    for part in (source_hash, prefix, compiler, " ".join(CFLAGS), sys.version, np.__version__,
                 sysconfig.get_config_var("EXT_SUFFIX") or ""):
        h.update(part.encode() + b"\0")
    h.update(BINDING.read_bytes())
    return h.hexdigest()[:16]


def build(c_source: Path, source_hash: str, prefix: str, *, progress=None):
    """Return the loaded extension module for ``c_source``, compiling if needed.

    ``source_hash`` is the manifest's sha256 of ``c_source``; a file on disk
    that does not match it is refused (StaleBuildError) rather than compiled.
    """
    check_source(c_source, source_hash)
    compiler = find_compiler()
    key = build_key(c_source, source_hash, prefix, compiler)
    module = f"_flexjac_ext_{key}"
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    target = cache_dir() / f"{module}{suffix}"
    if not target.exists():
        target.parent.mkdir(parents=True, exist_ok=True)
        if progress:
            progress(f"flexjac: compiling {c_source.name} ({compiler}) -> {target}")
        with tempfile.TemporaryDirectory(dir=target.parent) as tmp:
            tmp_target = Path(tmp) / target.name
            cmd = [*compiler.split(), *CFLAGS,
                   f"-I{sysconfig.get_paths()['include']}", f"-I{np.get_include()}",
                   f"-DFLEXJAC_MODEL_C=\"{c_source}\"",
                   f"-DFLEXJAC_MODEL_H=\"{c_source.with_suffix('.h')}\"", f"-DFLEXJAC_PREFIX={prefix}",
                   f"-DFLEXJAC_MODULE={module}", f"-DFLEXJAC_SOURCE_HASH=\"{source_hash}\"",
                   str(BINDING), "-o", str(tmp_target), "-lm"]
            try:
                proc = subprocess.run(cmd, capture_output=True, text=True)
            except OSError as exc:
                raise CompilerUnavailable(f"{compiler} could not run: {exc}") from exc
            if proc.returncode != 0:
                raise CompilerUnavailable(f"{compiler} failed:\n{proc.stderr[-2000:]}")
            os.replace(tmp_target, target)  # atomic: concurrent builders never see half a file
    return load_extension(module, target, source_hash)


def check_source(c_source: Path, source_hash: str) -> None:
    """Refuse a generated file that does not match the hash its manifest records."""
    if hashlib.sha256(Path(c_source).read_bytes()).hexdigest() != source_hash:
        raise StaleBuildError(f"{c_source} does not match its manifest hash: regenerate "
                              "(`make regenerate`) instead of editing generated files")


def load_extension(module: str, target: Path, source_hash: str):
    """Import the built library ``target`` as ``module``; refuse one built from other sources."""
    loader = importlib.machinery.ExtensionFileLoader(module, str(target))
    spec = importlib.util.spec_from_file_location(module, str(target), loader=loader)
    try:
        ext = importlib.util.module_from_spec(spec)
        loader.exec_module(ext)
    except ImportError as exc:
        raise StaleBuildError(f"{target} was built from other sources than the manifest names "
                              f"({exc}); delete it and flexjac rebuilds it") from None
    if ext.source_hash != source_hash:
        raise StaleBuildError(f"{target} was built from other sources than the manifest names; "
                              "delete it and flexjac rebuilds it")
    return ext
