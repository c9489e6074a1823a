"""Truth simulator: a geometrically exact planar elastica through a port.

It stands apart from the model it judges: the modules here import only the
standard library, numpy, scipy and ``flexjac_truth`` itself (a test checks
this), never flexjac's model, ``derive`` or ``generated``.

- :mod:`flexjac_truth.elastica`: the static rod solver.
- :mod:`flexjac_truth.sessions`: random sessions, written as contract datasets
  plus a hidden answers file; :mod:`flexjac_truth.config`: what a session is asked for
  (``SessionConfig``, the effects); :mod:`flexjac_truth.session_files`: the files written.
- :mod:`flexjac_truth.paths`: how a session moves (independent draws, or a smooth
  path in time for ``stream_lag``) and the shaft point a tip tracker reads.
- :mod:`flexjac_truth.elastica3d`: the 3-D rod (Kirchhoff, isotropic, torsion-free loads:
  spherical pin, frictionless port, tip force, gravity along -z), solved in 3-D;
  :mod:`flexjac_truth.frames3d`: its sensor frames as quaternions (scalar last);
  :mod:`flexjac_truth.sessions3d`: 3-D sessions (``simulate-dataset --3d``).
- :mod:`flexjac_truth.newton`: the shooting solver both rods use (damped Newton, then load
  continuation); :mod:`flexjac_truth.inputs`: the argument checks both rods share.
- :mod:`flexjac_truth.cli`: ``flexjac simulate-dataset``.
"""

# Loaded on first use (PEP 562): the command line imports flexjac_truth.cli without numpy.
_LAZY = {"ElasticaBatch": "elastica", "ElasticaError": "elastica", "ElasticaSolution": "elastica",
         "solve_elastica": "elastica", "solve_elastica_batch": "elastica", "EFFECTS": "catalogue",
         "Session": "sessions", "SessionConfig": "sessions", "SimulationError": "sessions",
         "simulate_session": "sessions", "Elastica3DBatch": "elastica3d",
         "Elastica3DError": "elastica3d", "solve_elastica3d_batch": "elastica3d",
         "simulate_session_3d": "sessions3d"}

__all__ = [
    "EFFECTS", "Elastica3DBatch", "Elastica3DError", "ElasticaBatch", "ElasticaError",
    "ElasticaSolution", "Session",
    "SessionConfig", "SimulationError", "simulate_session", "solve_elastica",
    "simulate_session_3d", "solve_elastica3d_batch", "solve_elastica_batch",
]


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'flexjac_truth' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f"flexjac_truth.{module}"), name)
    globals()[name] = value
    return value
