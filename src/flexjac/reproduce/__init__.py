"""The paper's figures and studies reproduced (docs/reproduction.md): :func:`run_reproduction`."""

from flexjac.reproduce.run import depth_grid, run_reproduction

__all__ = ["depth_grid", "run_reproduction"]
