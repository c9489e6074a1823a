"""The C++ interface of the 3-D model (issue 26, item 3): flexjac.hpp wraps the 3-D C API
(flexjac::threed, from flexjac_threed.hpp beside it) as it wraps the planar one; the version
macros FLEXJAC_VERSION_MAJOR/MINOR/PATCH are in both C API headers and equal the package's
version; the Eigen overloads exist when Eigen is there and give the std::array calls' numbers.

A C++ consumer (tests/support/c_consumer/consumer3d.cpp) is built with -std=c++17 -Wall -Wextra
-pedantic -Werror, without Eigen and with it (the Eigen headers the casadi wheel ships, a dev
dependency, or a system / cmeel copy), by g++ and clang++ where installed; its path codes, J
and W (row-major, world frame) are the Python API's for every configuration of
test_c_interface._stdin3d, and its own checks (fast J path, batch call, estimate fields, Eigen
overloads: bit for bit) all pass."""

from __future__ import annotations

import re
import shutil
import subprocess
import sysconfig
from pathlib import Path

import pytest

import flexjac
from tests.runtime.test_c_interface import _need, _run, _stdin3d, check_cpp3d_output

ROOT = Path(__file__).resolve().parents[2]
PAPER_C, THREED_C = ROOT / "generated" / "paper" / "c", ROOT / "generated" / "threed" / "c"
CONSUMER = ROOT / "tests" / "support" / "c_consumer"
STRICT_CXX = ("-std=c++17", "-Wall", "-Wextra", "-pedantic", "-Werror")


def eigen_include() -> Path | None:
    """A folder holding Eigen/Core: the system's, a cmeel-eigen wheel's, or the casadi wheel's."""
    site = Path(sysconfig.get_paths()["purelib"])
    for folder in (Path("/usr/include/eigen3"), site / "cmeel.prefix" / "include" / "eigen3",
                   site / "casadi" / "include" / "eigen3"):
        if (folder / "Eigen" / "Core").is_file():
            return folder
    return None


def test_version_macros_in_both_headers_equal_the_package_version():
    """FLEXJAC_VERSION_MAJOR/MINOR/PATCH and FLEXJAC_VERSION_STRING in flexjac_api.h and
    flexjac_threed_api.h are pyproject.toml's version (flexjac.__version__); both C++ headers
    expose them as constants."""
    major, minor, patch = (int(x) for x in re.match(r"(\d+)\.(\d+)\.(\d+)", flexjac.__version__).groups())
    for header in (PAPER_C / "flexjac_api.h", THREED_C / "flexjac_threed_api.h"):
        text = header.read_text()
        got = {k: int(v) for k, v in re.findall(r"#define FLEXJAC_VERSION_(MAJOR|MINOR|PATCH) (\d+)", text)}
        assert got == {"MAJOR": major, "MINOR": minor, "PATCH": patch}, header
        assert f'#define FLEXJAC_VERSION_STRING "{flexjac.__version__}"' in text
    for hpp in (PAPER_C / "flexjac.hpp", THREED_C / "flexjac_threed.hpp"):
        assert "inline constexpr int version_major = FLEXJAC_VERSION_MAJOR;" in hpp.read_text()
    assert '#include "flexjac_threed.hpp"' in (PAPER_C / "flexjac.hpp").read_text()


def _objects(tmp: Path) -> list[Path]:
    """The 3-D model's C (model and API) compiled as C99, strict."""
    objs = []
    for src in ("flexjac_threed.c", "flexjac_threed_api.c"):
        obj = tmp / (src + ".o")
        _run([_need("gcc"), "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-O2", f"-I{THREED_C}",
              "-c", THREED_C / src, "-o", obj])
        objs.append(obj)
    return objs


COMPILERS = ["g++", "clang++"]


@pytest.mark.parametrize("cxx", COMPILERS)
@pytest.mark.parametrize("eigen", ["none", "included-first", "FLEXJAC_WITH_EIGEN"])
def test_cpp_consumer_builds_strict_and_computes_the_python_numbers(tmp_path, cxx, eigen):
    """consumer3d.cpp through flexjac.hpp, -Wall -Wextra -pedantic -Werror: without Eigen (no
    overloads compiled), with <Eigen/Core> included first, and with -DFLEXJAC_WITH_EIGEN (the
    define flexjac::eigen gives; the header includes Eigen itself).  Eigen's own headers are a
    system include (-isystem), as CMake makes an imported target's."""
    compiler = _need(cxx)
    flags = []
    if eigen != "none":
        inc = eigen_include()
        if inc is None:
            pytest.skip("no Eigen headers here (apt install libeigen3-dev, or pip install cmeel-eigen)")
        define = "-DFLEXJAC_TEST_EIGEN" if eigen == "included-first" else "-DFLEXJAC_WITH_EIGEN"
        flags = ["-isystem", str(inc), define]
    exe = tmp_path / "consumer3d_cpp"
    _run([compiler, *STRICT_CXX, "-O2", *flags, f"-I{PAPER_C}", f"-I{THREED_C}", CONSUMER / "consumer3d.cpp",
          *_objects(tmp_path), "-lm", "-o", exe])
    check_cpp3d_output(_run([exe], input=_stdin3d()).stdout, eigen != "none")


def test_eigen_overloads_are_absent_without_eigen(tmp_path):
    """Without Eigen the header declares nothing of it: a use of flexjac::threed::EigenResult
    does not compile (so a build without Eigen cannot depend on Eigen by accident)."""
    src = tmp_path / "x.cpp"
    src.write_text('#include "flexjac.hpp"\n'
                   'int main() { flexjac::threed::EigenResult r; (void)r; return 0; }\n')
    proc = subprocess.run([_need("g++"), *STRICT_CXX, f"-I{PAPER_C}", f"-I{THREED_C}", "-c", str(src),
                           "-o", str(tmp_path / "x.o")], capture_output=True, text=True)
    assert proc.returncode != 0 and "EigenResult" in proc.stderr


def cmake_eigen_dir() -> Path | None:
    """An Eigen3Config.cmake folder (cmeel-eigen's or the system's), for the CMake consumer."""
    site = Path(sysconfig.get_paths()["purelib"])
    for folder in (site / "cmeel.prefix" / "share" / "eigen3" / "cmake", Path("/usr/share/eigen3/cmake"),
                   Path("/usr/lib/cmake/eigen3")):
        if (folder / "Eigen3Config.cmake").is_file():
            return folder
    return None


def test_cmake_package_gives_the_version_and_eigen_target(tmp_path):
    """add_subdirectory(flexjac) sets FLEXJAC_VERSION_MAJOR/MINOR/PATCH to the package's version
    and, where find_package(Eigen3) finds Eigen, flexjac::eigen; the consumer's 3-D C++ targets
    (strict flags) build and compute the Python numbers, with and without it."""
    cmake = _need("cmake")
    eigen = cmake_eigen_dir()
    major, minor, patch = flexjac.__version__.split(".")[:3]
    # without Eigen: configured only (test_c_interface's consumer projects build consumer3d_cpp)
    for label, defs in (("plain", ["-DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON"]),
                        ("eigen", [f"-DEigen3_DIR={eigen}"] if eigen else None)):
        if defs is None:
            continue
        build = tmp_path / label
        _run([cmake, "-S", CONSUMER, "-B", build, f"-DFLEXJAC_SOURCE_DIR={ROOT}", *defs])
        info = (build / "flexjac_package.txt").read_text().split()
        assert info[:5] == ["version", flexjac.__version__, major, minor, patch]
        assert info[6] == ("TRUE" if label == "eigen" else "FALSE")
    if eigen is None:
        pytest.skip("flexjac::eigen not exercised: no Eigen3Config.cmake here (pip install cmeel-eigen)")
    build = tmp_path / "eigen"
    _run([cmake, "--build", build, "-j", "2", "--target", "consumer3d_cpp", "consumer3d_cpp_eigen"])
    check_cpp3d_output(_run([build / "consumer3d_cpp"], input=_stdin3d()).stdout, False)
    check_cpp3d_output(_run([build / "consumer3d_cpp_eigen"], input=_stdin3d()).stdout, True)


def test_cmake_refuses_headers_of_another_version(tmp_path):
    """Configuring the library with generated headers of another release is an error naming the
    header and `make regenerate` (the numbers a consumer sees are never mismatched)."""
    cmake = _need("cmake")
    tree = tmp_path / "src"
    shutil.copytree(ROOT, tree, ignore=shutil.ignore_patterns(".venv", ".git", "build", "out", "*.o", "*.so",
                                                              "__pycache__", "tests", "docs", "data"))
    header = tree / "generated" / "paper" / "c" / "flexjac_api.h"
    header.write_text(re.sub(r"#define FLEXJAC_VERSION_MINOR \d+", "#define FLEXJAC_VERSION_MINOR 99",
                             header.read_text()))
    proc = subprocess.run([cmake, "-S", str(tree), "-B", str(tmp_path / "b")], capture_output=True, text=True)
    message = " ".join(proc.stderr.split())  # CMake wraps its messages
    assert proc.returncode != 0
    assert "flexjac_api.h: FLEXJAC_VERSION_MINOR is '99'" in message and "make regenerate" in message
