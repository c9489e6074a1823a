"""The package as a user gets it: build the wheel, install it into a fresh venv outside the
tree, and run it from another folder with no environment variable of ours set.

Checks (issue 8): the README example's numbers, the wrench inversion (generated/wrench,
built with the package as flexjac._wrench), `flexjac info`, `flexjac diagnose` on the
shipped dataset and `flexjac.load_model` of the model.toml it wrote, all equal to what the
checkout computes; sympy and derive/ never imported; the CasADi extra absent gives an error
that names it; the wheel holds py.typed, the command's parser modules and the LICENSE, and
`python -m flexjac --version` runs.  Issue 13: ``estimate_from_wrench`` and ``fuse`` (one
configuration and a batch) run again with no compiler (PATH holds only the venv's bin, CC is
/bin/false, so that any attempt to compile fails loudly), without CasADi and with an empty
build cache: they must load the wheel's flexjac._wrench, compile nothing, and give the
checkout's numbers.  Issue 24: then the ``derive`` extra is installed into the same venv
(``pip install 'flexjac[derive]'``) and, in another empty folder, ``flexjac diagnose
--effects FILE`` on a session with a tendon tip moment hidden must name that user effect
and recover its value, ``flexjac regenerate`` its model.toml must derive and build the
specialized model (the wheel's flexjac._derive, no checkout on any path), and
``load_model(..., trust=True)`` of it must follow the truth; the wheel holds the derivation
as flexjac._derive and no top-level ``derive``.  Prints the wheel's size and each part's
time.  Run by `make test` (`make test-wheel`).

    python tests/support/wheel_smoke.py [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: What the wheel must hold beyond the modules an import would miss at once: the typing
#: marker (PEP 561), the parsers of the command line and the licence text.
WHEEL_FILES = ("flexjac/py.typed", "flexjac/__main__.py", "flexjac/cli/reproduce.py",
               "flexjac/cli/diagnose.py", "flexjac-*.dist-info/licenses/LICENSE",
               "flexjac/artifacts/wrench/manifest.json", "flexjac/artifacts/wrench/c/flexjac_wrench.c",
               "flexjac/_wrench.*.so", "flexjac/_catalogue.*.so", "flexjac/_threed.*.so",
               "flexjac/artifacts/threed/manifest.json", "flexjac/cli/regenerate.py",
               "flexjac/_derive/__main__.py", "flexjac/_derive/effects/user_effects.py",
               "flexjac/_derive/codegen/templates/planar_api.c.in")

#: Runs inside the fresh venv, in an empty folder; prints one JSON line of results.
CHILD = r'''
import json, subprocess, sys
from pathlib import Path
import numpy as np
import flexjac

wrist, tip = np.array([-0.25, 0.0, -0.0131]), np.array([0.105, 0.0039, 0.0428])
out = {"file": flexjac.__file__}
out["J"] = flexjac.flexion_jacobian(wrist, tip, 0.355, port_hint=[0.0, 0.0]).tolist()
est = flexjac.estimate(wrist, tip, 0.355)
out["estimate"] = [float(est.port_arc_length), float(est.port_force_over_ei), *est.port_position.tolist()]
fw = flexjac.forward(wrist[:2], est.port_position, 0.355, port_force_over_ei=est.port_force_over_ei)
out["forward"] = fw.tip_pose.tolist()
out["step"] = flexjac.controller_step(wrist, tip, [0.11, 0.0], 0.355).tolist()
out["backend"] = flexjac.paper_model().backend.kind
wr = flexjac.estimate_from_wrench(wrist, [0.05, 1.2, 0.0], [0.0, 0.0], 0.355, 1.15)
out["wrench"] = [*wr.tip_pose.tolist(), float(wr.port_force), bool(wr.valid)]
data = Path(sys.argv[1])
info = subprocess.run([sys.executable, "-m", "flexjac.cli.command", "info"], capture_output=True, text=True)
out["info_rc"], out["info"] = info.returncode, info.stdout.splitlines()[:1]
version = subprocess.run([sys.executable, "-m", "flexjac", "--version"], capture_output=True,
                         text=True)
out["version"] = version.stdout.strip()
diag = subprocess.run([sys.executable, "-m", "flexjac.cli.command", "diagnose", str(data / "session.csv"),
                       "--out", "diag", "--json", "diag/report.json"], capture_output=True, text=True)
out["diagnose_rc"], out["diagnose_err"] = diag.returncode, diag.stderr[-2000:]
model = flexjac.load_model("diag/model.toml")
pred = model.predict(wrist, est.port_position, [0.05, -0.2])
out["effects"] = model.effects
out["predict"] = pred.tip_pose.tolist()
out["sympy_or_derive"] = sorted(m for m in sys.modules if m.split(".")[0] in ("sympy", "derive")
                                or m.startswith("flexjac._derive"))
try:
    flexjac.Model(backend="casadi")
    out["casadi_missing"] = "no error"
except flexjac.MissingExtraError as exc:
    out["casadi_missing"] = str(exc)
print("RESULT " + json.dumps(out))
'''


#: Issue 13: the wrench API where the machine has no compiler and no CasADi (see main()).
WRENCH_CHILD = r'''
import importlib.util, json, os, shutil
from pathlib import Path
import numpy as np
import flexjac
from flexjac import wrench

wrist, force, port = [-0.25, 0.0, -0.0131], [0.05, 1.2, 0.0], [0.0, 0.0]
out = {"compilers": [c for c in ("cc", "gcc", "clang") if shutil.which(c)], "cc": os.environ.get("CC"),
       "casadi_installed": importlib.util.find_spec("casadi") is not None}
est = flexjac.estimate_from_wrench(wrist, force, port, 0.355, 1.15)
out["wrench"] = [*est.tip_pose.tolist(), *est.jacobian.ravel().tolist(), float(est.port_force),
                 bool(est.valid)]
rows = np.array([wrist, [-0.24, 0.01, 0.02], [-0.26, -0.01, -0.03]])
loads = np.array([force, [0.0, -0.8, 0.0], [0.1, 0.4, 0.0]])
batch = flexjac.estimate_from_wrench(rows, loads, port, 0.355, 1.15)
out["wrench_batch"] = [*batch.tip_pose.ravel().tolist(), *batch.jacobian.ravel().tolist()]
clamped = flexjac.estimate_from_wrench(wrist, [0.05, 1.2, 0.02], port, 0.355, 1.15, model="clamped")
out["wrench_clamped"] = clamped.tip_pose.tolist()
fz = flexjac.fuse(0.355, 1.15, wrist_pose=rows, wrist_wrench=loads, port_position=port)
out["fuse"] = [*fz.state.ravel().tolist(), *fz.jacobian.ravel().tolist(), *fz.determined.tolist()]
b = wrench.backend()
out["wrench_backend"] = [b.kind, b.detail]
# issue 12: the 3-D API from the wheel's prebuilt flexjac._threed (no compiler, no CasADi)
f3 = flexjac.forward_3d([[-0.2, 0.05, 0.1], [-0.15, 0.0, 0.02]], [0.0, 0.0, 0.0], [0.0, 0.6, 0.8],
                        [3.0, -1.0], 0.355)
J3, info3 = flexjac.flexion_jacobian_3d(f3.wrist_pose, f3.tip_pose, 0.355, return_info=True)
W3 = flexjac.orientation_jacobian(f3.wrist_pose, f3.tip_pose, 0.355)
e3 = flexjac.estimate_3d(f3.wrist_pose[0], f3.tip_pose[0], 0.355)
out["threed"] = [*f3.tip_pose.ravel().tolist(), *J3.ravel().tolist(), *W3.ravel().tolist(),
                 *info3.path_code.tolist(), *e3.port_position.tolist()]
from flexjac.threed import api as threed
out["threed_module"] = threed._c.__file__
from flexjac._runtime import artifact as _artifact
from flexjac._runtime import backend as _backend
c = _backend.load(_artifact.shipped(_artifact.CATALOGUE))  # what diagnose and load_model use
out["catalogue_backend"] = [c.kind, c.detail]
cache = Path(os.environ.get("FLEXJAC_CACHE_DIR", "/nonexistent"))
out["cache"] = sorted(p.name for p in cache.glob("*")) if cache.is_dir() else []
print("RESULT " + json.dumps(out))
'''

#: Issue 24: `diagnose --effects` and `flexjac regenerate` from the wheel with the derive
#: extra (see main()); argv: the session folder the checkout wrote (SESSION_MAKER).
DERIVE_CHILD = r'''
import inspect, json, subprocess, sys, time
from pathlib import Path
import numpy as np
import flexjac

src = Path(sys.argv[1])
flexjac_cmd = [sys.executable, "-m", "flexjac"]
out = {"file": flexjac.__file__}
derive_main = Path(flexjac.__file__).parent / "_derive" / "__main__.py"
out["derive_trust_flag"] = '"--trust"' in derive_main.read_text()
out["load_model_trust"] = "trust" in inspect.signature(flexjac.load_model).parameters
t0 = time.perf_counter()
diag = subprocess.run([*flexjac_cmd, "diagnose", str(src / "tendon.csv"), "--effects",
                       str(src / "tendon_tip_moment.py"), "--out", "diag", "--json",
                       "diag/report.json", "--no-plots", "--quiet"], capture_output=True, text=True)
out["diagnose_s"] = time.perf_counter() - t0
out["diagnose_rc"], out["diagnose_err"] = diag.returncode, diag.stderr[-2000:]
out["diagnose_tail"] = diag.stdout.strip().splitlines()[-1:] if diag.stdout.strip() else []
if diag.returncode in (0, 1):
    report = json.loads(Path("diag/report.json").read_text())
    out["named"] = report["named_effects"]
    out["fitted"] = report["fitted_values"].get("tendon_tip_moment")
    t0 = time.perf_counter()
    regen = subprocess.run([*flexjac_cmd, "regenerate", "diag/model.toml", "--json", "regen.json",
                            "--quiet", *(["--trust"] if out["derive_trust_flag"] else [])],
                           capture_output=True, text=True)
    out["regenerate_s"] = time.perf_counter() - t0
    out["regenerate_rc"], out["regenerate_err"] = regen.returncode, regen.stderr[-2000:]
    if regen.returncode == 0:
        out["regenerate"] = json.loads(Path("regen.json").read_text())
        model = flexjac.load_model("diag/model.toml",
                                   **({"trust": True} if out["load_model_trust"] else {}))
        out["specialized"], out["effects"] = model.specialized, list(model.effects)
        clean = json.loads((src / "clean.json").read_text())
        wrist, port, force = (np.array(clean[k]) for k in ("wrist", "port", "force"))
        pred = model.predict(wrist, port, force)
        out["theta_err"] = float(np.abs(pred.tip_pose[:, 2] - np.array(clean["theta_t"])).max())
        out["paper_theta_err"] = clean["paper_theta_err"]
        out["generated"] = sorted(p.name for p in Path("diag/generated").glob("*"))
print("RESULT " + json.dumps(out))
'''

#: Runs in the checkout (cwd: its root), argv: a folder.  Writes the session of
#: tests/diagnose/test_user_effects.py (a tip moment M L / EI = 0.01 hidden, 400 rows), the
#: example effects file, and 60 clean rows with the truth's tip angle and the paper model's
#: error on them (the regenerated model must do 10 times better, as that test asks).
SESSION_MAKER = r'''
import json, shutil, sys
from pathlib import Path
import numpy as np
import flexjac
from flexjac.dataset import write_dataset
from tests.diagnose import test_user_effects as t

folder = Path(sys.argv[1])
folder.mkdir(parents=True, exist_ok=True)
moment = 0.01 * t.EI / t.L
write_dataset(t.tip_moment_session(1, moment), folder / "tendon.csv", length_m=t.L, ei_n_m2=t.EI,
              noise={"position_m": t.SP, "angle_rad": t.SA})
shutil.copy(t.EXAMPLE, folder / t.EXAMPLE.name)
clean = t.tip_moment_session(2, moment, n=60, noise=False)
wrist = np.c_[clean["x_w"], clean["y_w"], clean["theta_w"]]
port, force = np.c_[clean["x_p"], clean["y_p"]], np.c_[clean["fx_t"], clean["fy_t"]]
plain = folder / "plain"
plain.mkdir()
(plain / "model.toml").write_text(f'name = "plain"\nlength_m = {t.L}\nei_n_m2 = {t.EI}\n')
paper = flexjac.load_model(plain / "model.toml").predict(wrist, port, force)
(folder / "clean.json").write_text(json.dumps({
    "wrist": wrist.tolist(), "port": port.tolist(), "force": force.tolist(),
    "theta_t": clean["theta_t"].tolist(), "moment": moment,
    "paper_theta_err": float(np.abs(paper.tip_pose[:, 2] - clean["theta_t"]).max())}))
'''


def derive_problems(got: dict, venv: Path, moment: float) -> list[str]:
    """What DERIVE_CHILD (the wheel with the derive extra) did wrong."""
    problems = []
    if got["diagnose_rc"] not in (0, 1):
        return [f"derive extra: diagnose --effects exited {got['diagnose_rc']}: {got['diagnose_err']}"]
    if got["named"][:1] != ["tendon_tip_moment"]:
        problems.append(f"derive extra: diagnose --effects named {got['named']}, not tendon_tip_moment first")
    elif abs(got["fitted"] - moment) > 0.1 * abs(moment):
        problems.append(f"derive extra: fitted M_t = {got['fitted']}, truth {moment}")
    if not any("flexjac regenerate" in line for line in got["diagnose_tail"]):
        problems.append(f"derive extra: diagnose's last line names no 'flexjac regenerate': "
                        f"{got['diagnose_tail']}")
    if got["regenerate_rc"] != 0:
        return [*problems, f"derive extra: flexjac regenerate exited {got['regenerate_rc']}: "
                f"{got['regenerate_err']}"]
    if not got["regenerate"]["derivation"].startswith(str(venv)):
        problems.append(f"derive extra: regenerate ran the derivation at "
                        f"{got['regenerate']['derivation']}, not the wheel's flexjac._derive")
    if not (got["specialized"] and "tendon_tip_moment" in got["effects"]):
        problems.append(f"derive extra: load_model after regenerate: specialized={got['specialized']}, "
                        f"effects {got['effects']}")
    if not got["theta_err"] < 0.1 * got["paper_theta_err"]:
        problems.append(f"derive extra: regenerated model's tip angle error {got['theta_err']:.3g} rad, "
                        f"not 10x below the paper model's {got['paper_theta_err']:.3g}")
    if "manifest.json" not in got["generated"]:
        problems.append(f"derive extra: regenerate wrote no diag/generated/manifest.json: {got['generated']}")
    return problems


#: What WRENCH_CHILD returns that must equal the checkout's.
WRENCH_KEYS = ("wrench", "wrench_batch", "wrench_clamped", "fuse", "threed")


def run(cmd, **kw):
    proc = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if proc.returncode != 0:
        sys.exit(f"wheel-smoke: {' '.join(map(str, cmd))} failed:\n"
                 f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def reference(child: str = CHILD) -> dict:
    """The same computations in this (the checkout's) environment."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FLEXJAC_")}
    with tempfile.TemporaryDirectory() as work:
        proc = run([sys.executable, "-c", child, str(ROOT / "data")], cwd=work, env=env)
    return json.loads(proc.stdout.split("RESULT ", 1)[1])


def no_compiler_env(env: dict, venv: Path, cache: Path) -> dict:
    """``env`` for a machine without a C compiler: PATH holds the venv's bin only, CC is
    /bin/false (a compile attempt fails instead of finding some cc), an empty build cache."""
    return {**env, "PATH": str(venv / "bin"), "CC": "/bin/false", "FLEXJAC_CACHE_DIR": str(cache)}


def wrench_problems(got: dict, want: dict, venv: Path) -> list[str]:
    """What WRENCH_CHILD in the venv (no compiler, no CasADi) did wrong."""
    problems = []
    if got["compilers"] or got["cc"] != "/bin/false":
        problems.append(f"no-compiler run: a compiler was reachable: {got['compilers']}, CC={got['cc']}")
    if got["casadi_installed"]:
        problems.append("no-compiler run: casadi is installed in the fresh venv")
    kind, detail = got["wrench_backend"]
    if kind != "compiled" or not (detail.startswith(str(venv)) and "flexjac/_wrench" in detail):
        problems.append(f"no-compiler run: the wrench backend is {kind} {detail}, not the wheel's "
                        "flexjac._wrench")
    kind, detail = got["catalogue_backend"]
    if kind != "compiled" or not (detail.startswith(str(venv)) and "flexjac/_catalogue" in detail):
        problems.append(f"no-compiler run: the catalogue backend is {kind} {detail}, not the "
                        "wheel's flexjac._catalogue")
    if not (got["threed_module"].startswith(str(venv)) and "flexjac/_threed" in got["threed_module"]):
        problems.append(f"no-compiler run: the 3-D model is {got['threed_module']}, not the wheel's "
                        "flexjac._threed")
    if got["cache"]:
        problems.append(f"no-compiler run: something was built: {got['cache']}")
    for key in WRENCH_KEYS:
        if got[key] != want[key]:
            problems.append(f"no-compiler {key}: wheel {got[key]} != checkout {want[key]}")
    return problems


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--keep", type=Path, help="build in this folder and keep it")
    args = p.parse_args()
    base = Path(tempfile.mkdtemp(prefix="flexjac-wheel-")) if args.keep is None else args.keep
    base.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    try:
        dist = base / "dist"
        run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
             "-w", str(dist), str(ROOT)])
        wheel = next(dist.glob("flexjac-*.whl"))
        venv = base / "venv"
        run([sys.executable, "-m", "venv", str(venv)])
        py = venv / "bin" / "python"
        run([str(py), "-m", "pip", "install", "--quiet", f"flexjac[diagnose] @ {wheel.as_uri()}"])
        work = base / "work"
        work.mkdir(exist_ok=True)
        data = base / "data"
        shutil.copytree(ROOT / "data", data, dirs_exist_ok=True)
        env = {k: v for k, v in os.environ.items()
               if not k.startswith(("FLEXJAC_", "PYTHON", "VIRTUAL_ENV"))}
        env["PATH"] = f"{venv / 'bin'}:{env.get('PATH', '')}"
        got = json.loads(run([str(py), "-c", CHILD, str(data)], cwd=work, env=env).stdout
                         .split("RESULT ", 1)[1])
        want = reference()
        cache = base / "no-compiler-cache"
        got_w = json.loads(run([str(py), "-c", WRENCH_CHILD], cwd=work,
                               env=no_compiler_env(env, venv, cache)).stdout.split("RESULT ", 1)[1])
        problems = wrench_problems(got_w, reference(WRENCH_CHILD), venv)
        if not got["file"].startswith(str(venv)):
            problems.append(f"flexjac imported from {got['file']}, not the fresh venv")
        for key in ("J", "estimate", "forward", "step", "effects", "predict", "backend", "wrench"):
            if got[key] != want[key]:
                problems.append(f"{key}: wheel {got[key]} != checkout {want[key]}")
        if got["info_rc"] != 0:
            problems.append(f"flexjac info exited {got['info_rc']}")
        if got["diagnose_rc"] != want["diagnose_rc"] or got["diagnose_rc"] not in (0, 1):
            problems.append(f"flexjac diagnose exited {got['diagnose_rc']}: {got['diagnose_err']}")
        if got["sympy_or_derive"]:
            problems.append(f"imported at run time: {got['sympy_or_derive']}")
        if "flexjac[casadi]" not in got["casadi_missing"]:
            problems.append(f"without CasADi: {got['casadi_missing']!r}")
        names = zipfile.ZipFile(wheel).namelist()
        for pattern in WHEEL_FILES:
            if not any(Path(name).match(pattern) for name in names):
                problems.append(f"the wheel holds no {pattern}")
        top = sorted({name.split("/")[0] for name in names} - {"flexjac", "flexjac_truth"}
                     - {name.split("/")[0] for name in names if ".dist-info/" in name})
        if top:
            problems.append(f"the wheel installs other top-level names: {top}")
        if got["version"] != want["version"]:
            problems.append(f"python -m flexjac --version: {got['version']!r}")
        t_base = time.perf_counter() - t0
        # issue 24: the derive extra, into the same venv (the checks above need no CasADi)
        t1 = time.perf_counter()
        run([str(py), "-m", "pip", "install", "--quiet", f"flexjac[derive] @ {wheel.as_uri()}"])
        t_pip = time.perf_counter() - t1
        session = base / "session"
        run([sys.executable, "-c", SESSION_MAKER, str(session)], cwd=ROOT,
            env={k: v for k, v in os.environ.items() if not k.startswith("FLEXJAC_")})
        moment = json.loads((session / "clean.json").read_text())["moment"]
        work2 = base / "work-derive"
        work2.mkdir(exist_ok=True)
        # a build cache of its own: the user catalogue is derived by the wheel, not found in
        # a cache the checkout filled (its key is the same derivation's)
        env_d = {**env, "FLEXJAC_CACHE_DIR": str(base / "derive-cache")}
        got_d = json.loads(run([str(py), "-c", DERIVE_CHILD, str(session)], cwd=work2, env=env_d)
                           .stdout.split("RESULT ", 1)[1])
        problems += derive_problems(got_d, venv, moment)
        size = wheel.stat().st_size
        print(f"wheel-smoke: {wheel.name} ({size / 1e6:.2f} MB) installed in a fresh venv: "
              f"{got['backend']} backend, diagnose named {sorted(got['effects'])}, wrench "
              f"without a compiler or CasADi: {got_w['wrench_backend'][0]} "
              f"{Path(got_w['wrench_backend'][1]).name}; derive extra: diagnose --effects named "
              f"{got_d.get('named')}, regenerate -> {got_d.get('regenerate', {}).get('backend')} "
              f"specialized model (--trust {'passed' if got_d['derive_trust_flag'] else 'not known'}"
              f", load_model trust= {'passed' if got_d['load_model_trust'] else 'not known'}); "
              f"{len(problems)} problems, {time.perf_counter() - t0:.0f} s (base {t_base:.0f} s, "
              f"derive extra: pip {t_pip:.0f} s, diagnose --effects {got_d['diagnose_s']:.0f} s, "
              f"regenerate {got_d.get('regenerate_s', 0):.0f} s)")
        for line in problems:
            print(f"wheel-smoke: FAIL {line}")
        return 1 if problems else 0
    finally:
        if args.keep is None:
            shutil.rmtree(base, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
