"""The wrist wrench and the fusion of sensors (the generated/wrench artifact): wrench (the
exact statics), fast (its closed form), simd (the pinned SIMD kernel), fusion (the fused
least squares over pose, wrench and port sensors)."""
