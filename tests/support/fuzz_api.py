"""Fuzz the public API (issue 9): random shapes, dtypes, byte orders, strides, NaN/inf
placements, zero and huge sizes, for one function per process.

    python tests/support/fuzz_api.py FUNCTION N_CASES SEED

Each case derives the inputs from a valid configuration and disturbs one or two of them.
The promise checked: every input is computed exactly as its float64 C-order equivalent
(the result equals the call on ``np.ascontiguousarray(x, dtype=float64)``, bit for bit,
and is never a silent NaN) or refused with an exception (ValueError / FlexionError) whose
message names the argument.  Prints one JSON line (cases, computed, refused, failures);
a crash of this process (a signal) is what the calling test looks for first.
"""

from __future__ import annotations

import json
import sys

import numpy as np

import flexjac

L = 0.355
ARGS = {  # function -> (argument names in call order, widths (None: scalar), kwargs names)
    "flexion_jacobian": (("wrist_pose", "tip_pose"), {"port_hint": 2}),
    "flexion_jacobian_info": (("wrist_pose", "tip_pose"), {"port_hint": 2}),
    "estimate": (("wrist_pose", "tip_pose"), {}),
    "controller_step": (("wrist_pose", "tip_pose", "target_position"), {"port_hint": 2,
                                                                        "robot_jacobian": 4}),
    "forward": (("wrist_position", "port_position", "port_force_over_ei"), {}),
    "lever_jacobian": (("wrist_position", "port_position"), {}),
    "motion_error": (("j_true", "j_est"), {}),
}
WIDTH = {"wrist_pose": 3, "tip_pose": 3, "target_position": 2, "port_hint": 2, "wrist_position": 2,
         "port_position": 2, "robot_jacobian": 4, "j_true": 4, "j_est": 4}


def base(n: int, rng) -> dict:
    """A valid configuration of n rows (n = 0: an empty batch; None: one configuration)."""
    m = 1 if n is None else max(n, 1)
    port = rng.uniform(-0.02, 0.02, (m, 2))
    d = rng.uniform(0.3, 0.7, m) * L
    ang = rng.uniform(-np.pi, np.pi, m)
    wrist = port - d[:, None] * np.c_[np.cos(ang), np.sin(ang)]
    c = rng.choice([-1, 1], m) * rng.uniform(1, 8, m)
    fw = flexjac.forward(wrist, port, L, port_force_over_ei=c)
    vals = {"wrist_pose": np.c_[wrist, fw.wrist_angle], "tip_pose": fw.tip_pose,
            "target_position": fw.tip_pose[:, :2] + rng.normal(0, 1e-3, (m, 2)),
            "port_hint": port, "wrist_position": wrist, "port_position": port,
            "port_force_over_ei": c,
            "robot_jacobian": np.eye(2)[None] + rng.normal(0, 0.1, (m, 2, 2)),
            "j_true": np.eye(2)[None] + rng.normal(0, 0.1, (m, 2, 2)),
            "j_est": np.eye(2)[None] + rng.normal(0, 0.1, (m, 2, 2))}
    if n is None:
        return {k: v[0] for k, v in vals.items()}
    return {k: v[:n] for k, v in vals.items()}


def disturb(x: np.ndarray, rng) -> tuple[object, str, bool]:
    """(input, what was done, whether its float64 values are still the valid ones: for the
    reader; the check itself needs no oracle, only the float64 equivalent's result)."""
    kinds = ["float32", "int", "bigendian", "fortran", "strided", "readonly", "list", "tuple",
             "nan", "inf", "huge", "zero_d", "extra_dim", "wrong_width", "string", "complex",
             "none", "object"]
    kind = kinds[rng.integers(len(kinds))]
    x = np.asarray(x, dtype=float)
    if kind == "float32":
        return x.astype(np.float32), kind, True
    if kind == "int":
        return np.round(x * 1000).astype(np.int64), kind, True
    if kind == "bigendian":
        return x.astype(">f8"), kind, True
    if kind == "fortran":
        return np.asfortranarray(x), kind, True
    if kind == "strided":
        wide = np.zeros(x.shape[:-1] + (2 * x.shape[-1],)) if x.ndim else np.zeros(2)
        if x.ndim:
            wide[..., ::2] = x
            return wide[..., ::2], kind, True
        return x, kind, True
    if kind == "readonly":
        y = x.copy()
        y.flags.writeable = False
        return y, kind, True
    if kind == "list":
        return x.tolist(), kind, True
    if kind == "tuple":
        return tuple(map(tuple, x)) if x.ndim == 2 else tuple(x.ravel()), kind, x.ndim <= 2
    if kind in ("nan", "inf", "huge") and x.size:
        y = x.copy()
        y.flat[rng.integers(y.size)] = {"nan": np.nan, "inf": -np.inf, "huge": 1e300}[kind]
        return y, kind, kind == "huge"
    if kind == "zero_d":
        return np.array(1.0), kind, False
    if kind == "extra_dim":
        return x[..., None], kind, False
    if kind == "wrong_width":
        return np.concatenate([x, x[..., :1]], axis=-1) if x.ndim else x, kind, x.ndim == 0
    if kind == "string":
        return "1, 2, 3", kind, False
    if kind == "complex":
        return x + 1j, kind, False
    if kind == "none":
        return None, kind, False
    return np.array([object()] * max(x.size, 1)), kind, False


def call(name: str, args: dict):
    if name == "flexion_jacobian":
        return flexjac.flexion_jacobian(args["wrist_pose"], args["tip_pose"], L,
                                        port_hint=args.get("port_hint"))
    if name == "flexion_jacobian_info":
        J, info = flexjac.flexion_jacobian(args["wrist_pose"], args["tip_pose"], L,
                                           port_hint=args.get("port_hint"), return_info=True)
        return np.c_[np.reshape(J, (-1, 4)), np.reshape(info.path_code, (-1, 1))]
    if name == "estimate":
        e = flexjac.estimate(args["wrist_pose"], args["tip_pose"], L)
        return np.c_[np.reshape(e.port_arc_length, (-1, 1)), np.reshape(e.port_position, (-1, 2))]
    if name == "controller_step":
        jr = args.get("robot_jacobian")
        return flexjac.controller_step(args["wrist_pose"], args["tip_pose"], args["target_position"], L,
                                       port_hint=args.get("port_hint"), robot_jacobian=jr)
    if name == "forward":
        return flexjac.forward(args["wrist_position"], args["port_position"], L,
                               port_force_over_ei=args["port_force_over_ei"]).tip_pose
    if name == "lever_jacobian":
        return flexjac.lever_jacobian(args["wrist_position"], args["port_position"], L)
    return flexjac.motion_error(args["j_true"], args["j_est"])


def canonical(args: dict) -> dict:
    return {k: (None if v is None else np.asarray(v, dtype=np.float64, order="C"))
            for k, v in args.items()}


def main() -> int:
    name, n_cases, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    rng = np.random.default_rng(seed)
    positional, optional = ARGS[name]
    stats = {"function": name, "cases": 0, "computed": 0, "refused": 0, "failures": []}
    for _ in range(n_cases):
        n = [None, 0, 1, 2, 63, 64, 65, 300][rng.integers(8)]
        vals = base(n, rng)
        names = list(positional) + [k for k in optional if rng.random() < 0.5]
        args = {k: vals[k] for k in names}
        if "robot_jacobian" in args and n is None:
            args["robot_jacobian"] = vals["robot_jacobian"]
        if "port_hint" in args and rng.random() < 0.5:  # one port for every row
            args["port_hint"] = np.asarray(args["port_hint"]).reshape(-1, 2)[0] if n else args["port_hint"]
        touched = []
        for k in rng.choice(names, size=min(len(names), 1 + rng.integers(2)), replace=False):
            args[k], what, _ = disturb(args[k], rng)
            touched.append(f"{k}:{what}")
        stats["cases"] += 1
        try:
            got = call(name, args)
        except (ValueError, flexjac.FlexionError) as exc:
            msg = str(exc)
            stats["refused"] += 1
            if not any(k in msg for k in list(args) + ["length", "configuration", "eq. (18)"]):
                stats["failures"].append(f"{touched}: message names no argument: {msg!r}")
            continue
        except Exception as exc:  # noqa: BLE001 - any other exception is a failure
            stats["failures"].append(f"{touched}: {type(exc).__name__}: {exc}")
            continue
        stats["computed"] += 1
        try:
            want = call(name, canonical(args))
        except Exception as exc:  # noqa: BLE001
            stats["failures"].append(f"{touched}: computed, but its float64 equivalent raised {exc!r}")
            continue
        got_a, want_a = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
        if got_a.shape != want_a.shape or not np.array_equal(got_a, want_a, equal_nan=True):
            stats["failures"].append(f"{touched}: result differs from the float64 reference")
        elif name not in ("flexion_jacobian_info",) and np.isnan(got_a).any():
            stats["failures"].append(f"{touched}: a silent NaN in the result")
    print("FUZZ " + json.dumps(stats))
    return 0


if __name__ == "__main__":
    sys.exit(main())
