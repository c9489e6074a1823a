"""Build the compiled core with the package, so that an installed wheel needs no compiler.

Six extensions over the generated artifacts (shipped as package data of
``flexjac.artifacts``):

- ``flexjac._core``: the scalar binding (src/flexjac/csrc/flexjac_ext.c) over CasADi's C of
  every function of the model; plain -O3, no fast-math.
- ``flexjac._batch``: the SIMD loop (generated/paper/c/flexjac_batch.c) and its binding.  The
  loop is compiled once per CPU level, the way numpy dispatches its kernels: x86-64 baseline,
  AVX2 + FMA, and AVX-512 (each with -O3 -ffast-math -fopenmp and glibc's vector math,
  libmvec), its symbols suffixed per variant; the binding, compiled without -ffast-math,
  picks the best variant the CPU supports when it loads.  The binding is linked without
  -ffast-math so that gcc's crtfastmath.o (flush-denormals-to-zero for the whole process)
  is not linked in.  It is optional: where it does not build (no libmvec, another
  architecture) batches use the scalar path.
- ``flexjac._wrench_fast``: the pinned wrench inversion's loop
  (generated/wrench/c/flexjac_wrench_batch.c), per CPU level as ``_batch``, and its
  METH_FASTCALL binding (csrc/flexjac_wrench_ext.c): the thin path of
  ``estimate_from_wrench``; optional like ``_batch``.
- ``flexjac._threed``: the 3-D model (generated/threed/c): its own binding
  (src/flexjac/csrc/flexjac_threed_ext.c: the checked C API, a METH_FASTCALL single call) and
  its SIMD loop compiled per CPU level as ``_batch``'s (scalar path only where that fails).
- ``flexjac._wrench``: the same scalar binding over generated/wrench/c (the wrist wrench
  inversions and the fusion: ``flexjac.estimate_from_wrench``, ``flexjac.fuse``), without the
  pose pipeline (FLEXJAC_HAS_PIPELINE=0).  Its own module rather than a second table in
  ``_core``: the binding is one artifact per translation unit (one function table, one
  decide header, one source hash), which is also how the runtime compiles a regenerated
  artifact on first use, so the staleness check (the source hash recorded here against the
  manifest's) is the same code for both, and a regenerated wrench never invalidates the
  paper's core (nor the reverse).
- ``flexjac._catalogue``: the same binding over generated/catalogue/c (every effect's parameter
  an input): what ``flexjac diagnose`` and ``load_model(model.toml)`` evaluate without a compiler.

Why setuptools and not meson-python / scikit-build-core: three SIMD loops, each compiled once
per CPU level, are one helper (``_compile_variants``) called from ``build_ext``; the project
already builds with setuptools, and neither alternative would remove a dependency.
"""

from __future__ import annotations

import hashlib
import platform
import sys
from pathlib import Path

from setuptools import Extension, find_packages, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
PAPER_C = Path("generated") / "paper" / "c"
WRENCH_C = Path("generated") / "wrench" / "c"
CATALOGUE_C = Path("generated") / "catalogue" / "c"
CORE_FLAGS = ["-O3", "-fno-strict-aliasing", "-Wno-unused-parameter", "-Wno-unused-function",
              "-Wno-unused-variable"]
KERNEL_FLAGS = ["-O3", "-ffast-math", "-fopenmp", "-fPIC"]
#: (variant, extra flags): each one a copy of the loop for one CPU level (the x86-64 psABI
#: levels: v3 = AVX2 + FMA, v4 = AVX-512 F/BW/CD/DQ/VL).
X86_VARIANTS = (
    ("baseline", []),
    ("avx2", ["-march=x86-64-v3"]),
    ("avx512", ["-march=x86-64-v4", "-mprefer-vector-width=512"]),
)
KERNEL_SYMBOLS = ("flexjac_batch_flexion_jacobian", "flexjac_batch_flexion_jacobian_info",
                  "flexjac_batch_flexion_jacobian_one")
WRENCH_KERNEL_SYMBOLS = ("flexjac_wrench_pinned_one", "flexjac_wrench_pinned_batch")
THREED_C = Path("generated") / "threed" / "c"
THREED_KERNEL_SYMBOLS = ("flexjac_threed_batch", "flexjac_threed_batch_j")


def _variants() -> tuple:
    if platform.machine().lower() in ("x86_64", "amd64") and sys.platform.startswith("linux"):
        return X86_VARIANTS
    return (("baseline", []),)


def _sha256(rel: Path) -> str:
    return hashlib.sha256((ROOT / rel).read_bytes()).hexdigest()


def _compile_variants(cmd: build_ext, ext: Extension, source: Path, symbols: tuple, tag: str,
                      macro: str, extra_flags: tuple = ()) -> None:
    """Compile the SIMD loop ``source`` once per CPU level (_variants()) into ``ext``.

    Each copy goes to build_temp/``tag``_<variant> with ``symbols`` renamed ``<symbol>__<variant>``
    (so the copies link side by side) and flags KERNEL_FLAGS + ``extra_flags`` + the variant's;
    the binding learns the copies from ``macro`` ("X(baseline) X(avx2) ...").  A compile error
    propagates before ``ext`` is touched: the caller decides what falls back.
    """
    objects = []
    for variant, flags in _variants():
        objects += cmd.compiler.compile(
            [str(source)], output_dir=str(Path(cmd.build_temp) / f"{tag}_{variant}"),
            macros=[(s, f"{s}__{variant}") for s in symbols], include_dirs=[str(source.parent)],
            extra_postargs=[*KERNEL_FLAGS, *extra_flags, *flags])
    ext.extra_objects = objects
    ext.define_macros.append((macro, " ".join(f"X({v})" for v, _ in _variants())))


class BuildExt(build_ext):
    """numpy's include folder at build time, and the per-CPU copies of the SIMD loop."""

    def finalize_options(self):
        super().finalize_options()
        import numpy

        for ext in self.extensions:
            ext.include_dirs.append(numpy.get_include())

    def build_extension(self, ext):
        # _batch and _wrench_fast are optional extensions: a compile error in their loop skips
        # the module (setuptools reports it), and the runtime falls back to the scalar path
        if ext.name == "flexjac._batch":
            _compile_variants(self, ext, PAPER_C / "flexjac_batch.c", KERNEL_SYMBOLS, "kernel",
                              "FLEXJAC_BATCH_VARIANTS")
        elif ext.name == "flexjac._wrench_fast":
            _compile_variants(self, ext, WRENCH_C / "flexjac_wrench_batch.c", WRENCH_KERNEL_SYMBOLS,
                              "wrench", "FLEXJAC_WRENCH_VARIANTS")
        elif ext.name == "flexjac._threed":
            self._threed_kernels(ext)
        super().build_extension(ext)

    def _threed_kernels(self, ext):
        """The 3-D SIMD loop, once per CPU level (as flexjac._batch's); without libmvec (or
        where it does not compile) the binding runs every row on the checked scalar path."""
        try:
            _compile_variants(self, ext, THREED_C / "flexjac_threed_batch.c", THREED_KERNEL_SYMBOLS,
                              "threed_kernel", "FLEXJAC_THREED_VARIANTS", ("-Wno-unused-variable",))
        except Exception as exc:  # noqa: BLE001  (a compiler error: the scalar path serves)
            print(f"flexjac._threed: SIMD loop not built ({exc}); scalar path only")
            return
        ext.libraries = ["mvec", *ext.libraries]  # the loop's vector math, before -lm -lpthread


#: Everything a library is built from: a change rebuilds it (distutils compares these dates).
DEPENDS = sorted(str(p) for p in PAPER_C.glob("*")) + [
    "src/flexjac/csrc/flexjac_ext.c", "src/flexjac/csrc/flexjac_batch_ext.c",
    "src/flexjac/csrc/flexjac_cpu.h", "src/flexjac/csrc/flexjac_public.h",
    "src/flexjac/csrc/flexjac_gil.h", "src/flexjac/csrc/flexjac_slots.h"]


def artifact_extension(module: str, folder: Path, stem: str) -> Extension:
    """The binding over one artifact's generated C without the pose pipeline (functions
    only), as flexjac.``module`` (flexjac._runtime.backend.PREBUILT names which artifact it serves)."""
    return Extension(
        f"flexjac.{module}", ["src/flexjac/csrc/flexjac_ext.c"], include_dirs=[str(folder)],
        depends=sorted(str(p) for p in folder.glob("*"))
        + ["src/flexjac/csrc/flexjac_ext.c", "src/flexjac/csrc/flexjac_gil.h",
           "src/flexjac/csrc/flexjac_slots.h"],
        define_macros=[("FLEXJAC_MODEL_C", f'"{stem}.c"'), ("FLEXJAC_MODEL_H", f'"{stem}.h"'),
                       ("FLEXJAC_PREFIX", f"{stem}_"), ("FLEXJAC_MODULE", module),
                       ("FLEXJAC_HAS_PIPELINE", "0"),
                       ("FLEXJAC_SOURCE_HASH", f'"{_sha256(folder / (stem + ".c"))}"')],
        extra_compile_args=CORE_FLAGS, libraries=["m"])


extensions = [
    Extension(
        "flexjac._core", ["src/flexjac/csrc/flexjac_ext.c"], include_dirs=[str(PAPER_C)],
        depends=DEPENDS,
        define_macros=[("FLEXJAC_MODEL_C", '"flexjac.c"'), ("FLEXJAC_MODEL_H", '"flexjac.h"'),
                       ("FLEXJAC_PREFIX", "flexjac_"), ("FLEXJAC_MODULE", "_core"),
                       ("FLEXJAC_SOURCE_HASH", f'"{_sha256(PAPER_C / "flexjac.c")}"'),
                       ("FLEXJAC_API_HASH", f'"{_sha256(PAPER_C / "flexjac_api.c")}"')],
        extra_compile_args=CORE_FLAGS, libraries=["m"]),
    Extension(
        "flexjac._batch", ["src/flexjac/csrc/flexjac_batch_ext.c"], include_dirs=[str(PAPER_C)],
        depends=DEPENDS + ["src/flexjac/csrc/flexjac_batch_workers.h", "src/flexjac/csrc/flexjac_workers.h"],
        define_macros=[("FLEXJAC_BATCH_MODULE", "_batch"),
                       ("FLEXJAC_BATCH_SOURCE_HASH", f'"{_sha256(PAPER_C / "flexjac_batch.c")}"'),
                       ("FLEXJAC_BATCH_FLAGS", '"' + " ".join(KERNEL_FLAGS) + ' + per-CPU -m flags"')],
        # pthread: the batch's workers (glibc >= 2.34 has it in libc; older ones need the library)
        extra_compile_args=CORE_FLAGS, libraries=["mvec", "m", "pthread"], optional=True),
    artifact_extension("_wrench", WRENCH_C, "flexjac_wrench"),
    # the thin path of estimate_from_wrench: generated/wrench's SIMD loop and its own binding
    Extension(
        "flexjac._wrench_fast", ["src/flexjac/csrc/flexjac_wrench_ext.c"],
        include_dirs=[str(WRENCH_C)], depends=sorted(str(p) for p in WRENCH_C.glob("*"))
        + ["src/flexjac/csrc/flexjac_wrench_ext.c", "src/flexjac/csrc/flexjac_cpu.h",
           "src/flexjac/csrc/flexjac_public.h", "src/flexjac/csrc/flexjac_gil.h",
           "src/flexjac/csrc/flexjac_slots.h"],
        define_macros=[("FLEXJAC_WRENCH_BATCH_SOURCE_HASH",
                        f'"{_sha256(WRENCH_C / "flexjac_wrench_batch.c")}"')],
        extra_compile_args=CORE_FLAGS, libraries=["mvec", "m"], optional=True),
    # the 3-D model (generated/threed): its own binding (the fast single call, the SIMD loop)
    Extension(
        "flexjac._threed", ["src/flexjac/csrc/flexjac_threed_ext.c"], include_dirs=[str(THREED_C)],
        depends=sorted(str(p) for p in THREED_C.glob("*")) + [
            "src/flexjac/csrc/flexjac_threed_ext.c", "src/flexjac/csrc/flexjac_cpu.h",
            "src/flexjac/csrc/flexjac_threed_chunks.h", "src/flexjac/csrc/flexjac_public.h",
            "src/flexjac/csrc/flexjac_threed_workers.h", "src/flexjac/csrc/flexjac_workers.h",
            "src/flexjac/csrc/flexjac_gil.h", "src/flexjac/csrc/flexjac_slots.h"],
        define_macros=[("FLEXJAC_THREED_SOURCE_HASH", f'"{_sha256(THREED_C / "flexjac_threed.c")}"'),
                       ("FLEXJAC_THREED_API_HASH", f'"{_sha256(THREED_C / "flexjac_threed_api.c")}"'),
                       ("FLEXJAC_THREED_BATCH_HASH",
                        f'"{_sha256(THREED_C / "flexjac_threed_batch.c")}"')],
        # pthread: the batch's workers (glibc >= 2.34 has it in libc; older ones need the library)
        extra_compile_args=CORE_FLAGS, libraries=["m", "pthread"]),
    # the catalogue (every effect's parameter an input): what `flexjac diagnose` and
    # load_model(model.toml) evaluate, so that neither needs a compiler where users install
    artifact_extension("_catalogue", CATALOGUE_C, "flexjac_catalogue"),
]

#: The artifact folders are data, but hold Python files (decide.py, casadi/*.py): listed as
#: packages of flexjac.artifacts so that setuptools ships them without a warning.
ARTIFACT_PACKAGES = ["flexjac.artifacts"] + [
    "flexjac.artifacts." + ".".join(p.relative_to("generated").parts)
    for p in sorted(Path("generated").glob("*")) + sorted(Path("generated").glob("*/*"))
    if p.is_dir() and p.name != "__pycache__"]

setup(
    packages=[*find_packages("src"), "flexjac.csrc", *ARTIFACT_PACKAGES],
    package_dir={"": "src", "flexjac.artifacts": "generated"},
    package_data={"flexjac": ["py.typed"], "flexjac.csrc": ["*.c", "*.h"],
                  **{pkg: ["*"] for pkg in ARTIFACT_PACKAGES}},
    ext_modules=extensions,
    cmdclass={"build_ext": BuildExt},
)
