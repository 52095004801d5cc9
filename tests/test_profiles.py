"""skinage.profiles: kernel integrals against quadrature, albedo bookkeeping, fits recovering known parameters."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq, least_squares, nnls

from skinage.colour import spectrum_to_linear_srgb
from skinage.errors import SkinageValueError
from skinage.profiles import (
    DEON_2007_VARIANCE_MM2,
    PROFILE_FIT_METHODS,
    BurleyFit,
    GaussianFit,
    RgbProfile,
    burley_profile,
    burley_ring_fraction,
    fit_burley,
    fit_profile,
    fit_six_gaussians,
    gaussian_ring_fraction,
    rgb_profile,
)
from skinage.pipeline import profile as pipeline_profile
from skinage.profiles import INITIAL_VARIANCE_MM2, _variable_projection
from skinage.subject import Subject

EDGES_MM = np.linspace(0.0, 10.0, 1001)  # dr = 0.01 mm to 10 mm: docs/science-notes.md §8's suggested grid
AREAS_MM2 = np.pi * np.diff(EDGES_MM**2)
GRID_NM = np.arange(400.0, 701.0, 10.0)


def burley_tail(albedo, d_mm, r_mm):
    """Fraction of a Burley profile beyond r: A (exp(-r/d)/4 + 3 exp(-r/3d)/4), [CB15] CDF."""
    return albedo * (0.25 * np.exp(-r_mm / d_mm) + 0.75 * np.exp(-r_mm / (3 * d_mm)))


def burley_density_cb15(albedo, d_mm, r_mm):
    """2 pi r R(r) with [CB15] Eq. 2, R(r) = A s (e^-sr + e^-sr/3) / (8 pi r) and s = 1/d, written out here."""
    s = 1.0 / d_mm
    return 2 * np.pi * r_mm * albedo * s * (np.exp(-s * r_mm) + np.exp(-s * r_mm / 3)) / (8 * np.pi * r_mm)


def profile_from_ring_fractions(fractions, overflow=np.zeros(3)):
    return RgbProfile(EDGES_MM, fractions / AREAS_MM2[:, None], np.asarray(overflow, dtype=float))


def reference_projected_residual(edges, data, log_v):
    """
    The reference for the six-Gaussian search: the residual B W - D on every ring, stacked over the
    channels, with NNLS weights on the full ring problem (scipy nnls [LH74]) and its Jacobian by [GP73]
    Eq. 4.12 (one column per parameter): for channel c with positive weights on P and Q R = B_P,
    d r_c / d theta_k = P_perp (d b_k) w_kc - Q R^-T e_k (d b_k^T r_c), zero for k outside P.
    """
    variance = np.exp(log_v)
    half_r2_over_v = (edges**2)[:, None] / (2.0 * variance[None, :])
    basis = gaussian_ring_fraction(edges, variance)
    d_basis = np.diff(-np.exp(-half_r2_over_v) * half_r2_over_v, axis=0)
    weights = np.stack([nnls(basis, data[:, c])[0] for c in range(data.shape[1])], axis=1)
    residual = basis @ weights - data
    jacobian = np.zeros((data.shape[0], data.shape[1], log_v.size))
    for c in range(data.shape[1]):
        active = np.flatnonzero(weights[:, c] > 0.0)
        if active.size:
            q, r = np.linalg.qr(basis[:, active])
            moved = d_basis[:, active] * weights[active, c]
            along = d_basis[:, active].T @ residual[:, c]
            jacobian[:, c, active] = moved - q @ (q.T @ moved) - q @ np.linalg.solve(r.T, np.diag(along))
    return residual.ravel(), jacobian.reshape(-1, log_v.size)


def reference_search_cost(rgb):
    """
    The objective sum_c ||E_c - fit_c||^2 / ||E_c||^2 at the minimum found by a different search:
    scipy's trust-region-reflective least squares on the 3 x n_r-row residual above, from the fit's start,
    bounds and tolerances (1e-12).
    """
    data = rgb.ring_fraction_rgb / np.linalg.norm(rgb.ring_fraction_rgb, axis=0)
    edges = rgb.radius_edges_mm
    bounds = (np.log(0.1 * edges[1] ** 2), np.log((10.0 * edges[-1]) ** 2))
    search = least_squares(
        lambda x: reference_projected_residual(edges, data, x)[0], np.log(INITIAL_VARIANCE_MM2),
        jac=lambda x: reference_projected_residual(edges, data, x)[1], bounds=bounds, method="trf",
        ftol=1e-12, xtol=1e-12, gtol=1e-12,
    )  # fmt: skip
    return 2.0 * search.cost


@pytest.fixture(scope="module")
def skin_profiles():
    """Two Monte Carlo profiles: a type I 50-year-old (5 layers) and a type VI 20-year-old (3 layers)."""
    return [
        pipeline_profile(Subject(skin_type="I", age_years=50), photons=20000, wavelength_nm="400:700:20").rgb,
        pipeline_profile(Subject(skin_type="VI", age_years=20), n_layers=3, photons=20000,
                         wavelength_nm="400:700:20").rgb,
    ]  # fmt: skip


class TestKernels:
    @pytest.mark.parametrize("v", [0.0064, 0.187, 7.41])
    def test_gaussian_ring_fraction_matches_quadrature(self, v):
        def density(r):  # 2 pi r G(v, r), the normalised 2-D Gaussian of [dL07]
            return 2 * np.pi * r * np.exp(-(r**2) / (2 * v)) / (2 * np.pi * v)

        rings = gaussian_ring_fraction(EDGES_MM, [v])[:, 0]
        for i in (0, 10, 300):
            assert rings[i] == pytest.approx(quad(density, EDGES_MM[i], EDGES_MM[i + 1])[0], rel=1e-9, abs=1e-15)
        assert quad(density, 0, np.inf)[0] == pytest.approx(1.0, rel=1e-9)  # normalised

    @pytest.mark.parametrize("d_mm", [0.05, 0.4, 2.0])
    def test_burley_ring_fraction_matches_quadrature_of_the_profile(self, d_mm):
        # The CDF (docs/science-notes.md §8) against adaptive quadrature of [CB15] Eq. 2 written out in this
        # file (not the package's burley_profile); quad's own error is ~1e-14 here.
        rings = burley_ring_fraction(EDGES_MM, 0.6, d_mm)
        for i in (0, 10, 300, 999):
            expected = quad(lambda r: burley_density_cb15(0.6, d_mm, r), EDGES_MM[i], EDGES_MM[i + 1])[0]
            assert rings[i] == pytest.approx(expected, rel=1e-10, abs=1e-16)

    @pytest.mark.parametrize("d_mm", [0.05, 0.4, 2.0])
    def test_burley_profile_is_cb15_eq_2_and_integrates_to_the_albedo(self, d_mm):
        # [CB15] Eq. 2 at a few radii (rounding only: 1e-14), and its defining normalisation: the integral
        # of 2 pi r R(r) dr over [0, inf) is A (the two exponentials carry 1/4 and 3/4 of it), to quad's 1e-10.
        r = np.array([1e-3, 0.1, 1.0, 7.0]) * d_mm
        np.testing.assert_allclose(burley_profile(r, 0.6, d_mm), burley_density_cb15(0.6, d_mm, r) / (2 * np.pi * r),
                                   rtol=1e-14)  # fmt: skip
        total = quad(lambda x: 2 * np.pi * x * burley_profile(x, 0.6, d_mm), 0, np.inf, epsabs=0, epsrel=1e-12)[0]
        assert total == pytest.approx(0.6, rel=1e-10)

    def test_burley_median_radius(self):
        # docs/science-notes.md §8 [DERIVED]: r50 = 1.5522 d, four decimals: the root of F(r) = 1/2 of the
        # package's CDF must round to it (half a unit in the last digit).
        d = 0.3
        r50 = brentq(lambda r: burley_ring_fraction([0.0, r], 1.0, d)[0] - 0.5, 0.1 * d, 10 * d, xtol=1e-14)
        assert r50 / d == pytest.approx(1.5522, abs=0.5e-4)


class TestAlbedo:
    def synthetic_spectral(self):
        """Burley profiles per wavelength with smooth A(lambda), d(lambda): Rd(lambda) = A(lambda) exactly."""
        a = 0.15 + 0.4 * (GRID_NM - 400) / 300  # redder = brighter, like skin
        d = 0.05 + 0.6 * ((GRID_NM - 400) / 300) ** 2  # mm; the red tail is long
        rings = np.stack([burley_ring_fraction(EDGES_MM, ai, di) for ai, di in zip(a, d)])
        overflow = burley_tail(a, d, EDGES_MM[-1])
        return a, rings / AREAS_MM2[None, :], overflow

    def test_integral_of_rgb_profile_equals_albedo_from_reflectance(self):
        # The integral of 2 pi r R_c(r) dr = the channel's albedo from Rd(lambda). Here the rings plus
        # the overflow hold Rd(lambda) exactly and colour is linear in the spectrum, so the two sides differ
        # by rounding only (sums of ~1000 terms of order 1e-3: ~1e-15 relative); 1e-12 leaves room for that.
        rd, spectral, overflow = self.synthetic_spectral()
        profile = rgb_profile(GRID_NM, spectral, overflow, EDGES_MM)
        albedo_from_rd = spectrum_to_linear_srgb(rd, GRID_NM)
        np.testing.assert_allclose(profile.albedo_rgb, albedo_from_rd, rtol=1e-12)

    def test_overflow_is_not_in_the_tabulated_integral(self):
        # The overflow enters the albedo only, never the rings: tabulated = albedo - overflow.
        rd, spectral, overflow = self.synthetic_spectral()
        assert overflow.max() > 1e-4  # the red tail does pass 10 mm here, so the check has teeth
        profile = rgb_profile(GRID_NM, spectral, overflow, EDGES_MM)
        np.testing.assert_allclose(
            profile.tabulated_albedo_rgb, spectrum_to_linear_srgb(rd - overflow, GRID_NM), rtol=1e-12
        )  # an identity: rounding only

    def test_rgb_profile_shapes_and_radii(self):
        _, spectral, overflow = self.synthetic_spectral()
        profile = rgb_profile(GRID_NM, spectral, overflow, EDGES_MM)
        assert profile.rgb_per_mm2.shape == (1000, 3)
        np.testing.assert_allclose(profile.radius_mm[:2], [0.005, 0.015])

    @pytest.mark.parametrize(
        "spectral, overflow, edges",
        [
            (np.ones((31, 999)), np.zeros(31), EDGES_MM),
            (np.ones((31, 1000)), np.zeros(30), EDGES_MM),
            (np.ones((31, 1000)), np.zeros(31), EDGES_MM + 0.1),
        ],
    )
    def test_bad_shapes(self, spectral, overflow, edges):
        with pytest.raises(SkinageValueError):
            rgb_profile(GRID_NM, spectral, overflow, edges)


class TestSixGaussians:
    def test_recovers_a_synthetic_sum_of_gaussians(self):
        # Truth deliberately away from the log-spaced starting point 0.006-7.5 mm^2.
        variance = np.array([0.012, 0.07, 0.25, 0.9, 3.0, 11.0])
        weights = np.random.default_rng(3).uniform(0.01, 0.2, size=(6, 3))
        fit = fit_six_gaussians(profile_from_ring_fractions(gaussian_ring_fraction(EDGES_MM, variance) @ weights))
        np.testing.assert_allclose(fit.variance_mm2, variance, rtol=1e-6)
        np.testing.assert_allclose(fit.weights_rgb, weights, rtol=1e-6)
        assert np.all(fit.fit_error < 1e-8)

    def test_recovers_deon_luebke_published_skin_profile(self):
        # The [dL07] table (docs/science-notes.md §8), with its zero weights: NNLS must keep them at 0.
        w = np.array(
            [
                [0.233, 0.455, 0.649],
                [0.100, 0.336, 0.344],
                [0.118, 0.198, 0.0],
                [0.113, 0.007, 0.007],
                [0.358, 0.004, 0.0],
                [0.078, 0.0, 0.0],
            ]
        )
        rings = gaussian_ring_fraction(EDGES_MM, DEON_2007_VARIANCE_MM2) @ (w * [0.6, 0.4, 0.3])
        fit = fit_six_gaussians(profile_from_ring_fractions(rings))
        np.testing.assert_allclose(fit.variance_mm2, DEON_2007_VARIANCE_MM2, rtol=1e-5)
        np.testing.assert_allclose(fit.weights_rgb, w * [0.6, 0.4, 0.3], atol=1e-6)
        assert np.all(fit.weights_rgb >= 0)

    def test_profile_evaluation_integrates_to_its_ring_fractions_and_weights(self):
        # The point profile and the ring integrals are two formulas; quadrature of 2 pi r R_c(r) over a ring
        # must give the ring fraction, and over [0, inf) the column sum of the weights (each Gaussian is
        # normalised [dL07]), to quad's accuracy (1e-10). At r = 0 the profile is sum_i w_i / (2 pi v_i).
        w = np.random.default_rng(5).uniform(0.01, 0.2, size=(6, 3))
        fit = GaussianFit(np.array(DEON_2007_VARIANCE_MM2), w, np.zeros(3))
        rings = fit.ring_fraction_rgb(EDGES_MM)
        for c in range(3):
            density = lambda r, c=c: 2 * np.pi * r * fit.profile_per_mm2([r])[0, c]  # noqa: E731
            for i in (0, 25, 400):
                expected = quad(density, EDGES_MM[i], EDGES_MM[i + 1], epsabs=0, epsrel=1e-12)[0]
                assert rings[i, c] == pytest.approx(expected, rel=1e-10)
            total = sum(quad(density, a, b, epsabs=0, epsrel=1e-12)[0] for a, b in [(0, 1), (1, 10), (10, np.inf)])
            assert total == pytest.approx(w[:, c].sum(), rel=1e-10)
        np.testing.assert_allclose(
            fit.profile_per_mm2([0.0])[0], (w / (2 * np.pi * np.array(DEON_2007_VARIANCE_MM2))[:, None]).sum(axis=0),
            rtol=1e-14,
        )

    def test_objective_derivatives_match_central_differences(self):
        # The search's gradient and exact Hessian against a different method: central differences of the
        # objective and of the gradient (steps 1e-6 and 1e-5 in log v: truncation ~1e-12 and ~1e-10, rounding
        # ~1e-10 and ~1e-11 of the largest entry). Its Gauss-Newton matrix must be 2 J^T J with J the
        # reference Jacobian on every ring, itself checked against central differences of the reference
        # residual (step 1e-6). The data mix Gaussians of other variances plus a channel the first column
        # cannot serve, so some weights sit at zero (columns without derivative) and the residual is far
        # from zero.
        rings = gaussian_ring_fraction(EDGES_MM, [0.002, 0.03, 0.4, 2.0, 9.0, 30.0]) @ np.array(
            [[0.3, 0.0, 0.1], [0.2, 0.5, 0.0], [0.0, 0.2, 0.3], [0.1, 0.1, 0.2], [0.2, 0.0, 0.1], [0.05, 0.0, 0.3]]
        )
        log_v = np.log([0.006, 0.05, 0.3, 1.1, 3.5, 12.0])
        at = _variable_projection(EDGES_MM, rings, log_v)
        residual, jacobian = reference_projected_residual(EDGES_MM, rings, log_v)
        assert np.abs(residual).max() > 1e-3 and np.any(at.weights == 0)
        assert at.cost == pytest.approx(residual @ residual, rel=1e-12)

        def central(f, step):
            return np.stack([(f(log_v + step * e) - f(log_v - step * e)) / (2 * step) for e in np.eye(6)], axis=-1)

        gradient = central(lambda x: _variable_projection(EDGES_MM, rings, x).cost, 1e-6)
        np.testing.assert_allclose(at.gradient, gradient, atol=1e-7 * np.abs(gradient).max())
        hessian = central(lambda x: _variable_projection(EDGES_MM, rings, x).gradient, 1e-5)
        np.testing.assert_allclose(at.hessian, hessian, atol=1e-7 * np.abs(hessian).max())
        numeric = central(lambda x: reference_projected_residual(EDGES_MM, rings, x)[0], 1e-6)
        np.testing.assert_allclose(jacobian, numeric, atol=1e-7 * np.abs(numeric).max())
        np.testing.assert_allclose(at.gradient, 2 * jacobian.T @ residual, atol=1e-12 * np.abs(at.gradient).max())
        gauss_newton = 2 * jacobian.T @ jacobian
        np.testing.assert_allclose(at.gauss_newton, gauss_newton, atol=1e-10 * np.abs(gauss_newton).max())

    def test_reaches_the_minimum_of_a_reference_search_on_skin_profiles(self, skin_profiles):
        # The fit's objective (the sum over channels of the squared relative errors it reports) against the
        # minimum a different search finds from the same start (scipy least squares on every ring, above):
        # no worse than 1 part in 1e6 (on the profiles of bench/bench_fit.py the two agree to ~3e-11).
        for rgb in skin_profiles:
            fit = fit_six_gaussians(rgb)
            reference = reference_search_cost(rgb)
            assert np.sum(fit.fit_error**2) <= reference * (1 + 1e-6)
            assert np.sum(fit.fit_error**2) == pytest.approx(reference, rel=1e-6)

    def test_rejects_bad_start(self):
        rings = gaussian_ring_fraction(EDGES_MM, DEON_2007_VARIANCE_MM2) @ np.full((6, 3), 0.1)
        with pytest.raises(SkinageValueError, match="initial_variance_mm2"):
            fit_six_gaussians(profile_from_ring_fractions(rings), initial_variance_mm2=[0.1, 1.0])

    def test_negative_channel_gets_zero_weights_and_unit_error(self):
        # Monochromatic light can be outside the sRGB gamut: non-negative Gaussians cannot fit it.
        rings = gaussian_ring_fraction(EDGES_MM, DEON_2007_VARIANCE_MM2) @ np.full((6, 3), 0.1)
        rings[:, 2] *= -1
        fit = fit_six_gaussians(profile_from_ring_fractions(rings))
        assert np.all(fit.weights_rgb[:, 2] == 0) and fit.fit_error[2] == 1.0  # ||E - 0|| / ||E||, exactly
        assert np.all(fit.fit_error[:2] < 1e-6)

    def test_rejects_a_profile_without_light(self):
        with pytest.raises(SkinageValueError, match="profile"):
            fit_six_gaussians(profile_from_ring_fractions(np.zeros((1000, 3))))


class TestBurley:
    def test_recovers_a_synthetic_burley_profile(self):
        # The Burley fit of a synthetic Burley profile recovers (A, d); the tail past 10 mm
        # is the honest overflow, so A must come back whole.
        albedo = np.array([0.55, 0.32, 0.21])
        d_mm = np.array([0.9, 0.25, 0.12])
        rings = np.stack([burley_ring_fraction(EDGES_MM, a, d) for a, d in zip(albedo, d_mm)], axis=1)
        fit = fit_burley(profile_from_ring_fractions(rings, burley_tail(albedo, d_mm, EDGES_MM[-1])))
        np.testing.assert_allclose(fit.albedo_rgb, albedo, rtol=1e-9)
        np.testing.assert_allclose(fit.d_mm, d_mm, rtol=1e-6)
        assert np.all(fit.fit_error < 1e-6)

    def test_fit_error_is_relative_residual_at_the_least_squares_d(self):
        # A pure Gaussian is not a Burley profile. The reported error must be ||E - fit|| / ||E|| with the fit
        # from [CB15]'s CDF written in this file (burley_tail), to rounding; and d must minimise the squared
        # ring residual: 0.1 % either way costs more (the minimum is quadratic, the search's xatol is 1e-10).
        # A is the albedo, here 1 - exp(-r_max^2 / 2v) of each weight's Gaussian plus no overflow.
        weights = np.array([0.5, 0.4, 0.3])
        rings = gaussian_ring_fraction(EDGES_MM, [0.2]) @ weights[None, :]
        fit = fit_burley(profile_from_ring_fractions(rings))
        np.testing.assert_allclose(fit.albedo_rgb, weights * (1 - np.exp(-(10.0**2) / 0.4)), rtol=1e-13)
        for c in range(3):
            def cost(d, c=c):
                model = -np.diff(burley_tail(fit.albedo_rgb[c], d, EDGES_MM))
                return np.sum((model - rings[:, c]) ** 2)

            model = -np.diff(burley_tail(fit.albedo_rgb[c], fit.d_mm[c], EDGES_MM))
            expected = np.linalg.norm(rings[:, c] - model) / np.linalg.norm(rings[:, c])
            assert fit.fit_error[c] == pytest.approx(expected, rel=1e-9)
            assert cost(fit.d_mm[c]) < min(cost(fit.d_mm[c] * 1.001), cost(fit.d_mm[c] / 1.001))
        assert np.all(fit.fit_error > 0.05)  # clearly not a Burley profile

    def test_evaluation(self):
        # BurleyFit's point profile per channel against [CB15] Eq. 2 written in this file (rounding only), and
        # its defining normalisation: the integral of 2 pi r R_c(r) dr is the channel's A, to quad's 1e-10.
        albedo, d_mm = np.array([0.5, 0.4, 0.3]), np.array([0.5, 0.2, 0.1])
        fit = BurleyFit(albedo, d_mm, np.zeros(3))
        r = np.array([0.01, 0.3, 2.5])
        expected = np.stack([burley_density_cb15(a, d, r) / (2 * np.pi * r) for a, d in zip(albedo, d_mm)], axis=1)
        np.testing.assert_allclose(fit.profile_per_mm2(r), expected, rtol=1e-14)
        for c in range(3):
            total = quad(lambda x: 2 * np.pi * x * fit.profile_per_mm2([x])[0, c], 0, np.inf, epsabs=0, epsrel=1e-12)
            assert total[0] == pytest.approx(albedo[c], rel=1e-10)
        # The ring integrals: the package's fractions sum with the tail beyond 10 mm to A (an identity).
        np.testing.assert_allclose(fit.ring_fraction_rgb(EDGES_MM).sum(axis=0) + burley_tail(albedo, d_mm, 10.0),
                                   albedo, rtol=1e-14)  # fmt: skip


class TestDispatch:
    @pytest.mark.parametrize(
        "name, kind",
        [("six-gaussians", GaussianFit), ("Gaussians", GaussianFit), ("deon2007", GaussianFit),
         ("burley", BurleyFit), ("christensen-burley", BurleyFit)],
    )
    def test_names_and_aliases(self, name, kind):
        rings = gaussian_ring_fraction(EDGES_MM, DEON_2007_VARIANCE_MM2) @ np.full((6, 3), 0.1)
        assert isinstance(fit_profile(profile_from_ring_fractions(rings), method=name), kind)

    def test_unknown_method(self):
        rings = gaussian_ring_fraction(EDGES_MM, [0.2]) @ np.ones((1, 3))
        with pytest.raises(SkinageValueError, match="method='dipole'"):
            fit_profile(profile_from_ring_fractions(rings), method="dipole")
        assert set(PROFILE_FIT_METHODS) == {"six-gaussians", "burley"}
