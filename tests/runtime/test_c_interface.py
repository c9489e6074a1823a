"""The C/C++ interface (issue 10, item 2): the generated C compiles warning-free in every
language and mode a C/C++ user builds it in; the API's header says what it computes; its
status codes and numbers are the Python API's; the CMake package and pkg-config file work
from a consumer project; the servo-loop example converges and reports its step times."""

from __future__ import annotations

import functools
import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import flexjac

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "generated" / "paper"
C = PAPER / "c"
THREED_C = ROOT / "generated" / "threed" / "c"
CONSUMER = ROOT / "tests" / "support" / "c_consumer"
STRICT_C = ("-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror")
STRICT_CXX = ("-std=c++17", "-Wall", "-Wextra", "-Werror", "-x", "c++")
#: (compiler, flags): the issue's matrix, plus the SIMD loop's own build flags.
MATRIX = {
    "gcc-c99": ("gcc", STRICT_C), "gcc-c99-openmp": ("gcc", (*STRICT_C, "-fopenmp")),
    "gcc-c99-O3-fast-math-openmp": ("gcc", (*STRICT_C, "-O3", "-ffast-math", "-fopenmp")),
    "clang-c99": ("clang", STRICT_C), "clang-c99-openmp": ("clang", (*STRICT_C, "-fopenmp")),
    "g++-c++17": ("g++", STRICT_CXX), "g++-c++17-openmp": ("g++", (*STRICT_CXX, "-fopenmp")),
    "clang++-c++17": ("clang++", STRICT_CXX),
}
GENERATED = [C / "flexjac.c", C / "flexjac_batch.c", C / "flexjac_api.c",
             ROOT / "generated" / "catalogue" / "c" / "flexjac_catalogue.c",
             *sorted((ROOT / "generated" / "threed" / "c").glob("*.c")),
             *sorted((ROOT / "generated" / "wrench" / "c").glob("*.c"))]
EXAMPLES = [ROOT / "examples" / "c" / "servo_loop.c", ROOT / "examples" / "c" / "flexion_demo.c",
            CONSUMER / "consumer.c"]


def _need(tool: str) -> str:
    path = shutil.which(tool)
    if path is None:  # clang comes from Debian's packages (apt-get install clang)
        pytest.skip(f"{tool} is not installed on this machine")
    return path


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=300, **kw)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))}\n{proc.stdout[-3000:]}{proc.stderr[-3000:]}"
    return proc


@pytest.mark.parametrize("config", list(MATRIX))
def test_all_generated_c_compiles_warning_free(config, tmp_path):
    """Every generated C file (and, in C, the examples) compiles with -Werror and the strict
    warning set: C99 -pedantic with and without OpenMP (gcc, clang), C++17 (g++, clang++);
    flexjac.hpp compiles as C++17 in the same mode."""
    cc, flags = MATRIX[config]
    _need(cc)
    sources = GENERATED + ([CONSUMER / "consumer.cpp", CONSUMER / "consumer3d.cpp"] if "++" in cc
                           else EXAMPLES)
    for src in sources:
        _run([cc, *flags, f"-I{C}", f"-I{THREED_C}", f"-I{src.parent}", "-c", src, "-o", tmp_path / "x.o"])


def _defines(text: str, prefix: str) -> dict[str, int]:
    return {m[0]: int(m[1]) for m in re.findall(rf"\b{prefix}(\w+) = (-?\d+)", text)}


def test_api_header_states_units_layout_and_the_python_codes():
    """flexjac_api.h says the units, pose order, J layout, the estimate entries and every
    status code; its codes (and flexjac.hpp's enum class Path) are the manifest's path table,
    which is the Python API's; every header has an include guard and extern "C"; the
    binding runs the generated API instead of a loop body of its own."""
    h = (C / "flexjac_api.h").read_text()
    for phrase in ("Units: SI", "{x, y, theta}", "J[2*i + j] = d tip_i / d wrist_j",
                   "1/m^2", "NULL", "FLEXJAC_ERR_"):
        assert phrase in h, phrase
    manifest = json.loads((PAPER / "manifest.json").read_text())
    fj = next(f for f in manifest["functions"] if f["name"] == "flexion_jacobian")
    for k, name in enumerate(fj["outputs"][4:]):  # the estimate, in the pipeline's order
        assert f"FLEXJAC_EST_{name.upper()} = {k}," in h and f"estimate[{k}] {name} (" in h, name
    paths = {p["const"]: p["code"] for p in manifest["paths"]}
    assert _defines((C / "flexjac_decide.h").read_text(), "FLEXJAC_PATH_") == paths
    assert set(paths.values()) == set(range(len(paths)))
    refusals = _defines(h, "FLEXJAC_ERR_")
    assert refusals == {r["const"]: r["code"] for r in manifest["c_api"]["refusals"]}
    assert all(code < 0 for code in refusals.values())  # never a path code
    hpp = (C / "flexjac.hpp").read_text()
    enum = hpp[hpp.index("enum class Path : int {"):hpp.index("enum class Refusal : int {")]
    camel = {"".join(w.capitalize() for w in k.lower().split("_")): v for k, v in paths.items()}
    assert {k: int(v) for k, v in re.findall(r"(\w+) = (\d+),", enum)} == camel
    assert f"FLEXJAC_DEFAULT_BENDING_TOL {flexjac.BENDING_TOL!r}" in h
    for name in ("flexjac.h", "flexjac_api.h", "flexjac_decide.h", "flexjac_batch.h"):
        text = (C / name).read_text()
        assert "#ifndef " in text and 'extern "C"' in text, name
    binding = (ROOT / "src" / "flexjac" / "csrc" / "flexjac_ext.c").read_text()
    assert '#include "flexjac_api.c"' in binding and "flexjac_bend_status" not in binding


# (wrist, tip, L, tol, hint): a bent shaft with and without hint, straight shafts, a port
# outside the shaft, a hint at the wrist, and refused inputs.
BENT = ([-0.25, 0.0, -0.0131], [0.105, 0.0039, 0.0428])
CASES = [
    (*BENT, 0.355, 1e-9, None), (*BENT, 0.355, 1e-9, [0.0, 0.0]),
    ([-0.25, 0, 0], [0.105, 0, 0], 0.355, 1e-9, [0.0, 0.0]),
    ([-0.25, 0, 0], [0.105, 0, 0], 0.355, 1e-9, None),
    ([-0.25, 0, 0], [0.105, 0, 0], 0.355, 1e-9, [-0.25, 0.0]),
    ([-0.25, 0, 0.01], [0.105, 0.0, 0.03], 0.355, 1e-9, None),
    (*BENT, 0.355, 0.5, [0.01, 0.001]),
    (*BENT, 0.0, 1e-9, None), (*BENT, 0.355, -1.0, None),
    ([-0.25, float("nan"), 0], BENT[1], 0.355, 1e-9, None),
    (BENT[0], BENT[0], 0.355, 1e-9, None),
]


def _stdin() -> str:
    def fmt(v):
        return repr(float(v))
    rows = []
    for w, t, L, tol, h in CASES:
        rows.append(" ".join(map(fmt, [*w, *t, L, tol])) + f" {int(h is not None)} "
                    + " ".join(map(fmt, h or [0.0, 0.0])))
    return "\n".join(rows) + "\n"


@functools.lru_cache(maxsize=1)
def _models():
    """The Python API as users get it (the compiled core, which runs this same C API), and the
    CasADi backend: decide.py and numpy's eq. (4), an implementation independent of it."""
    pytest.importorskip("casadi")
    return flexjac.paper_model(), flexjac.Model(backend="casadi")


def _check_against_python(stdout: str) -> None:
    for model in _models():
        _check_against(model, stdout)


def _check_against(model, stdout: str) -> None:
    """Each line's code, J, estimate and eq. (4) step equal the Python API's; refused input
    is a negative code where Python raises ValueError."""
    lines = stdout.strip().splitlines()
    assert len(lines) == len(CASES) + 1 or len(lines) == len(CASES) + 2, stdout
    codes = {r["const"]: r["code"] for r in
             json.loads((PAPER / "manifest.json").read_text())["c_api"]["refusals"]}
    for (w, t, L, tol, h), line in zip(CASES, lines):
        v = [float(x) for x in line.split()]
        code, J, est, step_code, step = int(v[0]), np.array(v[1:5]), v[5:12], int(v[12]), v[13:15]
        try:
            want, info = model.flexion_jacobian(np.array(w), np.array(t), L, port_hint=h,
                                                bending_tol=tol, return_info=True)
        except ValueError:
            assert code < 0 and step_code == code and np.isnan(J).all(), line
            continue
        assert code == int(info.path_code), line
        np.testing.assert_allclose(J, want.ravel(), rtol=1e-13, atol=1e-15)  # NaN where NaN
        e = info.estimate
        if code == 0:
            np.testing.assert_allclose(est, [e.port_arc_length, e.port_force_over_ei,
                                             e.port_deflection, *e.port_position, e.chord_angle,
                                             e.slope_difference], rtol=1e-13, atol=1e-15)
        if code <= 3:
            target = [t[0] + 1e-3, t[1] - 5e-4]  # both components: a sign in eq. (4) shows
            want_step = model.controller_step(np.array(w), np.array(t), target, L, port_hint=h,
                                              bending_tol=tol)
            assert step_code == code
            np.testing.assert_allclose(step, want_step, rtol=1e-12, atol=1e-18)
        else:
            assert step_code == code and all(math.isnan(s) for s in step)
    seen = {int(line.split()[0]) for line in lines[:len(CASES)]}
    assert {0, 1, 4, 5, 7, codes["BAD_LENGTH"], codes["BAD_BENDING_TOL"], codes["NONFINITE_INPUT"],
            codes["POSES_COINCIDE"]} <= seen, seen  # every kind of case was exercised
    assert lines[len(CASES)].split()[:2] == ["bad", str(codes["BAD_LENGTH"])]


def test_c_api_codes_and_numbers_equal_the_python_api(tmp_path):
    """flexjac_pipeline / flexjac_step built with plain cc (the README's command) return the
    Python API's path codes, Jacobians, estimates and eq. (4) steps, and refuse bad input
    with a negative status (NULL pointer included) instead of NaN with 0."""
    exe = tmp_path / "consumer"
    _run([_need("gcc"), *STRICT_C, "-O2", f"-I{C}", CONSUMER / "consumer.c", C / "flexjac.c",
          C / "flexjac_api.c", "-lm", "-o", exe])
    out = _run([exe], input=_stdin()).stdout
    _check_against_python(out)
    assert out.strip().splitlines()[-1].split()[:2] == ["null", "-1"]


@pytest.fixture(scope="module", params=["static", "shared"])
def installed(request, tmp_path_factory):
    """The top-level CMakeLists.txt configured, built and installed into a fresh prefix, as a
    static and as a shared library."""
    _need("cmake")
    tmp = tmp_path_factory.mktemp(f"cmake-{request.param}")
    prefix = tmp / "prefix"
    _run(["cmake", "-S", ROOT, "-B", tmp / "build", f"-DCMAKE_INSTALL_PREFIX={prefix}",
          f"-DBUILD_SHARED_LIBS={'ON' if request.param == 'shared' else 'OFF'}"])
    _run(["cmake", "--build", tmp / "build", "-j", "2"])
    _run(["cmake", "--install", tmp / "build"])
    lib = next(prefix.glob("lib*"))
    assert list(lib.glob("libflexjac.so" if request.param == "shared" else "libflexjac.a"))
    return prefix


def _env(prefix=None) -> dict:
    """The consumers' environment: the installed shared library found at run time."""
    env = dict(os.environ)
    if prefix is not None:
        env["LD_LIBRARY_PATH"] = str(next(prefix.glob("lib*")))
    return env


def _stdin3d() -> str:
    """Bent 3-D configurations in planes that are not world planes (forward_3d), one with a
    quaternion of the opposite sign, one straight, one tip behind the wrist, one non-unit
    quaternion: the path codes 0, 4, 8 and a refusal."""
    rng = np.random.default_rng(12)
    n = 6
    direction = rng.normal(size=(n, 3))
    wrist = -rng.uniform(0.1, 0.25, (n, 1)) * direction / np.linalg.norm(direction, axis=1, keepdims=True)
    load = rng.normal(size=(n, 3))
    f = flexjac.forward_3d(wrist, np.zeros(3), load, rng.uniform(-4, 4, n), 0.355)
    w, t = f.wrist_pose.copy(), f.tip_pose.copy()
    t[1, 3:] *= -1  # the same rotation
    rows = [(*w[i], *t[i], 0.355, 1e-9) for i in range(n)]
    straight = np.r_[0.0, 0, 0, 0.5, 0.5, 0.5, 0.5]  # sensor +z along world +x
    rows.append((*straight, 0.355, 0, 0, 0.5, 0.5, 0.5, 0.5, 0.355, 1e-9))
    rows.append((*straight, -0.355, 0, 0, 0.5, 0.5, 0.5, 0.5, 0.355, 1e-9))  # tip behind
    rows.append((*w[0][:6], 2 * w[0][6], *t[0], 0.355, 1e-9))  # not a unit quaternion
    return "\n".join(" ".join(f"{v:.17g}" for v in r) for r in rows) + "\n"


def _check3d_against_python(out: str) -> None:
    """The C library's 3-D codes, J and W (row-major, world) are flexion_jacobian_3d's and
    orientation_jacobian's for every line of _stdin3d (NaN where NaN)."""
    lines = out.strip().splitlines()
    rows = [np.array(r.split(), dtype=float) for r in _stdin3d().strip().splitlines()]
    assert len(lines) == len(rows) + 1
    for line, r in zip(lines, rows):
        v = [float(x) for x in line.split()]
        code, J, W = int(v[0]), np.array(v[1:10]), np.array(v[10:19])
        try:
            want, info = flexjac.flexion_jacobian_3d(r[:7], r[7:14], r[14], bending_tol=r[15],
                                                     return_info=True)
        except ValueError:
            assert code < 0, line
            continue
        assert code == int(info.path_code), line
        # the library is built with CMake's flags, the binding with setup.py's (-O3): the two
        # compilers' contractions differ; ~100 operations deep, they agree to rounding at the
        # matrix's scale
        np.testing.assert_allclose(J, want.ravel(), rtol=0, atol=1e-12 * np.abs(want).max())
        if code == 0:
            W_want = flexjac.orientation_jacobian(r[:7], r[7:14], r[14], bending_tol=r[15])
            np.testing.assert_allclose(W, W_want.ravel(), rtol=0, atol=1e-12 * np.abs(W_want).max())
    assert {int(line.split()[0]) for line in lines[:-1]} >= {0, 4, 8}
    assert lines[-1].split()[0] == "bad" and int(lines[-1].split()[1]) < 0


def check_cpp3d_output(out: str, eigen: bool) -> None:
    """consumer3d.cpp's lines (flexjac.hpp's flexjac::threed): the 3-D numbers as consumer3d.c
    prints them (checked by _check3d_against_python), its version line (flexjac.__version__ from
    the macros and the string), an eigen line where built with Eigen, and its own checks (the
    fast J path, the batch call, the estimate's fields, the Eigen overloads bit for bit) passed."""
    lines = out.strip().splitlines()
    assert lines[-1] == "checks 0 failed", out[-2000:]
    tail = [x for x in lines if x.split()[0] in ("version", "eigen", "checks")]
    assert tail[0].split()[1:] == [flexjac.__version__, flexjac.__version__]
    assert any(x.startswith("eigen ") for x in tail) == eigen
    _check3d_against_python("\n".join(x for x in lines if x not in tail) + "\n")


def _consumer_project(build, *defs, prefix=None):
    _run(["cmake", "-S", CONSUMER, "-B", build, *defs])
    _run(["cmake", "--build", build, "-j", "2"])
    for exe in ("consumer_c", "consumer_cpp"):
        _check_against_python(_run([build / exe], input=_stdin(), env=_env(prefix)).stdout)
    _check3d_against_python(_run([build / "consumer3d_c"], input=_stdin3d(), env=_env(prefix)).stdout)
    # the 3-D model through flexjac.hpp, built with -Wall -Wextra -pedantic -Werror (and with
    # Eigen where the package found it: consumer3d_cpp_eigen)
    check_cpp3d_output(_run([build / "consumer3d_cpp"], input=_stdin3d(), env=_env(prefix)).stdout, False)
    if (build / "consumer3d_cpp_eigen").exists():
        check_cpp3d_output(_run([build / "consumer3d_cpp_eigen"], input=_stdin3d(), env=_env(prefix)).stdout,
                           True)


def test_cmake_find_package_consumer(installed, tmp_path):
    """find_package(flexjac) against the installed prefix (static or shared library) gives
    flexjac::flexjac; a C and a C++ consumer built with it compute the Python API's numbers."""
    headers = {p.name for p in (installed / "include" / "flexjac").iterdir()}
    assert {"flexjac.h", "flexjac_api.h", "flexjac_decide.h", "flexjac.hpp"} <= headers
    _consumer_project(tmp_path / "b", f"-DCMAKE_PREFIX_PATH={installed}", prefix=installed)


def test_cmake_add_subdirectory_consumer(tmp_path):
    """add_subdirectory(flexjac) gives the same flexjac::flexjac target without installing."""
    _need("cmake")
    _consumer_project(tmp_path / "b", f"-DFLEXJAC_SOURCE_DIR={ROOT}")


def test_pkg_config_consumer(installed, tmp_path):
    """flexjac.pc: `cc consumer.c $(pkg-config --cflags --libs flexjac)` (and c++) link and
    compute the Python API's numbers."""
    pkg = _need("pkg-config")
    env = dict(os.environ, PKG_CONFIG_PATH=str(next(installed.glob("lib*/pkgconfig"))))
    flags = _run([pkg, "--cflags", "--libs", "flexjac"], env=env).stdout.split()
    for cc, src in (("gcc", "consumer.c"), ("g++", "consumer.cpp")):
        exe = tmp_path / src.replace(".", "_")
        std = ["-std=c99"] if cc == "gcc" else ["-std=c++17"]
        _run([_need(cc), *std, CONSUMER / src, *flags, "-o", exe])
        _check_against_python(_run([exe], input=_stdin(), env=_env(installed)).stdout)


def test_servo_loop_converges_and_reports_step_times():
    """examples/c/servo_loop.c (as `make bench` runs it, far fewer steps): the loop
    converges on its moving target, prints p50/p99/max step times, and its last eq. (4)
    step is flexjac.controller_step's."""
    from benchmarks import servo

    sv = servo.run(PAPER, 3000)
    assert sv["exit_code"] == 0 and sv["converged"], sv["report"]
    assert 0 <= sv["converged_at_step"] < 10 and sv["max_error_second_half_m"] < 1e-7
    assert 0 < sv["p50_ns"] <= sv["p99_ns"] <= sv["max_ns"] and sv["steps"] == 3000
    assert any("p50" in line and "p99" in line and "max" in line for line in sv["report"])
    last = sv["last"]
    want = flexjac.controller_step(last["wrist"], last["tip"], last["target"], sv["length_m"],
                                   port_hint=sv["port_m"])
    np.testing.assert_allclose(last["step"], want, rtol=1e-12, atol=1e-18)
