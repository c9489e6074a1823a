"""Specification of the truth simulator (src/flexjac_truth/elastica.py).

The paper's simply supported small-deflection beam is implemented here, in
the test, from its equations (1), (10)-(12) and (18), so that the truth
simulator is checked against the paper without importing flexjac's model.
"""

from __future__ import annotations

import ast
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import simpson, solve_ivp
from scipy.optimize import brentq

from flexjac_truth.elastica import ElasticaError, solve_elastica, solve_elastica_batch

L = 0.355  # m, the paper's ZEUS shaft
EI = 1.15  # N m^2
TRUTH_DIR = Path(__file__).resolve().parents[2] / "src" / "flexjac_truth"


# ---------------------------------------------------------------- linear reference
def linear_reference(tip_force_normal: float, port_distance: float) -> dict[str, float]:
    """The paper's model for a tip force F_t along +y_m (normal to the chord).

    Returns a (eq. 18 with eq. 10 and F_p = F_t L / a), the port deflection
    y_m(a) (eq. 10), and the wrist and tip slopes relative to the chord,
    atan(y_m'(0)) and atan(y_m'(L)) from eq. (2) (the inverse of eqs. 11-12).
    """
    f_t = tip_force_normal

    def y_port(a: float) -> float:  # eq. (10) with F_p = F_t L / a
        return -(f_t * L / a / EI) * a**2 * (a - L) ** 2 / (3 * L)

    a = brentq(lambda a: a**2 + y_port(a) ** 2 - port_distance**2, 1e-9, port_distance)
    f_p, b = f_t * L / a, L - a

    def slope(x: float) -> float:  # eq. (2)
        step = max(x - a, 0.0)
        return -f_p / (6 * EI) * (L * b * (1 - b**2 / L**2 - 3 * x**2 / L**2) + 3 * step**2)

    return {"a": a, "y_port": y_port(a), "slope_w": math.atan(slope(0.0)),
            "slope_t": math.atan(slope(L)), "f_p": f_p}


def check_eqs_11_12(ref: dict[str, float]) -> None:
    """The slopes invert back to a and F_p through the paper's eqs. (11), (12)."""
    yw, yt = math.tan(ref["slope_w"]), math.tan(ref["slope_t"])
    a = L * (2 * yt + yw) / (yt - yw)
    f_p = 2 * EI * (yw - yt) / (a * (a - L))
    assert a == pytest.approx(ref["a"], rel=1e-9)
    assert f_p == pytest.approx(ref["f_p"], rel=1e-9)


def elastica_in_model_frame(tip_force_normal: float, port_distance: float, direction: float,
                            **kwargs) -> tuple[dict[str, float], object]:
    """Solve the elastica with the tip force normal to its own chord (fixed point).

    Returns the same quantities as :func:`linear_reference`, measured on the
    elastica: a, the signed distance of the port from the wrist-tip chord,
    and the wrist/tip tangent angles relative to the chord angle.
    """
    wrist = np.array([0.03, -0.02])
    port = wrist + port_distance * np.array([math.cos(direction), math.sin(direction)])
    chord = direction
    for _ in range(6):
        normal = np.array([-math.sin(chord), math.cos(chord)])
        sol = solve_elastica(wrist, port, tip_force_normal * normal, length=L, ei=EI, **kwargs)
        chord = math.atan2(sol.y_t - wrist[1], sol.x_t - wrist[0])
    e = np.array([math.cos(chord), math.sin(chord)])
    rel = sol.port_position - wrist
    measured = {"a": sol.a, "y_port": e[0] * rel[1] - e[1] * rel[0],
                "slope_w": sol.theta_w - chord, "slope_t": sol.theta_t - chord,
                "chord": math.hypot(sol.x_t - wrist[0], sol.y_t - wrist[1])}
    return measured, sol


def cross(u: np.ndarray, v: np.ndarray) -> float:
    """z component of the planar cross product u x v."""
    return float(u[0] * v[1] - u[1] * v[0])


def force_for_port_deflection(deflection: float, port_distance: float) -> float:
    """Tip force [N] whose linear-model port deflection |y_m(a)| is ``deflection``."""
    a = port_distance
    return deflection * 3 * EI / (a * (L - a) ** 2)


# ---------------------------------------------------------------- independence
def test_truth_package_imports_only_stdlib_numpy_scipy():
    """The truth simulator must not import the model it judges: every module in
    src/flexjac_truth/ imports only the standard library, numpy, scipy and
    flexjac_truth itself (never flexjac's model, derive or generated)."""
    allowed = set(sys.stdlib_module_names) | {"numpy", "scipy"}
    modules = sorted(TRUTH_DIR.glob("*.py"))
    assert {m.name for m in modules} >= {"__init__.py", "elastica.py", "sessions.py", "cli.py"}
    for module in modules:
        for node in ast.walk(ast.parse(module.read_text(), filename=str(module))):
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    assert node.level == 1, f"{module.name}: relative import leaves truth/"
                    continue
                names = [node.module or ""]
            else:
                continue
            for name in names:
                ok = name.split(".")[0] in allowed or name.startswith("flexjac_truth")
                assert ok, f"{module.name} imports {name}"


# ---------------------------------------------------------------- linear regime
@pytest.mark.parametrize("depth_fraction", [0.2, 0.35, 0.5, 0.65, 0.8])
@pytest.mark.parametrize("sign", [+1.0, -1.0])
def test_small_load_matches_the_papers_linear_beam(depth_fraction, sign):
    """At port deflections of 1e-4 L the elastica agrees with the paper's
    simply supported beam (eqs. 1, 10-12, 18) to far better than 1% of the
    deflection: port deflection, wrist and tip slopes, and a; both force
    directions and insertion depths r/L from 0.2 to 0.8."""
    distance = L * (1 - depth_fraction)
    f_t = sign * force_for_port_deflection(1e-4 * L, distance)
    ref = linear_reference(f_t, distance)
    check_eqs_11_12(ref)
    got, _ = elastica_in_model_frame(f_t, distance, direction=0.7)
    deflection = abs(ref["y_port"])
    for key in ("y_port", "slope_w", "slope_t"):
        assert abs(got[key] - ref[key]) < 1e-3 * abs(ref[key]), key
    assert abs(got["a"] - ref["a"]) < 1e-3 * deflection
    assert abs(got["chord"] - L) < 1e-3 * deflection  # the paper's chord has length ~L
    assert np.sign(got["y_port"]) == -np.sign(f_t)  # port bows opposite to the tip force


def test_large_load_departs_from_the_linear_beam():
    """At a port deflection ~0.2 L (large_deflection, r = L/2, F_t = 44 N) the
    elastica departs measurably from the linear beam: measured 21 % in the
    port deflection, 12 % in the wrist slope, 6 % in the tip slope."""
    distance = 0.5 * L
    f_t = force_for_port_deflection(0.2 * L, distance)
    ref = linear_reference(f_t, distance)
    got, _ = elastica_in_model_frame(f_t, distance, direction=-0.3)
    rel = {k: abs(got[k] - ref[k]) / abs(ref[k]) for k in ("y_port", "slope_w", "slope_t")}
    assert abs(got["y_port"]) > 0.1 * L  # the deflection really is large
    assert rel["y_port"] > 0.15 and rel["slope_w"] > 0.08 and rel["slope_t"] > 0.04, rel
    assert max(rel.values()) < 0.6, rel  # ... but still the same physical configuration


# ---------------------------------------------------------------- equilibrium
@pytest.mark.parametrize("wrist_angle", [None, 0.25])
def test_solution_is_in_static_equilibrium(wrist_angle):
    """Global force and moment balance hold (wrist reaction + port force + tip
    force + distributed load = 0, moments about the wrist too); the port
    force is normal to the shaft at s = a and the shaft passes through the
    port; the tip is free of moment and the pinned wrist carries none."""
    wrist, port, force, q = np.array([0.1, 0.2]), np.array([0.25, 0.27]), np.array([3.0, -7.0]), 4.0
    sol = solve_elastica(wrist, port, force, length=L, ei=EI, distributed_load=q,
                         wrist_angle=wrist_angle)
    assert sol.converged
    total = sol.wrist_force + sol.port_force + force + np.array([0.0, -q * L])
    assert np.abs(total).max() < 1e-9 * np.abs(force).max()
    k = sol.port_index  # the port node splits the two integration segments
    arms = np.stack([sol.shape_x - wrist[0], sol.shape_y - wrist[1]])
    load_moment = sum(simpson(-q * arms[0, sl], x=sol.shape_s[sl])
                      for sl in (slice(0, k + 1), slice(k, None)))  # (r - p_w) x (0, -q)
    tip_arm, port_arm = np.array([sol.x_t, sol.y_t]) - wrist, sol.port_position - wrist
    moment = (sol.wrist_moment + cross(port_arm, sol.port_force) + cross(tip_arm, force)
              + load_moment)
    assert abs(moment) < 1e-8 * np.abs(force).max() * L
    tangent = np.array([math.cos(sol.shape_theta[k]), math.sin(sol.shape_theta[k])])
    assert abs(tangent @ sol.port_force) < 1e-9 * np.linalg.norm(sol.port_force)
    assert np.hypot(sol.shape_x[k] - port[0], sol.shape_y[k] - port[1]) < 1e-10
    assert np.allclose(sol.shape(np.array([0.0, sol.a, L])),
                       [[wrist[0], port[0], sol.x_t], [wrist[1], port[1], sol.y_t]], atol=1e-10)
    segments = (slice(0, k + 1), slice(k, None))  # inextensible: r' is the unit tangent
    run = [sum(simpson(f(sol.shape_theta[sl]), x=sol.shape_s[sl]) for sl in segments)
           for f in (np.cos, np.sin)]
    assert np.allclose(run, [sol.x_t - wrist[0], sol.y_t - wrist[1]], rtol=0, atol=1e-8 * L)
    if wrist_angle is None:  # pinned: no bending moment at s = 0, i.e. theta'(0) = m(0)/EI = 0
        s_, th = sol.shape_s, sol.shape_theta
        h = s_[1] - s_[0]
        curvature_w = (-3 * th[0] + 4 * th[1] - th[2]) / (2 * h)  # one-sided, O(h^2)
        curvature_p = (th[k + 1] - th[k - 1]) / (s_[k + 1] - s_[k - 1])
        assert abs(curvature_w) < 1e-3 * abs(curvature_p), (curvature_w, curvature_p)


def test_reactions_reproduce_the_shape_with_an_independent_integrator():
    """Starting from the reported wrist state and reactions, scipy's DOP853
    (rtol 1e-12) integrating the elastica ODE passes through the port and
    reproduces the tip pose with a free (moment-less) tip."""
    wrist, q = np.array([0.0, 0.0]), 2.0
    sol = solve_elastica(wrist, [0.15, 0.04], [6.0, 12.0], length=L, ei=EI, distributed_load=q,
                         wrist_angle=0.1)

    def rhs(s, z, n0):  # z = (x, y, theta, m); n(s) = n0 + (0, q) s
        nx, ny = n0[0], n0[1] + q * s
        return [math.cos(z[2]), math.sin(z[2]), z[3] / EI,
                nx * math.sin(z[2]) - ny * math.cos(z[2])]

    n0 = -sol.wrist_force
    opts = dict(method="DOP853", rtol=1e-12, atol=1e-14)
    first = solve_ivp(rhs, (0.0, sol.a), [*wrist, sol.theta_w, -sol.wrist_moment], args=(n0,),
                      **opts)
    at_port = first.y[:, -1]
    assert np.allclose(at_port[:2], sol.port_position, atol=1e-9)
    second = solve_ivp(rhs, (sol.a, L), at_port, args=(n0 - sol.port_force,), **opts)
    tip = second.y[:, -1]
    assert np.allclose(tip[:3], [sol.x_t, sol.y_t, sol.theta_t], atol=1e-9)
    assert abs(tip[3]) < 1e-9 * np.hypot(6.0, 12.0) * L


def test_step_count_is_converged():
    """The fixed-step RK4 shooting is converged: at a large load (40 N) with a
    distributed load, 48 steps per segment agree with 384 to 1e-7 L."""
    kwargs = dict(length=L, ei=EI, distributed_load=3.0)
    coarse = solve_elastica([0, 0], [0.1, 0.0], [15.0, 37.0], **kwargs)
    fine = solve_elastica([0, 0], [0.1, 0.0], [15.0, 37.0], steps=384, **kwargs)
    got = np.array([coarse.x_t, coarse.y_t, L * coarse.theta_t, coarse.a])
    ref = np.array([fine.x_t, fine.y_t, L * fine.theta_t, fine.a])
    assert np.abs(got - ref).max() < 1e-7 * L


# ---------------------------------------------------------------- effects
def test_clamped_wrist_keeps_its_angle_and_carries_a_moment():
    """A clamped wrist stays at the given angle and transmits a moment under
    load; the tip then moves less than with a pinned wrist."""
    wrist, port, force = np.array([0.0, 0.0]), np.array([0.2, 0.01]), np.array([0.0, 3.0])
    clamp = math.atan2(port[1], port[0])
    clamped = solve_elastica(wrist, port, force, length=L, ei=EI, wrist_angle=clamp)
    pinned = solve_elastica(wrist, port, force, length=L, ei=EI)
    unloaded = solve_elastica(wrist, port, [0.0, 0.0], length=L, ei=EI, wrist_angle=clamp)
    assert clamped.theta_w == clamp
    assert abs(clamped.wrist_moment) > 0.01 * np.linalg.norm(force) * L
    assert abs(unloaded.wrist_moment) < 1e-12 and unloaded.y_t == pytest.approx(
        L * math.sin(clamp), abs=1e-12)
    tip = np.array([clamped.x_t, clamped.y_t]) - unloaded.tip_position
    assert 0 < np.linalg.norm(tip) < np.linalg.norm(pinned.tip_position - unloaded.tip_position)


def test_stiffness_scale_divides_the_deflection_at_small_load():
    """kappa scales the bending stiffness: at small load the deflection from the
    straight shaft scales as 1/kappa (within 1e-4)."""
    wrist, port, force = np.array([0.0, 0.0]), np.array([0.15, 0.0]), np.array([0.0, 0.02])
    straight = np.array([L, 0.0])
    base = solve_elastica(wrist, port, force, length=L, ei=EI)
    for kappa in (0.5, 2.0):
        scaled = solve_elastica(wrist, port, force, length=L, ei=EI, stiffness_scale=kappa)
        ratio = (scaled.y_t - straight[1]) / (base.y_t - straight[1])
        assert ratio == pytest.approx(1 / kappa, rel=1e-4)


def test_compliant_port_yields_along_the_port_force():
    """A compliant port moves from its calibrated position along the force the
    shaft exerts on it (minus the force on the shaft) by |F| / k, and the
    shaft passes through the displaced port."""
    port, k = np.array([0.18, 0.05]), 2000.0
    sol = solve_elastica([0, 0], port, [1.0, -3.0], length=L, ei=EI, port_stiffness=k)
    moved = sol.port_position - port
    assert np.linalg.norm(moved) == pytest.approx(np.linalg.norm(sol.port_force) / k, rel=1e-9)
    assert np.allclose(moved, -sol.port_force / k, rtol=0, atol=1e-15)
    k_port = sol.port_index
    assert np.hypot(sol.shape_x[k_port] - sol.port_position[0],
                    sol.shape_y[k_port] - sol.port_position[1]) < 1e-10
    rigid = solve_elastica([0, 0], port, [1.0, -3.0], length=L, ei=EI)
    assert np.linalg.norm(rigid.tip_position - sol.tip_position) > 1e-4


def test_distributed_load_bends_the_shaft_downward():
    """A uniform load q in world -y lowers the tip of a horizontal shaft."""
    args = ([0, 0], [0.2, 0.0], [0.0, 0.0])
    sol = solve_elastica(*args, length=L, ei=EI, distributed_load=5.0)
    assert sol.y_t < -1e-4
    assert solve_elastica(*args, length=L, ei=EI).y_t == pytest.approx(0.0, abs=1e-15)



def test_ei_profile_varies_the_stiffness_along_the_shaft():
    """With ``ei_profile`` w the stiffness at arc length s is EI w(s / L): for a taper the
    reported wrist state and reactions, integrated by scipy's DOP853 with theta' = m / (EI w),
    pass through the port and reach the tip pose; a constant w = kappa is stiffness_scale =
    kappa; a profile that is not positive along the shaft is refused."""
    wrist, port, force = np.array([0.0, 0.0]), np.array([0.15, 0.03]), np.array([2.0, 5.0])

    def w(u):
        return 1.0 + 1.2 * (0.5 - u)

    sol = solve_elastica(wrist, port, force, length=L, ei=EI, wrist_angle=0.1, ei_profile=w)
    uniform = solve_elastica(wrist, port, force, length=L, ei=EI, wrist_angle=0.1)
    assert np.linalg.norm(sol.tip_position - uniform.tip_position) > 1e-3

    def rhs(s, z, n):
        return [math.cos(z[2]), math.sin(z[2]), z[3] / (EI * w(s / L)),
                n[0] * math.sin(z[2]) - n[1] * math.cos(z[2])]

    n0, opts = -sol.wrist_force, dict(method="DOP853", rtol=1e-12, atol=1e-14)
    first = solve_ivp(rhs, (0.0, sol.a), [*wrist, sol.theta_w, -sol.wrist_moment], args=(n0,),
                      **opts)
    assert np.allclose(first.y[:2, -1], port, atol=1e-9)
    tip = solve_ivp(rhs, (sol.a, L), first.y[:, -1], args=(n0 - sol.port_force,), **opts).y[:, -1]
    assert np.allclose(tip[:3], [sol.x_t, sol.y_t, sol.theta_t], atol=1e-9)
    assert abs(tip[3]) < 1e-9 * np.linalg.norm(force) * L
    constant = solve_elastica(wrist, port, force, length=L, ei=EI, ei_profile=lambda u: 2.0 + 0 * u)
    scaled = solve_elastica(wrist, port, force, length=L, ei=EI, stiffness_scale=2.0)
    assert np.allclose(constant.tip_position, scaled.tip_position, rtol=0, atol=1e-12)
    with pytest.raises(ElasticaError, match="ei_profile"):
        solve_elastica(wrist, port, force, length=L, ei=EI, ei_profile=lambda u: 0.5 - u)

# ---------------------------------------------------------------- failures, batches
def test_unreachable_port_is_reported():
    """A port farther from the wrist than L (or on the wrist) has no solution,
    reported by an ElasticaError that says why."""
    with pytest.raises(ElasticaError, match="cannot pass through"):
        solve_elastica([0, 0], [0.4, 0.0], [0.0, 1.0], length=L, ei=EI)
    with pytest.raises(ElasticaError, match="cannot pass through"):
        solve_elastica([0, 0], [0.0, 0.0], [0.0, 1.0], length=L, ei=EI)


def test_runaway_compliant_port_is_reported():
    """A very soft port pushed toward the wrist by a big load runs away (no
    equilibrium): the solver says so instead of returning a wrong shape."""
    with pytest.raises(ElasticaError, match="no static equilibrium"):
        solve_elastica([0, 0], [0.09, 0.0], [0.0, 30.0], length=L, ei=EI, port_stiffness=200.0)


def test_batch_rows_are_independent_problems_with_their_own_parameters():
    """The vectorised solver solves each row as its own problem: with per-row length, EI,
    stiffness scale, distributed load and clamp angle, every row's reported wrist state and
    reactions, integrated by scipy's DOP853 (the ODE written out in the test), pass through
    its port and end at its tip with a free tip; and a row's answer does not depend on its
    batch-mates (the same row solved in a batch of other, harder problems)."""
    rng = np.random.default_rng(3)
    n = 6
    wrist = rng.uniform(-0.05, 0.05, (n, 2))
    port = wrist + np.c_[rng.uniform(0.12, 0.25, n), rng.uniform(-0.05, 0.05, n)]
    force = rng.normal(0, 3, (n, 2))
    length = rng.uniform(0.3, 0.4, n)
    ei = rng.uniform(0.8, 1.5, n)
    kappa = rng.uniform(0.7, 1.3, n)
    q = rng.uniform(0.0, 3.0, n)
    clamp = np.where(np.arange(n) % 2 == 0, np.nan,
                     np.arctan2(*(port - wrist).T[::-1]) + 0.05)
    kw = dict(length=length, ei=ei, stiffness_scale=kappa, distributed_load=q, clamp_angle=clamp)
    batch = solve_elastica_batch(wrist, port, force, **kw)
    assert batch.converged.all()
    for i in range(n):
        def rhs(s, z, n0, i=i):  # z = (x, y, theta, m); n(s) = n0 + (0, q) s; m' = EI theta''
            nx, ny = n0[0], n0[1] + q[i] * s
            return [math.cos(z[2]), math.sin(z[2]), z[3] / (ei[i] * kappa[i]),
                    nx * math.sin(z[2]) - ny * math.cos(z[2])]

        n0 = -batch.wrist_force[i]
        opts = dict(method="DOP853", rtol=1e-12, atol=1e-14)
        z0 = [*wrist[i], batch.theta_w[i], -batch.wrist_moment[i]]
        first = solve_ivp(rhs, (0.0, batch.a[i]), z0, args=(n0,), **opts).y[:, -1]
        assert np.allclose(first[:2], port[i], atol=1e-8), i
        tip = solve_ivp(rhs, (batch.a[i], length[i]), first, args=(n0 - batch.port_force[i],),
                        **opts).y[:, -1]
        assert np.allclose(tip[:3], [batch.x_t[i], batch.y_t[i], batch.theta_t[i]], atol=1e-8), i
        assert abs(tip[3]) < 1e-8 * np.linalg.norm(force[i]) * length[i], i
        # the wrist condition, read off the recorded shape (positions and angles), O(h^2)
        sx, sy, th = batch.shape_x[i], batch.shape_y[i], batch.shape_theta[i]
        h = batch.shape_s[i, 1] - batch.shape_s[i, 0]
        if np.isnan(clamp[i]):  # pinned: theta'(0) = m(0)/EI = 0
            assert abs((-3 * th[0] + 4 * th[1] - th[2]) / (2 * h)) < 1e-3 * np.abs(np.diff(th)).max() / h
        else:  # clamped: the shape leaves the wrist along the clamp angle
            dx, dy = ((-3 * c[0] + 4 * c[1] - c[2]) / (2 * h) for c in (sx, sy))
            assert math.atan2(dy, dx) == pytest.approx(clamp[i], abs=1e-4)
    # row independence: the rows reversed, among two heavily loaded extra problems
    order = np.r_[np.arange(n)[::-1], 0, 1]
    heavy = np.r_[force[::-1], [[20.0, 35.0], [-25.0, 30.0]]]
    again = solve_elastica_batch(wrist[order], port[order], heavy,
                                 **{k: v[order] for k, v in kw.items()})
    rev = order[:n]
    for name in ("x_t", "y_t", "theta_t", "theta_w", "a"):
        np.testing.assert_allclose(getattr(again, name)[:n], getattr(batch, name)[rev],
                                   rtol=0, atol=1e-12, err_msg=name)


def test_importing_the_truth_simulator_loads_no_model_code():
    """Stronger than the AST check: a fresh interpreter that imports and runs the
    truth simulator has no flexjac (model), derive or generated module loaded."""
    import subprocess

    code = ("import sys, flexjac_truth.sessions, flexjac_truth.elastica as e; "
            "e.solve_elastica([0, 0], [0.2, 0], [0, 1.0], length=0.355, ei=1.15); "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('flexjac', 'derive', 'casadi', 'sympy')]; "
            "print(bad); sys.exit(1 if bad else 0)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
