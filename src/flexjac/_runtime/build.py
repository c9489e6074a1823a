"""Compile a generated model's C into a CPython extension on first use, once per source hash.

Only for models a user regenerates (``make regenerate MODEL=...``) or a source checkout whose
install-time extension is missing or stale: the shipped models are compiled when the package
is built (setup.py).  The build is keyed on a hash of everything that determines the binary:
the generated C (whose hash the manifest records), the binding source, the compiler and its
flags, and the Python and NumPy ABI.  An existing build with that key is loaded without
recompiling, after its bytes are checked against the hash recorded when it was built (a
truncated or damaged library is rebuilt, never mapped; so is one whose record is unreadable,
or that is not a regular file, such as a link to a device).  An intact build is loaded from a
read-only cache; only a build needs the cache writable.  Concurrent first users build once
(a lock file per key); the compiler gets a timeout (``$FLEXJAC_BUILD_TIMEOUT``, s), and the
wait for another process's lock one too (``$FLEXJAC_LOCK_TIMEOUT``, s, default
:data:`DEFAULT_LOCK_WAIT_S`), after which the error names the lock file.  Builds live in
``$FLEXJAC_CACHE_DIR`` or ``$XDG_CACHE_HOME/flexjac`` (default ``~/.cache/flexjac``); the
compiler is ``$CC`` or ``cc``/``gcc``.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import importlib.machinery
import importlib.util
import logging
import os
import shutil
import stat
import subprocess
import sys
import sysconfig
import tempfile
import time
from pathlib import Path

import numpy as np

from flexjac._runtime.errors import BuildError, StaleBuildError, reraise_interrupt
from flexjac.csrc import extensions as _extensions

log = logging.getLogger("flexjac")

#: How a model's binding is built here: csrc/extensions.json's "runtime" entry (the one
#: description of the compiled parts, which setup.py reads too).
_RUNTIME = _extensions.table()["runtime"]
BINDING = _extensions.HERE / _RUNTIME["model"]["binding"]
#: The headers of csrc/ the binding includes: part of the build key, as the binding is.
BINDING_HEADERS = tuple(h.name for h in _extensions.headers(BINDING))
CFLAGS = tuple(_RUNTIME["model"]["flags"])
LIBS = tuple("-l" + lib for lib in _RUNTIME["model"]["libraries"])
DEFAULT_TIMEOUT_S = 600.0
#: How long a first user waits for another process's build lock, s ($FLEXJAC_LOCK_TIMEOUT):
#: longer than a batch build's three compiler runs usually take, short of forever.
DEFAULT_LOCK_WAIT_S = 900.0
#: A built library (or generated C file) larger than this is not one: never read whole.
MAX_FILE_BYTES = 1 << 30
#: With FLEXJAC_SANITIZE=1 (`make test-sanitize`) every library is built on first use with
#: these (the install-time ones are skipped); run Python with libasan/libubsan preloaded.
SANITIZE_FLAGS = tuple(_RUNTIME["sanitize"])


def sanitizing() -> bool:
    return os.environ.get("FLEXJAC_SANITIZE", "") == "1"


def sanitize_flags() -> tuple[str, ...]:
    return SANITIZE_FLAGS if sanitizing() else ()


class CompilerUnavailable(RuntimeError):
    """No C compiler at all: the runtime falls back to CasADi (one warning)."""


def cache_dir() -> Path:
    if os.environ.get("FLEXJAC_CACHE_DIR"):
        return Path(os.environ["FLEXJAC_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "flexjac"


def find_compiler() -> str:
    """``$CC`` if set (and only it), else the first of cc, gcc on PATH."""
    wanted = os.environ.get("CC")
    for cand in ([wanted] if wanted else ["cc", "gcc"]):
        if cand.split() and shutil.which(cand.split()[0]):
            return cand
    raise CompilerUnavailable(f"no C compiler found ({'CC=' + wanted if wanted else 'cc, gcc'})")


def _seconds(variable: str, default: float) -> float:
    raw = os.environ.get(variable, "")
    try:
        value = float(raw) if raw else default
    except ValueError:
        raise BuildError(f"{variable} must be a number of seconds, got {raw!r}") from None
    if not 0 < value < float("inf"):
        raise BuildError(f"{variable} must be a finite number > 0 s, got {raw!r}")
    return value


def timeout_s() -> float:
    return _seconds("FLEXJAC_BUILD_TIMEOUT", DEFAULT_TIMEOUT_S)


def lock_wait_s() -> float:
    return _seconds("FLEXJAC_LOCK_TIMEOUT", DEFAULT_LOCK_WAIT_S)


def build_key(source_hash: str, prefix: str, compiler: str, binding: Path = BINDING,
              extra: tuple[str, ...] = ()) -> str:
    h = hashlib.sha256()
    for part in (source_hash, prefix, compiler, " ".join(CFLAGS + sanitize_flags()), sys.version,
                 np.__version__,
                 sysconfig.get_config_var("EXT_SUFFIX") or "", *extra):
        h.update(part.encode() + b"\0")
    h.update(binding.read_bytes())
    for header in BINDING_HEADERS:
        h.update((binding.parent / header).read_bytes())
    return h.hexdigest()[:16]


def run_compiler(cmd: list[str], compiler: str) -> None:
    """Run one compiler command; BuildError with its message on failure or timeout."""
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s())
    except FileNotFoundError as exc:
        raise CompilerUnavailable(f"{compiler} could not run: {exc}") from exc
    except subprocess.TimeoutExpired:
        raise BuildError(f"{compiler} did not finish within {timeout_s():g} s "
                         f"(FLEXJAC_BUILD_TIMEOUT): {' '.join(cmd)}") from None
    except OSError as exc:
        raise BuildError(f"{compiler} could not run: {exc}") from exc
    if proc.returncode != 0:
        raise BuildError(f"{compiler} failed (exit {proc.returncode}):\n{' '.join(cmd)}\n"
                         f"{proc.stderr[-4000:]}")


def _writable_cache() -> Path:
    folder = cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=folder, prefix=".probe-", delete=True)
        probe.close()
    except OSError as exc:
        raise BuildError(f"flexjac's build cache {folder} is not writable ({exc.strerror or exc}): "
                         "set FLEXJAC_CACHE_DIR to a writable folder") from None
    return folder


@contextlib.contextmanager
def _locked(path: Path):
    """An exclusive lock on ``path`` (a file beside the build): one builder at a time.  Waits
    at most :func:`lock_wait_s` for another holder, then BuildError naming the lock file."""
    wait = lock_wait_s()
    if path.is_dir():
        raise BuildError(f"{path}: is a folder where flexjac's build lock file should be; "
                         "remove it (flexjac makes the file)")
    try:
        fh = open(path, "a+")
    except OSError as exc:
        raise BuildError(f"{path}: cannot open flexjac's build lock ({exc.strerror or exc}); "
                         "remove it, or set FLEXJAC_CACHE_DIR to another folder") from None
    with fh:
        deadline = time.monotonic() + wait
        pause = 0.01
        while True:
            try:
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise BuildError(
                        f"{path}: another process has held flexjac's build lock for more than "
                        f"{wait:g} s (FLEXJAC_LOCK_TIMEOUT); if no flexjac build is running, end "
                        f"the process holding it (`fuser {path}` names it) or delete the lock "
                        "file, then retry") from None
                time.sleep(min(pause, left))
                pause = min(2 * pause, 0.5)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _regular_size(path: Path) -> int | None:
    """The size of ``path`` (links followed) if it is a regular file, else None (missing, a
    device, a FIFO); a folder raises BuildError, as no rebuild can replace it."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    if stat.S_ISDIR(st.st_mode):
        raise BuildError(f"{path}: is a folder where flexjac keeps a built file; remove it and "
                         "flexjac rebuilds the file")
    return st.st_size if stat.S_ISREG(st.st_mode) else None


def _digest(path: Path) -> str:
    with open(path, "rb") as fh:
        return hashlib.file_digest(fh, "sha256").hexdigest()


def _recorded(record: Path) -> str | None:
    """The hash a build's record holds, or None if it cannot be one (missing, not a regular
    file, not ASCII hex): the build is then made again and the record rewritten."""
    size = _regular_size(record)
    if size is None or size > 256:
        return None
    try:
        with open(record, "rb") as fh:
            text = fh.read(256).decode("ascii").strip()
    except (OSError, UnicodeDecodeError):
        return None
    return text if len(text) == 64 and all(c in "0123456789abcdef" for c in text) else None


#: The copies of the SIMD loops FLEXJAC_SIMD names (csrc/extensions.json's "variants").
SIMD_NAMES = tuple(name for name, _ in _extensions.table()["variants"]["x86_64-linux"])


class SimdSettingError(ValueError):
    """$FLEXJAC_SIMD names no copy of the SIMD loops this machine runs."""


def simd_error(message: str) -> SimdSettingError:
    """The error for a binding's refusal ``message`` ("FLEXJAC_SIMD=X: ..."): the variable's
    value is invalid, and which values are valid."""
    value = os.environ.get("FLEXJAC_SIMD", "")
    return SimdSettingError(
        f"FLEXJAC_SIMD={value!r} is not a valid value ({message.split(': ', 1)[-1]}): valid "
        f"values are {', '.join(SIMD_NAMES)}, each where this CPU runs it ('none' too for the "
        "3-D loop); unset it for the widest copy this CPU runs")


def cached_build(module: str, compile_into, what: str):
    """The library ``module`` from the cache, checked byte for byte, else built by
    ``compile_into(tmp_target)`` under a lock and recorded with its hash.  Returns its path."""
    folder = cache_dir()
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    target = folder / f"{module}{suffix}"
    record = folder / f"{module}.sha256"

    def intact() -> bool:
        size = _regular_size(target)
        want = _recorded(record)
        if size is None or size > MAX_FILE_BYTES or want is None:
            return False
        try:
            return want == _digest(target)
        except OSError:
            return False

    if intact():  # before any write: a read-only cache with an intact build is used as it is
        return target
    folder = _writable_cache()
    with _locked(folder / f"{module}.lock"):
        if intact():  # another process or thread built it while we waited
            return target
        if os.path.lexists(target):
            log.warning("flexjac: %s is damaged (its bytes differ from the build's record, or "
                        "it is not a regular file); rebuilding", target)
        log.info("flexjac: compiling %s -> %s", what, target)
        with tempfile.TemporaryDirectory(dir=folder) as tmp:
            tmp_target = Path(tmp) / target.name
            compile_into(tmp_target)
            digest = _digest(tmp_target)
            # atomic: readers never see half a file, and a link at target is replaced
            os.replace(tmp_target, target)
            (Path(tmp) / record.name).write_text(digest + "\n")
            os.replace(Path(tmp) / record.name, record)
    return target


def build(c_source: Path, source_hash: str, prefix: str, *, pipeline: bool = True):
    """The loaded extension module for ``c_source`` (compiled if needed).

    ``source_hash`` is the manifest's sha256 of ``c_source``; a file on disk that does not
    match it is refused (StaleBuildError) rather than compiled.  ``pipeline``: the model has
    "flexion_jacobian" and "lever_jacobian" (the binding's pipeline entry points).
    """
    c_source = Path(c_source)
    check_source(c_source, source_hash)
    compiler = find_compiler()
    api = c_source.parent / "flexjac_api.c"  # included by the binding (checked with the artifact)
    api_hash = _digest(api) if pipeline and api.exists() else ""
    module = f"_flexjac_ext_{build_key(source_hash, prefix, compiler, extra=(str(pipeline), api_hash))}"

    macros = _extensions.defines(BINDING.name, {
        "model": c_source.name, "header": c_source.with_suffix(".h").name, "prefix": prefix,
        "module": module, "pipeline": str(int(pipeline)), "model_sha256": source_hash,
        "api_sha256": api_hash})

    def compile_into(out: Path) -> None:
        run_compiler([*compiler.split(), *CFLAGS, *sanitize_flags(),
                      f"-I{sysconfig.get_paths()['include']}",
                      f"-I{np.get_include()}", f"-I{c_source.parent}",
                      *(f"-D{name}={value}" for name, value in macros),
                      str(BINDING), "-o", str(out), *LIBS], compiler)

    target = cached_build(module, compile_into, f"{c_source.name} ({compiler})")
    return load_extension(module, target, source_hash)


def check_source(c_source: Path, source_hash: str) -> None:
    """Refuse a generated file that does not match the hash its manifest records."""
    try:
        st = os.stat(c_source)
        if not stat.S_ISREG(st.st_mode) or st.st_size > MAX_FILE_BYTES:
            raise StaleBuildError(f"{c_source}: not a generated C file (a folder, a device or "
                                  f"larger than {MAX_FILE_BYTES >> 20} MiB): regenerate it")
        digest = _digest(Path(c_source))
    except OSError as exc:
        raise StaleBuildError(f"{c_source}: cannot read the generated source ({exc.strerror})") from None
    if digest != source_hash:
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
        reraise_interrupt(exc)
        if str(exc).startswith("FLEXJAC_SIMD="):  # the setting is wrong, not the file
            raise simd_error(str(exc)) from None
        raise StaleBuildError(f"{target} could not be loaded ({exc}); delete it and flexjac "
                              "rebuilds it") from None
    if ext.source_hash != source_hash:
        raise StaleBuildError(f"{target} was built from other sources than the manifest names; "
                              "delete it and flexjac rebuilds it")
    return ext
