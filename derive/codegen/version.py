"""flexjac's release number as the generated headers print it (FLEXJAC_VERSION_MAJOR, ...).

One definition: pyproject.toml's ``version`` (which CMakeLists.txt reads too); in an installed
wheel, which has no pyproject.toml, the installed distribution's metadata (the same number).
tests/runtime/test_cpp_interface.py checks that the headers agree with ``flexjac.__version__``.
"""

from __future__ import annotations

import re

from .artifact import ROOT


def version() -> str:
    pyproject = ROOT / "pyproject.toml"
    if pyproject.is_file():
        m = re.search(r'^version = "([^"]+)"', pyproject.read_text(), re.M)
        if m is None:
            raise ValueError(f"{pyproject}: no version = \"...\" line")
        return m.group(1)
    from importlib.metadata import version as installed

    return installed("flexjac")


def parts(text: str | None = None) -> tuple[int, int, int]:
    """(major, minor, patch) of a release number such as 0.1.0 or 1.2.3rc1."""
    text = version() if text is None else text
    m = re.match(r"(\d+)\.(\d+)\.(\d+)", text)
    if m is None:
        raise ValueError(f"flexjac's version {text!r} is not MAJOR.MINOR.PATCH")
    return int(m.group(1)), int(m.group(2)), int(m.group(3))


def c_defines() -> str:
    """The version macros, guarded so that every API header may carry them."""
    major, minor, patch = parts()
    return "\n".join([
        "#ifndef FLEXJAC_VERSION_MAJOR /* flexjac's release (pyproject.toml), in every API header */",
        f"#define FLEXJAC_VERSION_MAJOR {major}",
        f"#define FLEXJAC_VERSION_MINOR {minor}",
        f"#define FLEXJAC_VERSION_PATCH {patch}",
        f'#define FLEXJAC_VERSION_STRING "{version()}"',
        "/* one number for comparisons: 10000 * major + 100 * minor + patch */",
        "#define FLEXJAC_VERSION (FLEXJAC_VERSION_MAJOR * 10000 + FLEXJAC_VERSION_MINOR * 100 + "
        "FLEXJAC_VERSION_PATCH)",
        "#endif"])
