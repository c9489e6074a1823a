"""No command writes over its own input, nor over an earlier output unless told (--force).

Every command that writes files checks all of them before any work starts (a refusal
after minutes of fitting would be a waste) and names the first offending one.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path


class OutputError(ValueError):
    """An output that must not be written: the CLI prints it as one line, exit 2."""


def same_file(a: Path, b: Path) -> bool:
    """True if ``a`` and ``b`` name the same file (links and relative paths resolved)."""
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


def check_outputs(outputs: Iterable[Path], inputs: Iterable[Path] = (), *, force: bool = False,
                  force_option: str = "--force") -> None:
    """Raise :class:`OutputError` if an output is one of the ``inputs`` or another output
    (refused even with ``force``), is an existing folder, or exists and ``force`` is False."""
    inputs = [Path(p) for p in inputs]
    outputs = [Path(p) for p in outputs]
    for i, out in enumerate(outputs):
        for other in outputs[:i]:
            if same_file(out, other):
                raise OutputError(f"{out}: would be written twice by this command (also as "
                                  f"{other}); choose another output path")
        for source in inputs:
            if same_file(out, source):
                raise OutputError(f"{out}: is an input of this command ({source}); refusing to "
                                  "write over it (choose another output path)")
        if out.is_dir():
            raise OutputError(f"{out}: is a folder; refusing to write a file over it")
        if out.exists() and not force:
            raise OutputError(f"{out}: exists; refusing to overwrite it (give {force_option} to "
                              "replace it)")


def _cache_folder() -> Path | None:
    try:
        from flexjac._runtime.build import cache_dir
    except Exception:  # the CLI must report the first error, not a second one
        return None
    return Path(os.path.abspath(cache_dir()))


def describe_os_error(exc: OSError) -> str:
    """One line naming the path and, for the compiled library's build cache (where a bare
    "Not a directory" never said it was the cache), what the path was for."""
    reason = exc.strerror or str(exc)
    paths = [Path(os.path.abspath(f)) for f in (exc.filename, exc.filename2) if f]
    cache = _cache_folder()
    for path in paths:
        if cache is not None and (path.is_relative_to(cache) or cache.is_relative_to(path)):
            source = "FLEXJAC_CACHE_DIR" if os.environ.get("FLEXJAC_CACHE_DIR") else "default"
            return (f"{path}: {reason} (the build cache for the compiled library, {cache}, "
                    f"{source}; set FLEXJAC_CACHE_DIR to a writable folder)")
    return f"{paths[0]}: {reason}" if paths else reason


__all__ = ["OutputError", "check_outputs", "describe_os_error", "same_file"]
