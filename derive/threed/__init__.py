"""The 3-D model (generated/threed): bending plane, 6-DoF poses, position and orientation Jacobians.

Its own subpackage: only generated/threed's source hash covers it (derive/codegen/artifact.py).

- :mod:`derive.threed.beam`      3-D statics: one bending plane, the planar shape in it, torsion-free
- :mod:`derive.threed.forward`   the 3-D forward model (port fixed), frames and quaternions
- :mod:`derive.threed.inversion` the plane (least squares), a, F_p/EI and the port from 6-DoF poses
- :mod:`derive.threed.jacobian`  J, the orientation Jacobian, the rotating-plane line, the straight limit
- :mod:`derive.threed.decisions`, :mod:`derive.threed.c_api`, :mod:`derive.threed.simd`,
  :mod:`derive.threed.artifact`  the decisions, the C API, the SIMD loop, the artifact's description

docs/model-3d.md states the derivation.
"""
