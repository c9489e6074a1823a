"""`python -m derive --model MODEL.toml`: the catalogue of a model with effects.

MODEL.toml (written by `flexjac diagnose`)::

    name = "session"            # symbol prefix flexjac_<name>_
    length_m = 0.355
    ei_n_m2 = 1.15              # nominal EI
    [[effects]]
    name = "distributed_load"   # names of shared/spec/dataset.md
    value = 0.8                 # its parameter (q N/m, beta rad, kappa, k N/m), if it has one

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

import hashlib
import math
import re
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import sympy as sp

from derive import beam, effects, functions, inversion
from derive.functions import ESTIMATE_OUT, J_OUT, Spec, sized_inputs
from derive.to_casadi import Translator


@dataclass
class ModelSpec:
    name: str
    length_m: float
    ei_n_m2: float
    effects: dict[str, float | None] = field(default_factory=dict)
    path: Path | None = None

    @property
    def clamp(self) -> bool:
        return "wrist_clamp" in self.effects

    def params(self) -> list[float]:
        """(q, beta, kappa, compliance = 1/k) with the neutral value for absent effects."""
        e = self.effects
        k = e.get("port_compliance")
        return [e.get("distributed_load") or 0.0, e.get("tip_angle_bias") or 0.0,
                e.get("stiffness_scale") or 1.0, 0.0 if not k else 1.0 / k]


class ModelFileError(ValueError):
    pass


def load_toml(path: Path) -> ModelSpec:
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
    for i, entry in enumerate(data.get("effects", [])):
        ename = entry.get("name") if isinstance(entry, dict) else None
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
        if ename != "none":
            found[ename] = None if value is None else float(value)
    return ModelSpec(name, float(data["length_m"]), float(data["ei_n_m2"]), found, path)


#: The effect parameters as SymPy symbols (values or CasADi inputs are put in by Translator).
Q, BETA, KAPPA, COMPLIANCE, EI = sp.symbols("q_n_per_m beta_rad kappa compliance_m_per_n ei_n_m2",
                                            real=True)


def _pinned_estimate():
    """Closed-form inversion with the effects: eqs. (9), (13), (14) with the bias removed, the
    uniform load's end slopes subtracted, then eqs. (11), (12), (10) and (8).  In the symbols
    Q, BETA, KAPPA, EI."""
    q, beta, kappa = Q, BETA, KAPPA
    kei = kappa * EI
    inv = inversion
    phi = sp.atan2(inv.y_t - inv.y_w, inv.x_t - inv.x_w)  # eq. (9)
    wn = -q * sp.cos(phi) / kei
    udl0 = sp.diff(effects.udl_pinned(beam.x_m, wn, beam.L), beam.x_m)
    s0 = sp.tan(inv.theta_w - phi) - udl0.subs(beam.x_m, 0)  # eq. (13), less the load's slope
    sL = sp.tan(inv.theta_t - beta - phi) - udl0.subs(beam.x_m, beam.L)  # eq. (14)
    a = inv.port_arc_length(s0, sL, beam.L)  # eq. (12)
    c = inv.port_force_over_ei(s0, sL, a, beam.L)  # eq. (11), per kappa EI
    y_a = beam.port_deflection(a, c, beam.L) + effects.udl_pinned(a, wn, beam.L)  # eq. (10) + load
    px = sp.cos(phi) * a - sp.sin(phi) * y_a + inv.x_w  # eq. (8)
    py = sp.sin(phi) * a + sp.cos(phi) * y_a + inv.y_w
    return [a, c * kappa, y_a, px, py, phi, sL - s0]


def _clamped_estimate(p, x):
    """Clamped wrist with a known (calibrated) port: y(a) and y(L) in the frame of theta_w are
    linear in F_p/EI and F_t/EI (a compliant port adds F_p/k to y(a)); solve them.
    ``p`` = (q, beta, kappa, compliance, ei), numbers or CasADi expressions."""
    q, beta, kappa, compliance, ei = p
    kei = kappa * ei
    wp, tp, pp, length = x["wrist_pose"], x["tip_pose"], x["port_position"], x["length"][0]
    t = ca.vertcat(ca.cos(wp[2]), ca.sin(wp[2]))
    n = ca.vertcat(-ca.sin(wp[2]), ca.cos(wp[2]))
    a_, y_rest = ca.dot(pp - wp[:2], t), ca.dot(pp - wp[:2], n)
    rel_tip = tp[:2] - wp[:2]
    y_tip = length * ca.dot(rel_tip, n) / ca.dot(rel_tip, t)  # the tip sits at L (cos, sin)(theta_w + chi)
    wn = -q * ca.cos(wp[2]) / kei
    left, right = effects.clamped_branches(beam.x_m, beam.a, 0, 0, effects.w, beam.L)
    load_a = Translator({beam.a: a_, beam.L: length, effects.w: wn, beam.x_m: a_})(left)
    load_L = Translator({beam.a: a_, beam.L: length, effects.w: wn, beam.x_m: length})(right)
    # y(a) = y_rest + c kEI/k  and  y(L) = y_tip, each linear in (c, c_t) by clamped_branches
    m11, m12 = -a_**3 / 3 - compliance * kei, a_**2 * (3 * length - a_) / 6
    m21, m22 = -a_**2 * (3 * length - a_) / 6, length**3 / 3
    ra, rL = y_rest - load_a, y_tip - load_L
    c = (m22 * ra - m12 * rL) / (m11 * m22 - m12 * m21)
    port = pp + c * compliance * kei * n
    slope = ca.tan(tp[2] - beta - wp[2])
    phi = ca.atan2(tp[1] - wp[1], tp[0] - wp[0])
    return [a_, c * kappa, y_rest + c * compliance * kei, port[0], port[1], phi, slope], c


def _jacobian(clamp: bool, p, wrist_pose, port_rest, c_kei, length):
    """d tip / d wrist position, port (at rest) and F_p/EI fixed: AD of the Newton equilibrium."""
    q, beta, kappa, compliance, ei = p
    kei = kappa * ei
    pw = ca.SX.sym("pw", 2)
    eq = effects.equilibrium(clamp, pw, wrist_pose[2], port_rest, length, "port", c_kei,
                             q / kei, compliance * kei)
    tip = ca.vertcat(eq["tip_x"], eq["tip_y"])
    J = ca.jacobian(tip, pw)  # eq. (5), by AD through the converged Newton iterate
    J = ca.substitute(J, pw, wrist_pose[:2])
    return [J[0, 0], J[0, 1], J[1, 0], J[1, 1]]


def _specs(clamp: bool, p, bound: list, note: str) -> list[Spec]:
    """The functions of an effect model: ``p`` = (q, beta, kappa, compliance, ei) as numbers
    (a specialized model) or taken from the inputs ``bound`` (the parametric catalogue:
    ("ei", 1), ("params", 4) appended to every function's inputs)."""
    wp, tp = functions.WRIST_POSE, functions.TIP_POSE
    base = {f.name: f for f in functions.catalogue()}

    def values(x):
        if not bound:
            return p
        prm, ei = x["params"], x["ei"][0]
        return (prm[0], prm[1], prm[2], prm[3], ei)

    def predict(x):
        q, beta, kappa, compliance, ei = values(x)
        build = effects.predict_builder(clamp)
        return build({**x, "ei": ca.vertcat(ei), "params": ca.vertcat(q, beta, kappa, compliance)})

    def forward_port(x):
        q, beta, kappa, compliance, ei = values(x)
        kei = kappa * ei
        eq = effects.equilibrium(clamp, x["wrist_pose"][:2], x["wrist_pose"][2],
                                 x["port_position"], x["length"][0], "port",
                                 x["force_over_ei"][0] / kappa, q / kei, compliance * kei)
        return [eq["tip_x"], eq["tip_y"], eq["tip_angle_true"] + beta, eq["wrist_angle"], eq["a"],
                eq["residual"]]

    def pipeline(x):
        pv = values(x)
        q, beta, kappa, compliance, ei = pv
        kei = kappa * ei
        if clamp:
            est, c_kei = _clamped_estimate(pv, x)
            return _jacobian(clamp, pv, x["wrist_pose"], x["port_position"], c_kei,
                             x["length"][0]) + est
        syms = [s for _, ss in (wp, tp) for s in ss] + [beam.L, Q, BETA, KAPPA, EI]
        vals = ([x["wrist_pose"][i] for i in range(3)] + [x["tip_pose"][i] for i in range(3)]
                + [x["length"][0], q, beta, kappa, ei])
        tr = Translator({s: (v if isinstance(v, ca.SX) else ca.SX(v)) for s, v in zip(syms, vals)})
        est = [tr(e) for e in _pinned_estimate()]
        c_kei = est[1] / kappa
        port_actual = ca.vertcat(est[3], est[4])
        n = ca.vertcat(-ca.sin(est[5]), ca.cos(est[5]))
        port_rest = port_actual - c_kei * compliance * kei * n  # where the port sits unloaded
        return _jacobian(clamp, pv, x["wrist_pose"], port_rest, c_kei, x["length"][0]) + est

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
    q, beta, kappa, compliance = spec.params()
    note = f" Model '{spec.name}': {', '.join(spec.effects) or 'no effects'}."
    return _specs(spec.clamp, (q, beta, kappa, compliance, spec.ei_n_m2), [], note)


#: The inputs that carry the effects in the parametric catalogue (derive/effects.py's order).
BOUND = sized_inputs([("ei", 1), ("params", 4)])


def parametric_catalogue() -> list[Spec]:
    """Every effect of the contract with its parameters as inputs, for a pinned and a clamped
    wrist (prefixed pinned_ / clamped_), plus the lever and the metric: the artifact that
    `flexjac.load_model` evaluates for any model.toml without regenerating.  Neutral
    parameters (ei, q=0, beta=0, kappa=1, 1/k=0) give the paper's model."""
    out = []
    for clamp in (False, True):
        tag = "clamped" if clamp else "pinned"
        for s in _specs(clamp, None, BOUND, f" {tag.capitalize()} wrist; params = (q N/m, beta "
                        "rad, kappa, 1/k m/N), ei N m^2."):
            s.name = f"{tag}_{s.name}"
            out.append(s)
    base = {f.name: f for f in functions.catalogue()}
    return out + [base["lever_jacobian"], base["motion_error"]]


def output_folder(model_path: Path) -> Path:
    return Path(model_path).parent / "generated"


def main(model_path: Path, out: Path | None, check: bool = False) -> int:
    from derive import codegen

    try:
        spec = load_toml(model_path)
    except ModelFileError as exc:
        print(f"regenerate: error: {exc}", file=sys.stderr)
        return 2
    out = out or output_folder(model_path)
    extra = Path(model_path).read_bytes()
    if check:
        problems = codegen.check(out, model_extra=extra)
        for p in problems:
            print(f"check-generated: {p}", file=sys.stderr)
        return 1 if problems else 0
    manifest = codegen.generate(out, prefix=f"flexjac_{spec.name}_", specs=catalogue(spec),
                                model_extra=extra, model_name=spec.name, batch=False, docs=None,
                                model_meta={"length_m": spec.length_m, "ei_n_m2": spec.ei_n_m2,
                                            "model_toml_sha256": hashlib.sha256(extra).hexdigest(),
                                            "effects": spec.effects, "clamp": spec.clamp,
                                            "numeric_effects": [e for e in spec.effects
                                                                if effects.PARAMETERS[e] is None
                                                                and e == "large_deflection"]})
    ops = sum(f["operations"] for f in manifest["functions"])
    print(f"regenerate: model '{spec.name}' ({', '.join(spec.effects) or 'no effects'}): "
          f"{len(manifest['functions'])} functions, {ops} operations -> {out}")
    return 0
