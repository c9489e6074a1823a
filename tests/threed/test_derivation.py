"""Issue 12: the symbolic facts of the 3-D derivation (derive/threed/beam.py, forward3d.py,
inversion3d.py, jacobian3d.py), each module's check(): the statics give one bending plane and
no out-of-plane deflection, the planar model holds in it, the tip frame is the wrist frame
parallel-transported, the closed-form Jacobians are the forward model differentiated, the
rotating-plane line, the straight limit.  Each check raises DerivationError naming the fact."""

from derive.threed import beam as beam3d
from derive.threed import forward as forward3d
from derive.threed import inversion as inversion3d
from derive.threed import jacobian as jacobian3d


def test_statics_one_bending_plane_planar_shape_torsion_free():
    facts = beam3d.check()
    assert len(facts) == 6 and "out-of-plane" in facts[2]


def test_forward_model_construction_and_tip_quaternion():
    facts = forward3d.check()
    assert any("planar reduction" in f or "x-y plane" in f for f in facts)


def test_inversion_recovers_forward_model_and_reduces_to_planar():
    assert len(inversion3d.check()) == 2


def test_jacobian_closed_forms_rotating_plane_and_straight_limit():
    """The paper's reading (F_p/EI held) symbolically; both readings' closed forms are also
    checked against finite differences in tests/threed/test_jacobian.py (python -m derive-style
    full check: jacobian3d.check())."""
    facts = jacobian3d.check(readings=("port",))
    assert any("line through the port along m" in f for f in facts)
    assert any("3-D lever" in f for f in facts)
