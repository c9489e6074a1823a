"""No command writes over its own input, nor over an earlier output unless told (--force).

Every command that writes files checks all of them before any work starts (a refusal
after minutes of fitting would be a waste) and names the first offending one.  A file is
written beside its destination under a temporary name and renamed over it
(:func:`replacing`): a symbolic link planted at the output path is replaced, never followed,
so that ``--force`` cannot write through it into the file it points at, and a reader never
sees half a file.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO


class OutputError(ValueError):
    """An output that must not be written: the CLI prints it as one line, exit 2."""


def same_file(a: Path, b: Path) -> bool:
    """True if ``a`` and ``b`` name the same file (links and relative paths resolved; a link
    that loops is compared as the path it names)."""
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    # realpath, unlike Path.resolve, does not raise on a symbolic-link loop
    return os.path.realpath(a) == os.path.realpath(b)


@contextlib.contextmanager
def replacing(path: str | os.PathLike, mode: str = "w", *, overwrite: bool = True,
              **open_kwargs) -> Iterator[IO]:
    """A file open for writing whose content becomes ``path`` when the block ends.

    The data goes to a temporary file in ``path``'s folder, renamed over ``path`` at the end
    (``os.replace``: a link at ``path`` is replaced, not followed).  Without ``overwrite`` an
    existing ``path`` (a dangling link included) raises FileExistsError and is left alone.
    On an exception inside the block nothing is written.  ``mode``: "w" or "wb".
    """
    path = Path(path)
    if mode not in ("w", "wb"):
        raise ValueError(f"mode must be 'w' or 'wb', got {mode!r}")
    if not overwrite and os.path.lexists(path):
        raise FileExistsError(17, "File exists", str(path))
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with open(fd, mode, **open_kwargs) as handle:
            yield handle
        os.chmod(tmp, 0o666 & ~_umask())  # as open() would have made it, not mkstemp's 0600
        if overwrite:
            os.replace(tmp, path)
        else:
            _place_new(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _place_new(tmp: str, path: Path) -> None:
    """Rename ``tmp`` to ``path`` unless something is at ``path`` (FileExistsError)."""
    try:
        os.link(tmp, path)  # atomic: fails if anything appeared at path meanwhile
    except FileExistsError:
        raise
    except OSError:  # a file system without hard links: checked, then renamed
        if os.path.lexists(path):
            raise FileExistsError(17, "File exists", str(path)) from None
        os.replace(tmp, path)
        return
    os.unlink(tmp)


def _read_umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: read once at import: os.umask can only be read by setting it, which other threads would see
_UMASK = _read_umask()


def _umask() -> int:
    return _UMASK


def write_text(path: str | os.PathLike, text: str, *, overwrite: bool = True) -> None:
    """``text`` (UTF-8) as the file ``path``, through :func:`replacing`."""
    with replacing(path, "w", overwrite=overwrite, encoding="utf-8") as handle:
        handle.write(text)


def save_figure(fig, path: str | os.PathLike, **savefig_kwargs) -> None:
    """``fig.savefig`` to ``path`` through :func:`replacing` (the format from its suffix)."""
    path = Path(path)
    fmt = savefig_kwargs.pop("format", None) or path.suffix.lstrip(".") or None
    with replacing(path, "wb") as handle:
        fig.savefig(handle, format=fmt, **savefig_kwargs)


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
        if os.path.lexists(out) and not force:  # a dangling or looping link is there too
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


__all__ = ["OutputError", "check_outputs", "describe_os_error", "replacing", "same_file",
           "save_figure", "write_text"]
