"""
Radial diffusion profiles for renderers: spectral R(lambda, r) -> linear sRGB R_c(r), albedo, fitted kernels.

Public objects
--------------
- :class:`RgbProfile` and :func:`rgb_profile`: the ring-tabulated linear-sRGB profile and its albedo.
- :func:`gaussian_ring_fraction`, :func:`burley_ring_fraction`, :func:`burley_profile`: exact ring integrals
  and the point profile of the two kernel families.
- :class:`GaussianFit` / :func:`fit_six_gaussians` (d'Eon & Luebke 2007) and :class:`BurleyFit` /
  :func:`fit_burley` (Christensen & Burley 2015); :func:`fit_profile` picks one by name from
  :data:`PROFILE_FIT_METHODS`.

Conventions
-----------
A Monte Carlo radial tally (MCML, [WJZ95] section 4) stores, per ring [r_i, r_i+1), the escaping weight
divided by the ring area pi (r_i+1^2 - r_i^2): a ring-averaged R(r) in mm^-2 per incident photon. The ring
*fraction* E_i = R_i * pi (r_i+1^2 - r_i^2) is the quantity that integrates exactly, so every integral and
every fit here works with ring fractions: sum_i E_i = integral of 2 pi r R(r) dr over [0, r_max] without any
quadrature error, and each kernel is compared with its own exact ring integral, not its value at a bin
centre. Fitting the ring fractions is a least-squares fit on 2 pi r R(r) dr, so the tail counts (a
choice; GPU Gems 3 section 14.4 instead weights the squared error by r).

Weight escaping beyond r_max (the engine's ``rd_r_overflow``) has no radial shape; it is never folded into
the last ring. It enters only the albedo (:attr:`RgbProfile.albedo_rgb` = tabulated integral + overflow) and
Burley's A; the shape fits use the tabulated rings only and model the truncation exactly (ring integrals).

Units: radii in mm, variances in mm^2, profiles in mm^-2, ring fractions and albedo dimensionless.

References
----------
[WJZ95] Wang, Jacques & Zheng (1995) Comput. Methods Programs Biomed. 47:131, section 4 (radial tallies).
[dL07] d'Eon & Luebke (2007) GPU Gems 3, ch. 14 "Advanced Techniques for Realistic Real-Time Skin
       Rendering", section 14.4: sum of Gaussians with shared variances (table in docs/science-notes.md §8).
[CB15] Christensen & Burley (2015) "Approximate Reflectance Profiles for Efficient Subsurface
       Scattering", Pixar Technical Memo 15-04: normalised diffusion profile and its CDF.
[LH74] Lawson & Hanson (1974) Solving Least Squares Problems, ch. 23 (NNLS; scipy.optimize.nnls).
[GP73] Golub & Pereyra (1973) SIAM J. Numer. Anal. 10:413, "The differentiation of pseudo-inverses and
       nonlinear least squares problems whose variables separate" (variable projection, its Jacobian).
[NW06] Nocedal & Wright (2006) Numerical Optimization, 2nd ed., Springer, section 10.1 (the least-squares
       Hessian J^T J + sum_j r_j grad^2 r_j).
[MNT04] Madsen, Nielsen & Tingleff (2004) Methods for Non-Linear Least Squares Problems, 2nd ed., IMM, DTU:
       section 3.2 (Levenberg-Marquardt, the damping update), section 3.4 (hybrid with Newton-type steps).
[Be82] Bertsekas (1982) SIAM J. Control Optim. 20:221, "Projected Newton methods for optimization problems
       with simple constraints" (the bounds).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cache
from typing import Callable, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg.lapack import dgeqrf
from scipy.optimize import minimize_scalar, nnls
from threadpoolctl import ThreadpoolController

from skinage.colour import srgb_weights
from skinage.errors import SkinageValueError

__all__ = [
    "CHANNELS",
    "DEON_2007_VARIANCE_MM2",
    "RgbProfile",
    "rgb_profile",
    "gaussian_ring_fraction",
    "burley_profile",
    "burley_ring_fraction",
    "GaussianFit",
    "BurleyFit",
    "fit_six_gaussians",
    "fit_burley",
    "PROFILE_FIT_METHODS",
    "fit_profile",
    "one_blas_thread",
]

CHANNELS = ("r", "g", "b")

# d'Eon & Luebke's six skin variances (mm^2), [dL07] table 14-1 via docs/science-notes.md §8: a sanity
# reference for fitted variances, and (log-spaced over the same span) the fit's starting point.
DEON_2007_VARIANCE_MM2 = (0.0064, 0.0484, 0.187, 0.567, 1.99, 7.41)
INITIAL_VARIANCE_MM2 = tuple(np.geomspace(0.006, 7.5, 6))  # docs/science-notes.md §8: log-spaced start

BURLEY_D_BOUNDS_MM = (1e-4, 1e2)  # search range for Burley's d; skin d is 0.01-1 mm


def read_only_array(a: ArrayLike) -> NDArray:
    """A float copy of ``a`` that cannot be written (the result types are immutable)."""
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def _ring_areas_mm2(edges_mm: NDArray) -> NDArray:
    return np.pi * np.diff(edges_mm**2)


@dataclass(frozen=True, eq=False)
class RgbProfile:
    """
    A ring-tabulated linear-sRGB diffusion profile.

    Attributes
    ----------
    radius_edges_mm
        Ring edges (n_r + 1,), mm, starting at 0.
    rgb_per_mm2
        Ring-averaged R_c(r) (n_r, 3), mm^-2 per incident photon, channels r, g, b (linear sRGB, D65).
        G and B may be slightly negative in the deep-red tail (outside the sRGB gamut); kept as computed.
    overflow_rgb
        Linear sRGB of the weight escaping beyond the last edge (3,), dimensionless.
    """

    radius_edges_mm: NDArray
    rgb_per_mm2: NDArray
    overflow_rgb: NDArray

    @property
    def radius_mm(self) -> NDArray:
        """Ring mid-radii (n_r,), mm (for plots and CSV; integrals use the edges)."""
        return 0.5 * (self.radius_edges_mm[1:] + self.radius_edges_mm[:-1])

    @property
    def ring_fraction_rgb(self) -> NDArray:
        """Per-ring fractions E_i = R_i * ring area (n_r, 3), dimensionless: integral of 2 pi r R dr per ring."""
        return self.rgb_per_mm2 * _ring_areas_mm2(self.radius_edges_mm)[:, None]

    @property
    def tabulated_albedo_rgb(self) -> NDArray:
        """Integral of 2 pi r R_c(r) dr over [0, r_max] (3,), exact for ring tallies."""
        return self.ring_fraction_rgb.sum(axis=0)

    @property
    def albedo_rgb(self) -> NDArray:
        """Total diffuse albedo per channel (3,): integral of 2 pi r R_c(r) dr to infinity = tabulated + overflow."""
        return self.tabulated_albedo_rgb + self.overflow_rgb


def rgb_profile(
    wavelength_nm: ArrayLike,
    profile_spectral_per_mm2: ArrayLike,
    overflow: ArrayLike,
    radius_edges_mm: ArrayLike,
) -> RgbProfile:
    """
    Linear-sRGB profile from a spectral ring-tabulated profile.

    R_c(r) = sum_lambda W_c(lambda) R(lambda, r), with W the spectrum -> linear sRGB weights of
    :func:`skinage.colour.srgb_weights` (docs/science-notes.md §8); the overflow is converted the same way.

    Parameters
    ----------
    wavelength_nm
        Wavelengths (n_lambda,), nm.
    profile_spectral_per_mm2
        Ring-averaged diffuse reflectance R(lambda, r), shape (n_lambda, n_r), mm^-2 per incident photon,
        specular excluded.
    overflow
        Diffuse reflectance escaping beyond the last ring edge (n_lambda,), dimensionless.
    radius_edges_mm
        Ring edges (n_r + 1,), mm, strictly increasing from 0.

    Returns
    -------
    RgbProfile

    Raises
    ------
    SkinageValueError
        If the shapes disagree or the edges are not strictly increasing from 0.

    References
    ----------
    [WJZ95] section 4; docs/science-notes.md §8.
    """
    spectral = np.asarray(profile_spectral_per_mm2, dtype=float)
    edges = np.asarray(radius_edges_mm, dtype=float)
    overflow = np.asarray(overflow, dtype=float)
    if edges.ndim != 1 or edges.size < 2 or edges[0] != 0.0 or np.any(np.diff(edges) <= 0):
        raise SkinageValueError("radius_edges_mm", f"array of shape {edges.shape}", "strictly increasing from 0")
    n_wl = np.atleast_1d(wavelength_nm).size
    if spectral.shape != (n_wl, edges.size - 1) or overflow.shape != (n_wl,):
        raise SkinageValueError(
            "profile_spectral_per_mm2",
            f"shapes {spectral.shape} and overflow {overflow.shape}",
            f"({n_wl}, {edges.size - 1}) and ({n_wl},): one spectrum per ring, one overflow per wavelength",
        )
    weights = srgb_weights(wavelength_nm)
    return RgbProfile(read_only_array(edges), read_only_array(spectral.T @ weights), read_only_array(overflow @ weights))


def gaussian_ring_fraction(radius_edges_mm: ArrayLike, variance_mm2: ArrayLike) -> NDArray:
    """
    Exact ring integrals of normalised 2-D Gaussians G(v, r) = exp(-r^2 / 2v) / (2 pi v) [dL07].

    integral_{r_a}^{r_b} 2 pi r G(v, r) dr = exp(-r_a^2 / 2v) - exp(-r_b^2 / 2v).

    Parameters
    ----------
    radius_edges_mm
        Ring edges (n_r + 1,), mm.
    variance_mm2
        Variances (n_g,), mm^2, positive.

    Returns
    -------
    numpy.ndarray
        Shape (n_r, n_g), dimensionless; each column sums to 1 - exp(-r_max^2 / 2v).

    References
    ----------
    [dL07] section 14.4.
    """
    edges = np.asarray(radius_edges_mm, dtype=float)[:, None]
    cdf = -np.exp(-(edges**2) / (2.0 * np.asarray(variance_mm2, dtype=float)[None, :]))
    return np.diff(cdf, axis=0)


def burley_profile(radius_mm: ArrayLike, albedo: float, d_mm: float) -> NDArray:
    """
    Christensen-Burley normalised diffusion R(r) = A [exp(-r/d) + exp(-r/3d)] / (8 pi d r) [CB15].

    Parameters
    ----------
    radius_mm
        Radii, mm, positive (R diverges as 1/r at 0, integrably).
    albedo
        A, the total diffuse reflectance: integral of 2 pi r R dr over [0, inf) = A.
    d_mm
        Shape parameter d, mm.

    Returns
    -------
    numpy.ndarray
        R(r) in mm^-2, shape of ``radius_mm``.

    References
    ----------
    [CB15] Eq. 2; docs/science-notes.md §8.
    """
    r = np.asarray(radius_mm, dtype=float)
    return albedo * (np.exp(-r / d_mm) + np.exp(-r / (3.0 * d_mm))) / (8.0 * np.pi * d_mm * r)


def burley_ring_fraction(radius_edges_mm: ArrayLike, albedo: float, d_mm: float) -> NDArray:
    """
    Exact ring integrals of the Burley profile, A [F(r_b) - F(r_a)] with the CDF
    F(r) = 1 - exp(-r/d)/4 - 3 exp(-r/3d)/4 [CB15].

    Parameters
    ----------
    radius_edges_mm
        Ring edges (n_r + 1,), mm.
    albedo
        A, dimensionless.
    d_mm
        d, mm.

    Returns
    -------
    numpy.ndarray
        Ring fractions (n_r,), dimensionless.

    References
    ----------
    [CB15]; docs/science-notes.md §8 (CDF).
    """
    edges = np.asarray(radius_edges_mm, dtype=float)
    cdf = 1.0 - 0.25 * np.exp(-edges / d_mm) - 0.75 * np.exp(-edges / (3.0 * d_mm))
    return albedo * np.diff(cdf)


def _relative_error(data: NDArray, model: NDArray) -> NDArray:
    """||data - model||_2 / ||data||_2 over the rings, per channel (columns)."""
    return np.linalg.norm(data - model, axis=0) / np.linalg.norm(data, axis=0)


@dataclass(frozen=True, eq=False)
class GaussianFit:
    """
    Sum of six Gaussians with variances shared by R, G, B [dL07].

    Attributes
    ----------
    variance_mm2
        The six shared variances (6,), mm^2, ascending.
    weights_rgb
        Non-negative weights (6, 3), dimensionless, columns r, g, b. Not normalised: each column sums to
        about the channel's albedo, so sum_i w_ic G(v_i, r) reproduces R_c(r) in mm^-2 directly.
        Divide by the column sum for [dL07]'s normalised form.
    fit_error
        Relative ring-fraction residual ||E_c - fit_c|| / ||E_c|| per channel (3,).
    """

    variance_mm2: NDArray
    weights_rgb: NDArray
    fit_error: NDArray

    def profile_per_mm2(self, radius_mm: ArrayLike) -> NDArray:
        """R_c(r) = sum_i w_ic exp(-r^2 / 2 v_i) / (2 pi v_i), shape (n_r, 3), mm^-2 [dL07]."""
        r = np.asarray(radius_mm, dtype=float)[:, None]
        v = self.variance_mm2[None, :]
        return (np.exp(-(r**2) / (2.0 * v)) / (2.0 * np.pi * v)) @ self.weights_rgb

    def ring_fraction_rgb(self, radius_edges_mm: ArrayLike) -> NDArray:
        """Exact ring integrals of the fitted profile (n_r, 3)."""
        return gaussian_ring_fraction(radius_edges_mm, self.variance_mm2) @ self.weights_rgb


@dataclass(frozen=True, eq=False)
class BurleyFit:
    """
    Christensen-Burley (A, d) per channel [CB15].

    Attributes
    ----------
    albedo_rgb
        A per channel (3,): the profile's total albedo (tabulated integral + overflow).
    d_mm
        d per channel (3,), mm, least squares on the ring fractions.
    fit_error
        Relative ring-fraction residual per channel (3,), as for :class:`GaussianFit`.
    """

    albedo_rgb: NDArray
    d_mm: NDArray
    fit_error: NDArray

    def profile_per_mm2(self, radius_mm: ArrayLike) -> NDArray:
        """R_c(r) in mm^-2, shape (n_r, 3) [CB15]."""
        return np.stack([burley_profile(radius_mm, a, d) for a, d in zip(self.albedo_rgb, self.d_mm)], axis=1)

    def ring_fraction_rgb(self, radius_edges_mm: ArrayLike) -> NDArray:
        """Exact ring integrals of the fitted profile (n_r, 3)."""
        return np.stack(
            [burley_ring_fraction(radius_edges_mm, a, d) for a, d in zip(self.albedo_rgb, self.d_mm)], axis=1
        )


def _nnls_weights(basis: NDArray, data: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    """
    Non-negative weights W (n_g, n_c) minimising ||basis w_c - data_c|| per channel [LH74], the basis's
    triangular factor T_B (n_g, n_g) and the squared residual norms ||basis w_c - data_c||^2 (n_c,).

    NNLS runs on the thin-QR-compressed problem: with [B D] = Q T (Householder QR, LAPACK dgeqrf),
    ||B w - d_c||^2 = ||T_B w - t_c||^2 + ||T[n_g:, n_g + c]||^2, where T_B and t_c are the first n_g rows of
    T's basis and data columns and the last term, d_c's part outside span(B), does not depend on w
    [LH74, ch. 23 for NNLS and the orthogonal reduction of ch. 11].
    """
    n_g = basis.shape[1]
    t = np.triu(dgeqrf(np.hstack([basis, data]))[0][: n_g + data.shape[1]])
    tri, top, outside = t[:n_g, :n_g], t[:n_g, n_g:], t[n_g:, n_g:]
    weights = np.stack([nnls(tri, top[:, c])[0] for c in range(data.shape[1])], axis=1)
    residual_sq = np.sum((tri @ weights - top) ** 2, axis=0) + np.sum(outside**2, axis=0)
    return weights, tri, residual_sq


class _Projection(NamedTuple):
    """The variable-projection objective of the six-Gaussian fit at one point, with its derivatives."""

    cost: float  # sum_c ||B W - D||^2 over the channels, W the NNLS weights
    gradient: NDArray  # (n_g,), d cost / d log v
    gauss_newton: NDArray  # (n_g, n_g), 2 J^T J with J the Jacobian of the projected residual
    hessian: NDArray  # (n_g, n_g), the exact second derivative of the cost
    weights: NDArray  # (n_g, n_c)


def _variable_projection(edges: NDArray, data: NDArray, log_v: NDArray) -> _Projection:
    """
    The fit's objective f(theta) = sum_c ||B W - D||^2 at log-variances theta = ``log_v``, W the NNLS
    weights [LH74], with its gradient, Gauss-Newton matrix and exact Hessian [GP73].

    Basis: b_k = e(r_a) - e(r_b) over each ring with e = exp(-h), h = r^2 / 2 v_k at the ring edges [dL07];
    as dh / dtheta_k = -h, its derivatives are the same differences of h e and (h^2 - h) e, so one exp per
    (ring edge, variance) gives all three.

    With the weights held at their optimum (d F / d w_c = 0 on the positive weights, w = 0 elsewhere),
    f(theta) = min_w F(theta, w) with F = sum_c ||sum_k b_k w_kc - d_c||^2, and with r_c = B w_c - d_c:

    - gradient [GP73]: d f / d theta_k = d F / d theta_k = 2 sum_c w_kc (d b_k)^T r_c;
    - Hessian: the Schur complement F_tt - F_tw F_ww^-1 F_wt over each channel's positive weights P (the
      implicit function theorem for w(theta); [NW06] section 10.1 for its J^T J + sum r grad^2 r split),
      with F_tt = 2 sum_c [w_c w_c^T * (dB^T dB) + diag(w_c * (d^2 B)^T r_c)], F_ww = 2 B_P^T B_P and
      F_wt[j, k] = 2 [w_kc b_j^T d b_k + delta_jk (d b_k)^T r_c];
    - Gauss-Newton matrix 2 sum_c J_c^T J_c of the projected residual J_c = P_perp dB_P W_c
      - Q R^-T diag((dB_P)^T r_c) (Q R = B_P; [GP73] Eq. 4.12 with one column per parameter). As P_perp dB W
      and Q A are orthogonal, J_c^T J_c = W dB^T dB W - Y^T Y + A^T A with Y = R^-T B_P^T dB W and
      A = R^-T diag(dB^T r_c) on P, and the Hessian's Schur term is 2 (Y + A)^T (Y + A).

    R is the triangular factor of B_P: T_B itself when every weight is positive, else the factor of T_B's
    columns P (B_P = Q_B T_B[:, P]). The inner products come from one product of the 1000 x 18 matrix [B dB d^2 B] with
    [B dB d^2 B D]; r_c enters them as B w_c - d_c (its norm from the QR, without cancellation).
    """
    n_g, n_c = log_v.size, data.shape[1]
    h = (0.5 * edges**2)[:, None] * np.exp(-log_v)[None, :]
    e = np.exp(-h)
    he = h * e
    stacked = np.hstack([e, he, (h - 1.0) * he])
    columns = stacked[:-1] - stacked[1:]  # [B, dB, d^2 B]
    basis = columns[:, :n_g]
    weights, tri, residual_sq = _nnls_weights(basis, data)
    gram = columns.T @ np.hstack([columns, data])
    b_d, dd, d_r, d2_r = gram[:n_g, n_g:2 * n_g], gram[n_g:2 * n_g, n_g:2 * n_g], gram[n_g:, :n_g], gram[n_g:, -n_c:]
    along_curv = d_r @ weights - d2_r  # [dB^T r_c; d^2 B^T r_c], (2 n_g, n_c)
    along, curvature = along_curv[:n_g], along_curv[n_g:]
    # Y and A of every channel in one batched triangular solve: R_c is T_B when every weight is positive,
    # else the factor of T_B's columns P in the P x P block and the identity elsewhere, with zero
    # right-hand-side rows outside P (so those rows of Y and A are zero).
    positive = weights > 0.0
    r = np.repeat(tri[None], n_c, axis=0)
    for c in np.flatnonzero(~positive.all(axis=0)):
        active = np.flatnonzero(positive[:, c])
        r[c] = np.eye(n_g)
        if active.size:
            r[c][np.ix_(active, active)] = np.linalg.qr(tri[:, active], mode="r")
    rhs = np.concatenate([positive.T[:, :, None] * b_d[None] * weights.T[:, None, :],
                          np.eye(n_g)[None] * (positive * along).T[:, None, :]], axis=2)  # fmt: skip
    solved = np.linalg.solve(r.transpose(0, 2, 1), rhs)
    y, a = solved[..., :n_g].reshape(-1, n_g), solved[..., n_g:].reshape(-1, n_g)
    moved = (weights @ weights.T) * dd  # sum_c w_c w_c^T * (dB^T dB)
    gauss_newton = moved - y.T @ y + a.T @ a
    hessian = moved + np.diag((weights * curvature).sum(axis=1)) - (y + a).T @ (y + a)
    gradient = (weights * along).sum(axis=1)
    return _Projection(float(residual_sq.sum()), 2.0 * gradient, 2.0 * gauss_newton, 2.0 * hessian, weights)


# Search controls: the tolerances of scipy least_squares as the fit used them (1e-12); the switch from
# Gauss-Newton to the exact Hessian once a step gains less than this fraction of the cost ([MNT04] section
# 3.4). The switch decides which local minimum the search ends in: at 1e-4 and 1e-3 it ended in the one of
# the trust-region least-squares search on each of 34 Monte Carlo profiles (bench/bench_fit.py's 18, and
# types I, II, IV, V at 30 and 65 years, 5 and 3 layers, 5000 photons, 400:700:25 nm, seed 2); at 1e-2 in
# a worse one (by 2-3 %) on three of the latter.
_FTOL = _XTOL = 1e-12
_SWITCH_TO_NEWTON = 1e-4
_MAX_STEPS = 600


@cache
def _blas_threads() -> ThreadpoolController:
    """The loaded BLAS libraries' thread controls, found once (a few ms, so not at import)."""
    return ThreadpoolController()


def one_blas_thread():
    """
    A context in which the loaded BLAS libraries use one thread: for loops of small products, where
    OpenBLAS's extra threads only spin against other work (bench/bench_fit.py --busy: ~1.7x slower).
    """
    return _blas_threads().limit(limits=1, user_api="blas")


def _search_log_variances(edges: NDArray, data: NDArray, x0: NDArray, lower: float, upper: float) -> NDArray:
    """
    Minimise :func:`_variable_projection`'s cost over log-variances in [lower, upper], from ``x0``.

    Levenberg-Marquardt ([MNT04] section 3.2: mu_0 = 1e-3 max diag, on a gain
    mu *= max(1/3, 1 - (2 rho - 1)^3) with rho = gain / predicted gain, on a loss mu *= nu, nu *= 2), first
    on the Gauss-Newton matrix, then, once a step gains less than ``_SWITCH_TO_NEWTON`` of the cost, on the
    exact Hessian wherever it is positive definite ([MNT04] section 3.4's hybrid: Gauss-Newton converges
    only linearly on a fit with a residual of several per cent, Newton quadratically). The step solves
    (M + mu I) p = -g through the eigen-decomposition of M. Bounds: a projected step [Be82], holding at its
    bound a variable the gradient pushes outward, and clipping the rest. Stops when a Newton step gains, or
    would gain, at most ``_FTOL`` of the cost, or the step is at most ``_XTOL`` (``_XTOL`` + |x|).
    """
    x = x0.copy()
    at = _variable_projection(edges, data, x)
    newton = False
    mu, nu = 1e-3 * np.abs(np.diag(at.gauss_newton)).max(), 2.0
    for _ in range(_MAX_STEPS):
        free = ~(((x <= lower) & (at.gradient > 0)) | ((x >= upper) & (at.gradient < 0)))
        if not np.any(at.gradient[free]):
            break  # stationary (e.g. no channel has a positive weight)
        lam, vec = np.linalg.eigh(at.hessian[np.ix_(free, free)]) if newton else (None, None)
        exact = newton and lam[0] > 0.0  # the Hessian where it is positive definite, else Gauss-Newton
        model = at.hessian if exact else at.gauss_newton
        if not exact:
            lam, vec = np.linalg.eigh(model[np.ix_(free, free)])
        step = np.zeros_like(x)
        step[free] = -vec @ ((vec.T @ at.gradient[free]) / (lam + mu))
        trial = np.clip(x + step, lower, upper)
        step = trial - x
        predicted = -(at.gradient @ step + 0.5 * step @ model @ step)
        if np.linalg.norm(step) <= _XTOL * (_XTOL + np.linalg.norm(x)) or (exact and predicted <= _FTOL * at.cost):
            break
        new = _variable_projection(edges, data, trial) if predicted > 0.0 else at
        gain = at.cost - new.cost
        if gain > 0.0:
            converged = exact and gain <= _FTOL * at.cost
            newton = newton or gain <= _SWITCH_TO_NEWTON * at.cost
            x, at = trial, new
            mu *= max(1.0 / 3.0, 1.0 - (2.0 * gain / predicted - 1.0) ** 3)
            nu = 2.0
            if converged:
                break
        else:
            mu = nu * max(mu, np.finfo(float).eps * np.abs(np.diag(model)).max())
            nu *= 2.0
    return x


def fit_six_gaussians(
    profile: RgbProfile, initial_variance_mm2: ArrayLike = INITIAL_VARIANCE_MM2
) -> GaussianFit:
    """
    Six Gaussians with shared variances and non-negative per-channel weights [dL07].

    Variable projection: for fixed variances the weights are the NNLS solution per channel [LH74] (on the
    QR-compressed n_g-row problem); the six log-variances are found by a bounded Levenberg-Marquardt search
    on the stacked residuals of the three channels, Gauss-Newton with the exact Jacobian of the projected
    residual [GP73] at first and Newton with the exact Hessian of the projected objective near the minimum
    [MNT04] (see ``_search_log_variances``). The residual is on ring fractions, i.e. on 2 pi r R(r) dr (module
    Conventions). Each channel is scaled by its norm, so the search minimises the sum over channels of the
    squared relative errors reported as ``fit_error``.
    A channel that is negative overall (monochromatic light outside the sRGB gamut) gets zero weights
    and a fit error of 1: non-negative Gaussians cannot represent it.

    Parameters
    ----------
    profile
        The tabulated profile.
    initial_variance_mm2
        Six starting variances, mm^2; default log-spaced 0.006-7.5 mm^2 (docs/science-notes.md §8).

    Returns
    -------
    GaussianFit

    Raises
    ------
    SkinageValueError
        If ``initial_variance_mm2`` is not six positive values, or a channel holds no light at all.

    References
    ----------
    [dL07] section 14.4; [LH74]; [GP73]; [MNT04]; [Be82]; docs/science-notes.md §8.
    """
    v0 = np.asarray(initial_variance_mm2, dtype=float)
    if v0.shape != (6,) or not np.all(v0 > 0):
        raise SkinageValueError("initial_variance_mm2", v0.tolist(), "six positive variances in mm^2")
    edges = profile.radius_edges_mm
    scale = np.linalg.norm(profile.ring_fraction_rgb, axis=0)
    if not np.all(scale > 0):
        raise SkinageValueError("profile", f"ring-fraction norms {scale.tolist()}", "some light in every channel")
    data = profile.ring_fraction_rgb / scale[None, :]
    # Variances from a tenth of the first ring's squared width to (10 r_max)^2: the range a tally can resolve.
    log_bounds = (np.log(0.1 * edges[1] ** 2), np.log((10.0 * edges[-1]) ** 2))
    x0 = np.clip(np.log(v0), log_bounds[0] + 1e-9, log_bounds[1] - 1e-9)

    with one_blas_thread():  # the products here are at most 1000 x 21, too small to share
        log_v = _search_log_variances(edges, data, x0, *log_bounds)
    variance = np.exp(np.sort(log_v))
    basis = gaussian_ring_fraction(edges, variance)
    weights = _nnls_weights(basis, profile.ring_fraction_rgb)[0]
    fit_error = _relative_error(profile.ring_fraction_rgb, basis @ weights)
    return GaussianFit(read_only_array(variance), read_only_array(weights), read_only_array(fit_error))


def fit_burley(profile: RgbProfile) -> BurleyFit:
    """
    Christensen-Burley (A, d) per channel [CB15], docs/science-notes.md §8 default.

    A is the channel's total albedo (tabulated integral + overflow, what an engine's "colour" means);
    d minimises the squared ring-fraction residual (least squares on 2 pi r R(r) dr), a bounded scalar
    search over log d in :data:`BURLEY_D_BOUNDS_MM`.

    Parameters
    ----------
    profile
        The tabulated profile.

    Returns
    -------
    BurleyFit

    References
    ----------
    [CB15]; docs/science-notes.md §8.
    """
    edges = profile.radius_edges_mm
    data = profile.ring_fraction_rgb
    albedo = profile.albedo_rgb
    d_mm = np.empty(3)
    for c in range(3):

        def cost(log_d: float, c: int = c) -> float:
            return float(np.sum((burley_ring_fraction(edges, albedo[c], np.exp(log_d)) - data[:, c]) ** 2))

        search = minimize_scalar(cost, bounds=np.log(BURLEY_D_BOUNDS_MM), method="bounded", options={"xatol": 1e-10})
        d_mm[c] = np.exp(search.x)
    fit = BurleyFit(read_only_array(albedo), read_only_array(d_mm), fit_error=np.zeros(3))
    return replace(fit, fit_error=read_only_array(_relative_error(data, fit.ring_fraction_rgb(edges))))


PROFILE_FIT_METHODS: dict[str, Callable[[RgbProfile], GaussianFit | BurleyFit]] = {
    "six-gaussians": fit_six_gaussians,  # [dL07]
    "burley": fit_burley,  # [CB15]
}
_FIT_ALIASES = {"gaussians": "six-gaussians", "deon2007": "six-gaussians", "christensen-burley": "burley"}


def fit_profile(profile: RgbProfile, method: str = "six-gaussians") -> GaussianFit | BurleyFit:
    """
    Fit a kernel family to a profile, chosen by name.

    Parameters
    ----------
    profile
        The tabulated profile.
    method
        A key of :data:`PROFILE_FIT_METHODS` ("six-gaussians", "burley") or an alias ("gaussians",
        "deon2007", "christensen-burley"), case-insensitive.

    Returns
    -------
    GaussianFit or BurleyFit

    Raises
    ------
    SkinageValueError
        For an unknown method name.

    References
    ----------
    [dL07], [CB15].
    """
    name = _FIT_ALIASES.get(method.lower(), method.lower())
    if name not in PROFILE_FIT_METHODS:
        accepted = ", ".join([*PROFILE_FIT_METHODS, *_FIT_ALIASES])
        raise SkinageValueError("method", method, accepted)
    return PROFILE_FIT_METHODS[name](profile)
