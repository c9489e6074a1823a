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

What each extension is built from (its binding, its model's generated C, its macros, flags,
libraries and SIMD copies) is src/flexjac/csrc/extensions.json, which the C library's CMake,
flexjac's build on first use and tools/mutation.py read too (csrc/extensions.py reads it
here); this file turns each entry into an Extension.

Why setuptools and not meson-python / scikit-build-core: three SIMD loops, each compiled once
per CPU level, are one helper (``_compile_variants``) called from ``build_ext``; the project
already builds with setuptools, and neither alternative would remove a dependency.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from setuptools import Extension, find_packages, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
CSRC = Path("src") / "flexjac" / "csrc"


def _table_reader():
    """csrc/extensions.py, loaded by its path: the package is not importable before it is built."""
    spec = importlib.util.spec_from_file_location("flexjac_extensions", ROOT / CSRC / "extensions.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


TABLE = _table_reader()
SPEC = TABLE.table()
BINDING_FLAGS = SPEC["flags"]["binding"]
KERNEL_FLAGS = SPEC["flags"]["kernel"]


def _compile_variants(cmd: build_ext, ext: Extension, source: Path, simd: dict) -> None:
    """Compile the SIMD loop ``source`` once per CPU level (TABLE.variants()) into ``ext``.

    Each copy goes to build_temp/<module>_<variant> with the entry's ``symbols`` renamed
    ``<symbol>__<variant>`` (so the copies link side by side) and flags KERNEL_FLAGS + the
    entry's + the variant's; the binding learns the copies from FLEXJAC_VARIANTS ("X(baseline)
    X(avx2) ...").  A compile error propagates before ``ext`` is touched: the caller decides
    what falls back.
    """
    objects = []
    for variant, flags in TABLE.variants(SPEC):
        objects += cmd.compiler.compile(
            [str(source)], output_dir=str(Path(cmd.build_temp) / f"{ext.name}_{variant}"),
            macros=[(s, f"{s}__{variant}") for s in simd["symbols"]],
            include_dirs=[str(source.parent)],
            extra_postargs=[*KERNEL_FLAGS, *simd.get("flags", ()), *flags])
    ext.extra_objects = objects
    ext.define_macros.append(("FLEXJAC_VARIANTS", " ".join(f"X({v})" for v, _ in TABLE.variants(SPEC))))
    ext.libraries = [*simd.get("libraries", ()), *ext.libraries]  # before -lm -lpthread


class BuildExt(build_ext):
    """numpy's include folder at build time, and the per-CPU copies of the SIMD loops."""

    def finalize_options(self):
        super().finalize_options()
        import numpy

        for ext in self.extensions:
            ext.include_dirs.append(numpy.get_include())

    def build_extension(self, ext):
        simd = SIMD.get(ext.name)
        if simd is not None:
            source, entry = simd
            try:
                _compile_variants(self, ext, source, entry)
            except Exception as exc:  # noqa: BLE001  (a compiler error)
                if not entry.get("optional"):
                    # an optional extension: setuptools reports it and skips the module, and
                    # the runtime falls back to the scalar path
                    raise
                print(f"{ext.name}: SIMD loop not built ({exc}); scalar path only")
        super().build_extension(ext)


#: extension name -> (its SIMD loop's source, the table's simd entry)
SIMD: dict[str, tuple[Path, dict]] = {}


def extension(entry: dict) -> Extension:
    """The table's ``entry`` as an Extension: its binding over its model folder, with the
    binding's macros filled in from the model, every file it is built from as ``depends`` (a
    change rebuilds it: distutils compares their dates)."""
    model = SPEC["models"][entry["model"]]
    folder = Path(model["dir"])
    binding = CSRC / entry["binding"]
    values = {**TABLE.model_values(model, ROOT), "module": entry["module"],
              "pipeline": str(int(entry.get("pipeline", False))),
              "kernel_flags": " ".join(KERNEL_FLAGS) + " + per-CPU -m flags"}
    if "simd" in entry:
        SIMD[f"flexjac.{entry['module']}"] = (folder / model["batch"], entry["simd"])
    return Extension(
        f"flexjac.{entry['module']}", [str(binding)], include_dirs=[str(folder)],
        depends=sorted(str(p) for p in folder.glob("*"))
        + [str(binding)] + [str(CSRC / h.name) for h in TABLE.headers(ROOT / binding)],
        define_macros=TABLE.defines(entry["binding"], values, SPEC),
        extra_compile_args=list(BINDING_FLAGS), libraries=list(entry["libraries"]),
        optional=entry.get("optional", False))


extensions = [extension(entry) for entry in SPEC["extensions"]]

#: What the wheel ships of csrc/: the table, and the bindings flexjac compiles on first use (the
#: table's "runtime" entries) with the headers they include.  The other bindings and headers are
#: built here only, and an installed flexjac never reads them: left out of the wheel (the sdist
#: has them, as the extensions' sources and depends).
CSRC_DATA = ["extensions.json", *sorted({
    name for entry in SPEC["runtime"].values() if isinstance(entry, dict) and "binding" in entry
    for name in (entry["binding"], *(h.name for h in TABLE.headers(ROOT / CSRC / entry["binding"])))})]
CSRC_INSTALL_ONLY = sorted({p.name for p in (ROOT / CSRC).glob("*.[ch]")} - set(CSRC_DATA))

#: The artifact folders are data, but hold Python files (decide.py, casadi/*.py): listed as
#: packages of flexjac.artifacts so that setuptools ships them without a warning.
ARTIFACT_PACKAGES = ["flexjac.artifacts"] + [
    "flexjac.artifacts." + ".".join(p.relative_to("generated").parts)
    for p in sorted(Path("generated").glob("*")) + sorted(Path("generated").glob("*/*"))
    if p.is_dir() and p.name != "__pycache__"]

#: The derivation (derive/, SymPy) ships as flexjac._derive, not as a top-level ``derive`` in the
#: user's site-packages: what `flexjac regenerate MODEL.toml` and `flexjac diagnose --effects`
#: run, in a child process (`python -m flexjac._derive`), with the ``derive`` extra's SymPy and
#: CasADi.  The runtime never imports it.  Its C templates (codegen/templates/*.in) are data.
DERIVE_PACKAGES = ["flexjac._derive", *(f"flexjac._derive.{p}" for p in find_packages("derive"))]

setup(
    packages=[*find_packages("src"), "flexjac.csrc", *ARTIFACT_PACKAGES, *DERIVE_PACKAGES],
    package_dir={"": "src", "flexjac.artifacts": "generated", "flexjac._derive": "derive"},
    package_data={"flexjac": ["py.typed"], "flexjac.csrc": CSRC_DATA,
                  "flexjac._derive.codegen": ["templates/*.in"],
                  **{pkg: ["*"] for pkg in ARTIFACT_PACKAGES}},
    exclude_package_data={"flexjac.csrc": CSRC_INSTALL_ONLY},
    ext_modules=extensions,
    cmdclass={"build_ext": BuildExt},
)
