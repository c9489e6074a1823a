"""Sensor noise carried to the residual: covariances, the scoring likelihood, ML noise, floor.

Both pose sensors are noisy (shared/spec/dataset.md: one position and one angle
standard deviation, sigma_p m and sigma_a rad, for the wrist and the tip).  A
model takes the recorded wrist position as input, so its error reaches the
prediction through the model's sensitivities S_i = d pred / d (x_w, y_w).  To
first order the residual of sample i, recorded - predicted, has the covariance

* pinned wrist (the model predicts theta_w too): the 4-vector (tip x, y, theta,
  wrist theta) has  Sigma_i = sigma_p^2 (S_i S_i^T + diag(1, 1, 0, 0)) + sigma_a^2 diag(0, 0, 1, 1);
* clamped wrist (the recorded theta_w is an input): the tip 3-vector has
  C_i = sigma_p^2 (S_i S_i^T + diag(1, 1, 0)) + sigma_a^2 (e_3 e_3^T + s_i s_i^T), s_i = d pred / d theta_w.

S_i carries the lever about the port: a wrist error moves a deep tip by about
r / (L - r) times as much, so the tip sensor alone understates the floor.

Scoring likelihood.  Models are compared on the same data, the recorded tip pose,
given the same inputs, the whole recorded wrist pose.  A clamped model uses
theta_w directly; a pinned one predicts it, and the recorded theta_w then tells
how far the recorded wrist position is off (their errors are correlated through
S), so its likelihood is the Gaussian conditional of the tip residual given the
wrist-angle residual r_w:  tip residual - k_i r_w ~ N(0, C_i) with
k_i = Sigma_tw / Sigma_ww and C_i = Sigma_tt - k_i Sigma_wt.  Without it a clamped
model can predict pinned data better than the true pinned model whenever the
angle sensor is good and the lever long (measured: it named wrist_clamp after
port_compliance in 2 of 10 pinned sessions).  The reported RMS and noise floor
are of the plain prediction (the tip block of the covariance).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

_TINY = 1e-12


@dataclass(frozen=True)
class Noise:
    """Sensor noise standard deviations: position_m (m), angle_rad (rad); estimated:
    from the residuals (True) or from the sidecar (False)."""

    position_m: float
    angle_rad: float
    estimated: bool

    def as_dict(self) -> dict:
        return {"position_m": self.position_m, "angle_rad": self.angle_rad, "estimated": self.estimated}


def _parts(S: np.ndarray, s_theta: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) with the joint covariance sigma_p^2 A + sigma_a^2 B: (N, 4, 4) for a pinned model
    (s_theta None), (N, 3, 3) for a clamped one."""
    n = len(S)
    if s_theta is None:
        A = np.einsum("nij,nkj->nik", S, S)
        A[:, [0, 1], [0, 1]] += 1.0
        B = np.zeros((n, 4, 4))
        B[:, [2, 3], [2, 3]] = 1.0
        return A, B
    S3, s3 = S[:, :3], s_theta[:, :3]
    A = np.einsum("nij,nkj->nik", S3, S3)
    A[:, [0, 1], [0, 1]] += 1.0
    B = np.einsum("ni,nk->nik", s3, s3)
    B[:, 2, 2] += 1.0
    return A, B


def joint_covariance(S: np.ndarray, s_theta: np.ndarray | None, noise: Noise) -> np.ndarray:
    """(N, 4, 4) covariance of the residual (tip pose, wrist angle).  For a clamped model
    (s_theta given) the wrist-angle residual is identically 0; its block is set to 1 and
    uncorrelated so that the matrix stays invertible."""
    A, B = _parts(S, s_theta)
    C = noise.position_m**2 * A + noise.angle_rad**2 * B
    if s_theta is None:
        return C
    out = np.zeros((len(S), 4, 4))
    out[:, :3, :3] = C
    out[:, 3, 3] = 1.0
    return out


def tip_covariance(S: np.ndarray, s_theta: np.ndarray | None, noise: Noise) -> np.ndarray:
    """(N, 3, 3) covariance of the plain tip residual, m^2 / m rad / rad^2 (the floor's)."""
    return joint_covariance(S, s_theta, noise)[:, :3, :3]


def whitening(C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(W, logdet): W_i = L_i^-1 with C_i = L_i L_i^T (W_i r_i is standard normal) and
    log det C_i, per row."""
    chol = np.linalg.cholesky(C)
    W = np.linalg.inv(chol)
    logdet = 2.0 * np.log(np.abs(np.diagonal(chol, axis1=1, axis2=2))).sum(axis=1)
    return W, logdet


@dataclass(frozen=True)
class Scoring:
    """The scoring likelihood of one model: effective residual r_tip - k r_w ~ N(0, C).

    k (N, 3): conditioning gain (0 for a clamped model); C (N, 3, 3); W, logdet: its whitening.
    """

    k: np.ndarray
    C: np.ndarray
    W: np.ndarray
    logdet: np.ndarray

    def effective(self, x: np.ndarray) -> np.ndarray:
        """(N, 4) residuals or (N, 4, p) Jacobians -> the effective (N, 3) / (N, 3, p)."""
        if x.ndim == 2:
            return x[:, :3] - self.k * x[:, 3:4]
        return x[:, :3] - self.k[:, :, None] * x[:, 3:4]

    def map_from(self) -> np.ndarray:
        """(N, 3, 4): [I, -k], the effective residual as a map of the 4-residual."""
        A = np.zeros((len(self.k), 3, 4))
        A[:, [0, 1, 2], [0, 1, 2]] = 1.0
        A[:, :, 3] = -self.k
        return A


def scoring(S: np.ndarray, s_theta: np.ndarray | None, noise: Noise) -> Scoring:
    """The :class:`Scoring` of a model with sensitivities S (N, 4, 2), s_theta (clamped) or None."""
    Sigma = joint_covariance(S, s_theta, noise)
    if s_theta is None:
        k = Sigma[:, :3, 3] / Sigma[:, 3:4, 3]
        C = Sigma[:, :3, :3] - np.einsum("ni,nj->nij", k, Sigma[:, 3, :3])
    else:
        k, C = np.zeros((len(S), 3)), Sigma[:, :3, :3]
    C = 0.5 * (C + np.transpose(C, (0, 2, 1)))
    return Scoring(k, C, *whitening(C))


def negative_log_likelihood(residual: np.ndarray, C: np.ndarray) -> float:
    """sum_i (r_i^T C_i^-1 r_i + log det C_i) / 2 (without the constant), nats."""
    W, logdet = whitening(C)
    z = np.einsum("nij,nj->ni", W, residual)
    return 0.5 * float(np.sum(z * z) + np.sum(logdet))


def estimate_noise(residual: np.ndarray, S: np.ndarray, s_theta: np.ndarray | None) -> Noise:
    """Maximum-likelihood (sigma_p, sigma_a) from a model's residuals (n, 4) and sensitivities
    (its training rows): the joint likelihood of tip pose and wrist angle when the wrist is
    pinned, of the tip pose when it is clamped."""
    A, B = _parts(S, s_theta)
    r = residual if s_theta is None else residual[:, :3]
    pos = np.mean(r[:, 0] ** 2 + r[:, 1] ** 2) / max(np.mean(A[:, 0, 0] + A[:, 1, 1]), _TINY)
    ang = np.mean(r[:, 2] ** 2) / max(np.mean(B[:, 2, 2]), _TINY)
    start = 0.5 * np.log([max(pos, 1e-18), max(ang, 1e-18)])
    eye = _TINY**2 * np.eye(A.shape[1])

    def nll(log_sigma):
        sp, sa = np.exp(log_sigma)
        return negative_log_likelihood(r, sp**2 * A + sa**2 * B + eye)

    best = minimize(nll, start, method="Nelder-Mead", options={"xatol": 1e-6, "fatol": 1e-9})
    sp, sa = np.exp(best.x)
    return Noise(float(sp), float(sa), True)


def noise_floor(C: np.ndarray) -> tuple[float, float]:
    """(position, angle) RMS that sensor noise alone leaves: sqrt(mean(C_00 + C_11)) m and
    sqrt(mean(C_22)) rad over the rows of the tip covariance C (N, 3, 3)."""
    return (math.sqrt(float(np.mean(C[:, 0, 0] + C[:, 1, 1]))), math.sqrt(float(np.mean(C[:, 2, 2]))))
