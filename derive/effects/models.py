"""`python -m derive --model MODEL.toml`: the catalogue of a model with effects (written by
derive/effects/artifact.py).

MODEL.toml (written by `flexjac diagnose`)::

    name = "session"            # symbol prefix flexjac_<name>_
    length_m = 0.355
    ei_n_m2 = 1.15              # nominal EI
    [[effects]]
    name = "distributed_load"   # names of shared/spec/dataset.md
    value = 0.8                 # its parameter (q N/m, beta rad, kappa, k N/m, d m, tau s, epsilon)

The fitted values are baked into the generated functions.  The catalogue
keeps the paper's names and layouts where it can (estimate,
flexion_jacobian, lever_jacobian, motion_error) and adds predict (a
dataset row's tip pose from the world tip force) and forward_port_force
(F_p/EI held, as the paper holds it for the Jacobian).  Pinned-wrist
models invert the poses in closed form (the uniform load's end slopes
are subtracted before eqs. 11-12); a clamped wrist makes the port
unobservable from the poses, so its estimate and flexion_jacobian take
the port position as a fourth input.  large_deflection has no closed
form: it is recorded in the manifest and evaluated numerically at run
time (flexjac.elastica_model).
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import sympy as sp

from ..codegen.spec import Spec, sized_inputs
from ..codegen.to_casadi import Translator
from ..planar import beam, functions, inversion
from ..planar.functions import ESTIMATE_OUT, J_OUT
from . import effects


@dataclass
class ModelSpec:
    name: str
    length_m: float
    ei_n_m2: float
    effects: dict[str, float | None] = field(default_factory=dict)
    path: Path | None = None
    user: list = field(default_factory=list)  # derive.effects.user_effects.UserEffect, in effects too

    @property
    def clamp(self) -> bool:
        return "wrist_clamp" in self.effects

    def params(self) -> list[float]:
        """(q, beta, kappa, compliance = 1/k, d, epsilon) with the neutral value for absent
        effects (stream_lag is applied at run time: not a parameter of the generated code)."""
        e = self.effects
        k = e.get("port_compliance")
        return [e.get("distributed_load") or 0.0, e.get("tip_angle_bias") or 0.0,
                e.get("stiffness_scale") or 1.0, 0.0 if not k else 1.0 / k,
                e.get("tip_sensor_offset") or 0.0, e.get("wrist_angle_scale") or 0.0]


class ModelFileError(ValueError):
    pass


def load_toml(path: Path, *, trust: bool = False) -> ModelSpec:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ModelFileError(f"{path}: no such model file") from None
    except tomllib.TOMLDecodeError as exc:
        raise ModelFileError(f"{path}: not valid TOML: {exc}") from None
    for key in ("length_m", "ei_n_m2"):
        value = data.get(key)
        if not isinstance(value, (int, float)) or not (math.isfinite(value) and value > 0):
            raise ModelFileError(f"{path}: '{key}' must be a number > 0, got {value!r}")
    name = re.sub(r"[^a-z0-9]+", "_", str(data.get("name", path.stem)).lower()).strip("_") or "model"
    found: dict[str, float | None] = {}
    user = _user_effects(path, data, trust)
    for i, entry in enumerate(data.get("effects", [])):
        ename = entry.get("name") if isinstance(entry, dict) else None
        if ename in {e.name for e in user}:
            value = entry.get("value")
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ModelFileError(f"{path}: effects[{i}] {ename} needs a finite 'value'")
            found[ename] = float(value)
            continue
        if ename not in effects.EFFECTS:
            raise ModelFileError(f"{path}: effects[{i}].name {ename!r} is not one of "
                                 f"{', '.join(effects.EFFECTS)}")
        param = effects.PARAMETERS[ename]
        value = entry.get("value")
        if param is None and value is not None:
            raise ModelFileError(f"{path}: effects[{i}] {ename} takes no value")
        if param is not None:
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ModelFileError(f"{path}: effects[{i}] {ename} needs a finite 'value' ({param[1]})")
            if ename in ("stiffness_scale", "port_compliance") and value <= 0:
                raise ModelFileError(f"{path}: effects[{i}] {ename} value must be > 0")
            if ename == "tip_sensor_offset" and not 0 <= value < data["length_m"] / 2:
                raise ModelFileError(f"{path}: effects[{i}] {ename} value must lie in [0, L/2)")
            if ename == "wrist_angle_scale" and not -0.5 < value < 0.5:
                raise ModelFileError(f"{path}: effects[{i}] {ename} value must lie in (-0.5, 0.5)")
            if ename == "wrench_scale" and not 0 < value < math.inf:
                raise ModelFileError(f"{path}: effects[{i}] {ename} value must be > 0")
        if ename != "none":
            found[ename] = None if value is None else float(value)
    return ModelSpec(name, float(data["length_m"]), float(data["ei_n_m2"]), found, path,
                     [e for e in user if e.name in found])


def _user_effects(path: Path, data: dict, trust: bool = False) -> list:
    """The user effects files a model.toml names (key user_effects, paths relative to it;
    outside its folder only with ``trust``, user_effects.locate)."""
    from . import user_effects

    declared = [e for e in data.get("user_effects", []) if isinstance(e, dict)]
    try:  # confined to the model's folder and hash-checked before any file runs
        found = user_effects.load_all([user_effects.locate(path, str(e.get("file")), trust=trust)
                                       for e in declared],
                                      [str(e.get("sha256")) for e in declared])
    except user_effects.UserEffectError as exc:
        raise ModelFileError(f"{path}: key 'user_effects': {exc}") from None
    for entry, effect in zip(declared, found):
        if entry.get("name") != effect.name:
            raise ModelFileError(f"{path}: key 'user_effects': {effect.path} defines "
                                 f"{effect.name!r}, not {entry.get('name')!r}")
        if entry.get("sha256") != effect.sha256:
            raise ModelFileError(f"{path}: key 'user_effects': {effect.path} changed since the "
                                 "model was diagnosed (sha256 differs): diagnose again")
    return found


def user_bytes(spec: ModelSpec) -> bytes:
    """The user effects files' bytes: part of the model's source hash (check-generated)."""
    return b"".join(e.path.read_bytes() for e in spec.user)


#: The effect parameters as SymPy symbols (values or CasADi inputs are put in by Translator).
Q, BETA, KAPPA, COMPLIANCE, EI = sp.symbols("q_n_per_m beta_rad kappa compliance_m_per_n ei_n_m2",
                                            real=True)


def _pinned_estimate(user=()):
    """Closed-form inversion with the effects: eqs. (9), (13), (14) with the bias removed, the
    uniform load's (and the user effects') end slopes subtracted, then eqs. (11), (12), (10)
    and (8).  In the symbols Q, BETA, KAPPA, EI; ``user``: (UserEffect, value) pairs."""
    q, beta, kappa = Q, BETA, KAPPA
    kei = kappa * EI
    inv = inversion
    phi = sp.atan2(inv.y_t - inv.y_w, inv.x_t - inv.x_w)  # eq. (9)
    wn = -q * sp.cos(phi) / kei
    added = sum((e.pinned.subs({e.kei: kei, e.value: v}) for e, v in user), sp.Integer(0))
    udl0 = sp.diff(effects.udl_pinned(beam.x_m, wn, beam.L) + added, beam.x_m)
    s0 = sp.tan(inv.theta_w - phi) - udl0.subs(beam.x_m, 0)  # eq. (13), less the load's slope
    sL = sp.tan(inv.theta_t - beta - phi) - udl0.subs(beam.x_m, beam.L)  # eq. (14)
    a = inv.port_arc_length(s0, sL, beam.L)  # eq. (12)
    c = inv.port_force_over_ei(s0, sL, a, beam.L)  # eq. (11), per kappa EI
    y_a = (beam.port_deflection(a, c, beam.L) + effects.udl_pinned(a, wn, beam.L)  # eq. (10) + load
           + added.subs(beam.x_m, a))
    px = sp.cos(phi) * a - sp.sin(phi) * y_a + inv.x_w  # eq. (8)
    py = sp.sin(phi) * a + sp.cos(phi) * y_a + inv.y_w
    return [a, c * kappa, y_a, px, py, phi, sL - s0]


def _zero(value) -> bool:
    """A parameter known to be 0 when the code is generated (a specialized model without it)."""
    return isinstance(value, (int, float)) and value == 0


def _clamped_estimate(p, x, offset=0.0, user=()):
    """Clamped wrist with a known (calibrated) port: y(a) and y(L) in the frame of theta_w are
    linear in F_p/EI and F_t/EI (a compliant port adds F_p/k to y(a)); solve them.
    ``p`` = (q, beta, kappa, compliance, ei), numbers or CasADi expressions; ``offset`` d:
    the tip pose is the shaft point at s = L - d (effects.sensor_pose), so y(s) replaces
    y(L), still linear in (F_p, F_t)."""
    q, beta, kappa, compliance, ei = p
    kei = kappa * ei
    wp, tp, pp, length = x["wrist_pose"], x["tip_pose"], x["port_position"], x["length"][0]
    t = ca.vertcat(ca.cos(wp[2]), ca.sin(wp[2]))
    n = ca.vertcat(-ca.sin(wp[2]), ca.cos(wp[2]))
    a_, y_rest = ca.dot(pp - wp[:2], t), ca.dot(pp - wp[:2], n)
    rel_tip = tp[:2] - wp[:2]
    s_ = length if _zero(offset) else length - offset
    y_tip = s_ * ca.dot(rel_tip, n) / ca.dot(rel_tip, t)  # the tip sits at L (cos, sin)(theta_w + chi)
    wn = -q * ca.cos(wp[2]) / kei
    left, right = effects.clamped_branches(beam.x_m, beam.a, 0, 0, effects.w, beam.L)
    load_a = Translator({beam.a: a_, beam.L: length, effects.w: wn, beam.x_m: a_})(left)
    load_L = Translator({beam.a: a_, beam.L: length, effects.w: wn, beam.x_m: s_})(right)
    y_user, dy_user, _ = effects.extra_shape([(e, {e.kei: kei, e.value: v}) for e, v in user],
                                             True, length)
    if user:  # the user effects' shapes: loads too, independent of (c, c_t)
        load_a, load_L = load_a + y_user(a_), load_L + y_user(s_)
    # y(a) = y_rest + c kEI/k  and  y(s) = y_tip, each linear in (c, c_t) by clamped_branches
    m11, m12 = -a_**3 / 3 - compliance * kei, a_**2 * (3 * length - a_) / 6
    m21, m22 = -a_**2 * (3 * s_ - a_) / 6, s_**2 * (3 * length - s_) / 6
    ra, rL = y_rest - load_a, y_tip - load_L
    det = m11 * m22 - m12 * m21
    c = (m22 * ra - m12 * rL) / det
    port = pp + c * compliance * kei * n
    slope = ca.tan(tp[2] - beta - wp[2])
    if not _zero(offset):  # the slope at L: the one recorded at s plus the shape's y'(L) - y'(s)
        ct_ = (m11 * rL - m21 * ra) / det
        _, right_full = effects.clamped_branches(beam.x_m, beam.a, beam.c, effects.ct, effects.w,
                                                 beam.L)
        dright = sp.diff(right_full, beam.x_m)
        vals = {beam.a: a_, beam.L: length, effects.w: wn, beam.c: c, effects.ct: ct_}
        slope = (slope + Translator({**vals, beam.x_m: length})(dright)
                 - Translator({**vals, beam.x_m: s_})(dright))
        if user:
            slope = slope + dy_user(length) - dy_user(s_)
    phi = ca.atan2(tp[1] - wp[1], tp[0] - wp[0])
    return [a_, c * kappa, y_rest + c * compliance * kei, port[0], port[1], phi, slope], c


def _jacobian(clamp: bool, p, wrist_pose, port_rest, c_kei, length, extra=()):
    """d tip / d wrist position, port (at rest) and F_p/EI fixed: AD of the Newton equilibrium."""
    q, beta, kappa, compliance, ei = p
    kei = kappa * ei
    pw = ca.SX.sym("pw", 2)
    eq = effects.equilibrium(clamp, pw, wrist_pose[2], port_rest, length, "port", c_kei,
                             q / kei, compliance * kei, extra=extra)
    tip = ca.vertcat(eq["tip_x"], eq["tip_y"])
    J = ca.jacobian(tip, pw)  # eq. (5), by AD through the converged Newton iterate
    J = ca.substitute(J, pw, wrist_pose[:2])
    return [J[0, 0], J[0, 1], J[1, 0], J[1, 1]]


#: Fixed-point steps of the pinned inversion with a tip sensor offset (the sensor-to-tip
#: shift depends on the estimate only through the bending, O(d F_p / EI): 5 steps leave
#: < 1e-12 of it at the loads of the contract)
OFFSET_STEPS = 5


def _sensor_to_tip(est, p, offset, length):
    """(tip - sensor) of the pinned shape of estimate ``est``: world position shift (2) and
    tangent angle shift, the sensor at s = L - d (effects.sensor_pose)."""
    q, beta, kappa, compliance, ei = p
    y_fn, dy_fn = effects._shape_functions(False)
    a_, c_kei, phi = est[0], est[1] / kappa, est[5]
    wn = -q * ca.cos(phi) / (kappa * ei)
    s_ = length - offset
    direction = phi + ca.atan2(y_fn(s_, a_, c_kei, ca.SX(0), wn, length), s_)
    return ca.vertcat(length * ca.cos(phi) - s_ * ca.cos(direction),
                      length * ca.sin(phi) - s_ * ca.sin(direction),
                      ca.atan(dy_fn(length, a_, c_kei, ca.SX(0), wn, length))
                      - ca.atan(dy_fn(s_, a_, c_kei, ca.SX(0), wn, length)))


def _specs(clamp: bool, p, bound: list, note: str, sensors=(0.0, 0.0), user=()) -> list[Spec]:
    """The functions of an effect model: ``p`` = (q, beta, kappa, compliance, ei) and
    ``sensors`` = (d, epsilon) as numbers (a specialized model) or taken from the inputs
    ``bound`` (the parametric catalogue: ("ei", 1), ("params", 6) appended to every
    function's inputs).  With the sensor effects the pose inputs are the recorded ones
    (tip pose at s = L - d, theta_w read by the scaled encoder) and forward and predict
    give the recorded poses; the Jacobian stays that of the true tip (what moves).
    ``user``: (UserEffect, value) of a specialized model: their shapes in every function
    (with tip_sensor_offset, the pinned sensor-to-tip shift ignores them)."""
    wp, tp = functions.WRIST_POSE, functions.TIP_POSE
    base = {f.name: f for f in functions.catalogue()}
    with_sensors = bool(bound) or not all(_zero(v) for v in sensors)

    def values(x):
        if not bound:
            return p
        prm, ei = x["params"], x["ei"][0]
        return (prm[0], prm[1], prm[2], prm[3], ei)

    def sensor_values(x):
        return sensors if not bound else (x["params"][4], x["params"][5])

    def true_wrist(x):
        """The wrist pose with the true angle theta_w / (1 + epsilon)."""
        eps = sensor_values(x)[1]
        w_ = x["wrist_pose"]
        return w_ if _zero(eps) else ca.vertcat(w_[0], w_[1], w_[2] / (1 + eps))

    def extra(kei):
        return [(e, {e.kei: kei, e.value: v}) for e, v in user]

    def predict(x):
        q, beta, kappa, compliance, ei = values(x)
        build = effects.predict_builder(clamp, sensors=with_sensors or bool(user),
                                        user=[e for e, _ in user])
        prm = [q, beta, kappa, compliance] + (list(sensor_values(x)) if with_sensors or user
                                              else []) + [v for _, v in user]
        return build({**x, "ei": ca.vertcat(ei), "params": ca.vertcat(*prm)})

    def forward_port(x):
        q, beta, kappa, compliance, ei = values(x)
        d, eps = sensor_values(x)
        kei = kappa * ei
        eq = effects.equilibrium(clamp, x["wrist_pose"][:2], true_wrist(x)[2],
                                 x["port_position"], x["length"][0], "port",
                                 x["force_over_ei"][0] / kappa, q / kei, compliance * kei,
                                 offset=d if with_sensors else None, extra=extra(kei))
        if not with_sensors:
            return [eq["tip_x"], eq["tip_y"], eq["tip_angle_true"] + beta, eq["wrist_angle"],
                    eq["a"], eq["residual"]]
        return [eq["sensor_x"], eq["sensor_y"], eq["sensor_angle_true"] + beta,
                effects.recorded_wrist_angle(eq["wrist_angle"], eps), eq["a"], eq["residual"]]

    def pipeline(x):
        pv = values(x)
        q, beta, kappa, compliance, ei = pv
        d = sensor_values(x)[0]
        kei = kappa * ei
        wt = true_wrist(x)
        if clamp:
            est, c_kei = _clamped_estimate(pv, {**x, "wrist_pose": wt}, offset=d, user=user)
            return _jacobian(clamp, pv, wt, x["port_position"], c_kei, x["length"][0],
                             extra(kei)) + est
        syms = [s for _, ss in (wp, tp) for s in ss] + [beam.L, Q, BETA, KAPPA, EI]
        exprs = _pinned_estimate(user)

        def estimate_at(tip):
            vals = ([wt[i] for i in range(3)] + [tip[i] for i in range(3)]
                    + [x["length"][0], q, beta, kappa, ei])
            tr = Translator({s: (v if isinstance(v, ca.SX) else ca.SX(v)) for s, v in zip(syms, vals)})
            return [tr(e) for e in exprs]

        tip = x["tip_pose"]
        if not _zero(d):  # the tip from the sensor: rigid extension first, then the shape's
            rec = tip
            tip = ca.vertcat(rec[0] + d * ca.cos(rec[2] - beta), rec[1] + d * ca.sin(rec[2] - beta),
                             rec[2])
            for _ in range(OFFSET_STEPS):
                tip = rec + _sensor_to_tip(estimate_at(tip), pv, d, x["length"][0])
        est = estimate_at(tip)
        c_kei = est[1] / kappa
        port_actual = ca.vertcat(est[3], est[4])
        n = ca.vertcat(-ca.sin(est[5]), ca.cos(est[5]))
        port_rest = port_actual - c_kei * compliance * kei * n  # where the port sits unloaded
        return _jacobian(clamp, pv, wt, port_rest, c_kei, x["length"][0], extra(kei)) + est

    def estimate(x):
        return pipeline(x)[4:]

    pipe_inputs = [wp, tp, functions.LENGTH] + ([functions.PORT_POS] if clamp else []) + bound
    sized = sized_inputs(effects.PREDICT_INPUTS[:3] + [("length", 1)]) + bound
    out = [
        Spec("estimate", "Model parameters from the endpoint poses" +
             (" and the port (clamped wrist)." if clamp else ".") + note,
             pipe_inputs, ESTIMATE_OUT, builder=estimate),
        Spec("flexion_jacobian", "Estimate, then J_i with the port and F_p/EI fixed (AD through "
             "the equilibrium). Outputs J row-major, then the estimate." + note,
             pipe_inputs, J_OUT + ESTIMATE_OUT, builder=pipeline),
        Spec("forward_port_force", "Fixed port, F_p/EI (nominal EI) given." + note,
             [wp, functions.PORT_POS, ("force_over_ei", [beam.c]), functions.LENGTH] + bound,
             functions.FORWARD_OUT, builder=forward_port),
        Spec("predict", "Tip pose of a dataset row (world tip force, N) with the effects." + note,
             sized, effects.PREDICT_OUTPUTS, builder=predict),
    ]
    return out + ([base["lever_jacobian"], base["motion_error"]] if not bound else [])


def catalogue(spec: ModelSpec) -> list[Spec]:
    """A specialized model: the fitted values of model.toml folded in."""
    q, beta, kappa, compliance, d, eps = spec.params()
    note = f" Model '{spec.name}': {', '.join(spec.effects) or 'no effects'}."
    user = [(e, spec.effects[e.name]) for e in spec.user]
    return _specs(spec.clamp, (q, beta, kappa, compliance, spec.ei_n_m2), [], note, (d, eps), user)


#: The inputs that carry the effects in the parametric catalogue (derive/effects/effects.py's order).
BOUND = sized_inputs([("ei", 1), ("params", 6)])


def parametric_catalogue() -> list[Spec]:
    """Every effect of the contract with its parameters as inputs, for a pinned and a clamped
    wrist (prefixed pinned_ / clamped_), plus the lever and the metric: the artifact that
    `flexjac.load_model` evaluates for any model.toml without regenerating.  Neutral
    parameters (ei, q=0, beta=0, kappa=1, 1/k=0, d=0, epsilon=0) give the paper's model."""
    out = []
    for clamp in (False, True):
        tag = "clamped" if clamp else "pinned"
        for s in _specs(clamp, None, BOUND, f" {tag.capitalize()} wrist; params = (q N/m, beta "
                        "rad, kappa, 1/k m/N, d m, epsilon), ei N m^2."):
            s.name = f"{tag}_{s.name}"
            out.append(s)
    base = {f.name: f for f in functions.catalogue()}
    return out + [base["lever_jacobian"], base["motion_error"]]
