"""The artifacts `python -m derive` writes into generated/, in order: one :class:`Artifact`
description each, from the physics package that owns it."""

from __future__ import annotations

from ..effects.artifact import CATALOGUE
from ..planar.artifact import PAPER
from ..threed.artifact import THREED
from ..wrench.artifact import WRENCH
from .artifact import Artifact

ARTIFACTS: tuple[Artifact, ...] = (PAPER, CATALOGUE, WRENCH, THREED)
