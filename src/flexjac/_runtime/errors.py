"""Exceptions of the public API."""


class FlexionError(ValueError):
    """A configuration the flexion model cannot resolve (see the message for why).

    Raised by :func:`flexjac.flexion_jacobian` when ``return_info`` is false and
    some configuration has no usable port: a straight shaft or a port estimate
    outside the shaft, with no ``port_hint`` to fall back on.
    """


class StaleBuildError(RuntimeError):
    """The compiled library or the generated sources do not match the manifest."""


class BuildError(RuntimeError):
    """Compiling a generated model failed; the message carries the compiler's output."""


class ArtifactError(RuntimeError):
    """A model artifact is missing, incomplete or does not match its manifest (names the file)."""


class MissingExtraError(ImportError):
    """A feature needs an optional dependency: the message says which extra to install."""



def interrupted(exc: BaseException | None) -> bool:
    """True if a KeyboardInterrupt is among the causes or contexts of ``exc``.

    A Ctrl-C inside an extension module's initialization reaches the importer as
    ``ImportError("initialization failed")`` with the KeyboardInterrupt as its context."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def reraise_interrupt(exc: BaseException) -> None:
    """Raise KeyboardInterrupt if ``exc`` (an ImportError about to be handled as "not
    there") was caused by a Ctrl-C: a fallback taken for it would swallow the interrupt and
    run the command to its end."""
    if interrupted(exc):
        raise KeyboardInterrupt from exc


def exit_on_swallowed_interrupt(code: int = 130) -> None:
    """Make a Ctrl-C that the interpreter would swallow end the process with ``code``.

    A KeyboardInterrupt raised inside a callback CPython runs for itself (importlib's module-lock
    weakref callback during an import, a finalizer) cannot propagate: CPython reports it through
    ``sys.unraisablehook`` ("Exception ignored in ...", a traceback) and carries on, so a
    command would run to its end and exit 0 after the user pressed Ctrl-C.  The hook ends the
    process there instead, its streams flushed; any other unraisable exception keeps the
    default report.  Installing it twice keeps one hook.
    """
    import os
    import sys

    previous = sys.unraisablehook
    if getattr(previous, "_flexjac_interrupt_code", None) is not None:
        return

    def hook(unraisable) -> None:
        if isinstance(unraisable.exc_type, type) and issubclass(unraisable.exc_type, KeyboardInterrupt):
            flush_streams()
            os._exit(code)
        previous(unraisable)

    hook._flexjac_interrupt_code = code  # type: ignore[attr-defined]
    sys.unraisablehook = hook


def flush_streams() -> None:
    """Flush stdout and stderr before an exit that skips the interpreter's finalization; a
    reader gone away (a closed pipe) or a stream replaced by something else is ignored."""
    import sys

    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError, AttributeError):
            pass
