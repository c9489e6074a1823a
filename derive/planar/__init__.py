"""The paper's planar model (the generated/paper artifact; each module cites its equations):

- :mod:`derive.planar.beam`       eqs. (1)-(3), (10): simply supported beam shape
- :mod:`derive.planar.inversion`  eqs. (8)-(14): model parameters from endpoint poses
- :mod:`derive.planar.forward`    eq. (18) and (6)-(7): poses from a fixed port and a force
- :mod:`derive.planar.jacobian`   eq. (5): flexion Jacobian; eq. (17): lever; eqs. (15)-(16)
- :mod:`derive.planar.appendix`   the appendix as printed, and its corrected reading
- :mod:`derive.planar.decisions`  path codes, refusals and the status logic
- :mod:`derive.planar.functions`  the catalogue of generated functions
- :mod:`derive.planar.simd`       the SIMD batch loop of the pipeline
"""
