"""The artifacts `python -m derive` writes into generated/, in order: one :class:`Artifact`
description each, from the physics package that owns it."""

from __future__ import annotations

from derive.codegen.artifact import Artifact
from derive.effects.artifact import CATALOGUE
from derive.planar.artifact import PAPER
from derive.threed.artifact import THREED
from derive.wrench.artifact import WRENCH

ARTIFACTS: tuple[Artifact, ...] = (PAPER, CATALOGUE, WRENCH, THREED)
