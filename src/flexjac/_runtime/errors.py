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

