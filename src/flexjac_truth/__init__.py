"""Truth simulator: a geometrically exact planar elastica through a port.

It stands apart from the model it judges: the modules here import only the
standard library, numpy, scipy and ``flexjac_truth`` itself (a test checks
this), never flexjac's model, ``derive`` or ``generated``.

- :mod:`flexjac_truth.elastica`: the static rod solver.
- :mod:`flexjac_truth.sessions`: random sessions, written as contract datasets
  plus a hidden answers file.
- :mod:`flexjac_truth.cli`: ``flexjac simulate-dataset``.
"""

from .elastica import (
    ElasticaBatch,
    ElasticaError,
    ElasticaSolution,
    solve_elastica,
    solve_elastica_batch,
)
from .sessions import EFFECTS, Session, SessionConfig, SimulationError, simulate_session

__all__ = [
    "EFFECTS", "ElasticaBatch", "ElasticaError", "ElasticaSolution", "Session",
    "SessionConfig", "SimulationError", "simulate_session", "solve_elastica",
    "solve_elastica_batch",
]
