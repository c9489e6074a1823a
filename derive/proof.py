"""Checks of the derivation's facts that hold under ``python -O`` too (never ``assert``)."""

from __future__ import annotations


class DerivationError(ArithmeticError):
    """A symbolic fact the derivation relies on does not hold."""


def require(condition, fact: str) -> None:
    """Raise :class:`DerivationError` naming ``fact`` unless ``condition`` is true."""
    if not condition:
        raise DerivationError(f"derivation check failed: {fact}")
