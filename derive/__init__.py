"""Symbolic derivation of the flexjac model (SymPy, build time only).

This package is the source of truth for everything in ``generated/``.
Each module holds one concept of the paper and cites its equations:

- :mod:`derive.planar.beam`       eqs. (1)-(3), (10): simply supported beam shape
- :mod:`derive.planar.inversion`  eqs. (8)-(14): model parameters from endpoint poses
- :mod:`derive.planar.forward`    eq. (18) and (6)-(7): poses from a fixed port and a force
- :mod:`derive.planar.jacobian`   eq. (5): flexion Jacobian; eq. (17): lever; eqs. (15)-(16)
- :mod:`derive.planar.appendix`   the appendix as printed, and its corrected reading
- :mod:`derive.codegen.artifact`    SymPy -> CasADi -> C, manifest, staleness check

The runtime (``src/flexjac``) never imports this package or SymPy.
"""
