"""The effects the simulator can hide and its size limit: plain Python, so that the
command line can describe them without loading numpy (``flexjac --help`` stays fast)."""

from __future__ import annotations

# name -> (parameter key in the answers file, default value); None: no parameter
EFFECTS: dict[str, tuple[str, float] | None] = {
    "none": None,
    "distributed_load": ("q_n_per_m", 20.0),
    "wrist_clamp": None,
    "tip_angle_bias": ("beta_rad", 0.006),
    "stiffness_scale": ("kappa", 0.4),
    "port_compliance": ("k_n_per_m", 1200.0),
    "large_deflection": None,
    "tip_sensor_offset": ("d_m", 0.005),
    "stream_lag": ("tau_s", 0.05),
    "wrist_angle_scale": ("epsilon", 0.02),
    "wrench_scale": ("gain", 1.1),
}
# The largest session, 10^6 rows (a 212 MB file): a larger one would be slow to simulate and
# exceed what `flexjac diagnose` reads (it subsamples) or the loader promises.
MAX_SAMPLES = 1_000_000
