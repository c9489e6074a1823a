"""The paper's noise study carried to 3-D (docs/reproduction-3d.md): :func:`run_reproduction_3d`."""

from flexjac.reproduce.threed.run3d import FIGURES_3D, run_reproduction_3d

__all__ = ["FIGURES_3D", "run_reproduction_3d"]
