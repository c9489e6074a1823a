"""Noise-free rows of the pinned shaft for the wrench tests (tests/wrench/, tests/runtime/)."""

from __future__ import annotations

import numpy as np

from derive.planar import beam
from derive.wrench import fast as WF


def pinned_rows(rel_a, load, axial, length=0.355, ei=1.15, phi=0.7, x_w=0.02, y_w=-0.01):
    """Noise-free (wrist, wrench, port) rows and the truth (a, c, tip pose) of the pinned shaft."""
    rows, a, c = WF.forward_rows(rel_a, load, axial, length, ei, phi, x_w, y_w)
    phi = np.broadcast_to(np.asarray(phi, float), a.shape)
    s_tip = beam.tip_slope(a, c, length)  # eq. (2), x_m = L
    tip = np.c_[x_w + length * np.cos(phi), y_w + length * np.sin(phi), phi + np.arctan(s_tip)]
    wrist, wrench, port = np.c_[rows[0], rows[1], rows[2]], np.c_[rows[3], rows[4], rows[5]], \
        np.c_[rows[6], rows[7]]
    return wrist, wrench, port, a, c, tip
