"""The emitters, with no physics: an artifact's files (C, C API, decisions, SIMD loop, CasADi
source, golden vectors, manifest) from the functions and tables a physics package describes.

- :mod:`derive.codegen.registry`  the artifacts `python -m derive` writes, one description each
- :mod:`derive.codegen.artifact`  write one artifact and its manifest; the staleness check
- :mod:`derive.codegen.to_casadi` SymPy -> CasADi SX
- :mod:`derive.codegen.emit_casadi` Python source that rebuilds CasADi functions on any CasADi
- :mod:`derive.codegen.golden`    reference values of a function (mpmath or its CasADi graph)
"""
