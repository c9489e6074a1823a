"""The 3-D model (issue 12): bending plane, 6-DoF poses, position and orientation Jacobians.

A subpackage so that generated/ (whose staleness hash covers derive/*.py) stays current until the
3-D code generation step includes it:

- :mod:`derive.threed.beam`      3-D statics: one bending plane, the planar shape in it, torsion-free
- :mod:`derive.threed.forward`   the 3-D forward model (port fixed), frames and quaternions
- :mod:`derive.threed.inversion` the plane (least squares), a, F_p/EI and the port from 6-DoF poses
- :mod:`derive.threed.jacobian`  J, the orientation Jacobian, the rotating-plane line, the straight limit

docs/model-3d.md states the derivation.
"""
