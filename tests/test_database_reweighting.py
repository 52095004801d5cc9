"""
Absorption reweighting in the database against direct runs of the same cells.

The reweighted and the direct estimates of a cell come from different photon streams (the reference
run's seed and the cell's own), so they are independent and their difference has the combined
standard error sqrt(se_rw^2 + se_direct^2). The grid spans Fitzpatrick types I to VI and xi 0 to 1
at one age, so the heaviest reweighting (type I reference to type VI) is included.

Tolerance: the tests below make N_COMPARISONS comparisons (6 cells x 3 wavelengths x Rd, Tt, four
radial bands, and 6 x 3 albedo channels). At 3 combined standard errors each, an exact method would
fail one of them by chance with probability 1 - (1 - 0.0027)^126 = 29 %; so each must lie within
Z_FAMILY combined standard errors, the two-sided Bonferroni bound for a 1 % chance that an exact
method fails any (z = 3.95), and the share beyond 3 standard errors must be at most 3 % (expected
0.27 %). Fixed seeds.
"""

import numpy as np
import pytest
from scipy.stats import norm

from skinage import transport
from skinage.colour import srgb_weights
from skinage.database.cells import Axes, Cell
from skinage.database.compute import BAND_EDGES_MM, Settings, cell_optics, compute_group, exit_tallies, plan
from skinage.pipeline import dej_corrugation, tally_grid, transport_stack

WAVELENGTHS = (450.0, 550.0, 650.0)
PHOTONS = 20_000
AXES = Axes(skin_type=("I", "III", "VI"), age=(60.0,), xi=(0.0, 1.0))
N_COMPARISONS = 6 * 3 * (1 + 1 + 4) + 6 * 3
Z_FAMILY = float(norm.isf(0.01 / (2 * N_COMPARISONS)))


@pytest.fixture(scope="module")
def both():
    settings = Settings(wavelength_nm=WAVELENGTHS, photons=PHOTONS, seed=7)
    groups = plan(AXES.cells(), settings)
    assert len(groups) == 1  # type and xi change absorption only: one scattering group
    reweighted = compute_group(groups[0], settings)
    direct = compute_group(groups[0], Settings(wavelength_nm=WAVELENGTHS, photons=PHOTONS, seed=7, reweight=False))
    return groups[0].cells, reweighted, direct


def _z(a, se_a, b, se_b):
    return np.abs(np.asarray(a) - np.asarray(b)) / np.hypot(se_a, se_b)


@pytest.fixture(scope="module")
def z_scores(both):
    """|z| of every comparison of a reweighted cell with its direct run, by quantity."""
    cells, rw, direct = both
    w = np.abs(srgb_weights(np.asarray(WAVELENGTHS)))
    out = {}
    for name in ("reflectance_diffuse", "transmittance_total", "reflectance_diffuse_band"):
        out[name] = np.array([_z(a[name], a[name + "_stderr"], b[name], b[name + "_stderr"]) for a, b in zip(rw, direct)])
    # albedo_c = sum_l W_lc Rd_l is linear in Rd(lambda); whatever the correlation between wavelengths
    # (one seed for all of them), its standard error is at most sum_l |W_lc| se_l.
    out["albedo_rgb"] = np.array([
        _z(a["albedo_rgb"], a["reflectance_diffuse_stderr"] @ w, b["albedo_rgb"], b["reflectance_diffuse_stderr"] @ w)
        for a, b in zip(rw, direct)
    ])  # fmt: skip
    return out


@pytest.mark.parametrize("name", ["reflectance_diffuse", "transmittance_total", "reflectance_diffuse_band", "albedo_rgb"])
def test_reweighted_equals_direct_within_combined_stderr(both, z_scores, name):
    assert len(BAND_EDGES_MM) == 5  # bands 0-0.1, 0.1-0.5, 0.5-2, > 2 mm
    worst = np.unravel_index(np.argmax(z_scores[name]), z_scores[name].shape)
    assert z_scores[name].max() <= Z_FAMILY, f"{both[0][worst[0]].key} {name}: |z| = {z_scores[name].max():.2f}"


def test_share_beyond_3_stderr(z_scores):
    z = np.concatenate([v.ravel() for v in z_scores.values()])
    assert z.size == N_COMPARISONS
    assert np.mean(z > 3.0) <= 0.03


def test_reweighted_stderr_at_most_1p5_times_direct(both):
    cells, rw, direct = both
    for cell, a, b in zip(cells, rw, direct):
        ratio = a["reflectance_diffuse_stderr"] / b["reflectance_diffuse_stderr"]
        assert np.all(ratio <= 1.5), f"{cell.key}: {ratio}"


def test_effective_sample_size_is_kish_of_the_contributions(both):
    # Kish: ESS = (sum x)^2 / sum x^2 = N Rd^2 / mean(x^2); mean(x^2) = (N - 1) se^2 + Rd^2.
    _cells, rw, _direct = both
    a = rw[-1]
    rd, se = a["reflectance_diffuse"], a["reflectance_diffuse_stderr"]
    expected = PHOTONS * rd**2 / ((PHOTONS - 1) * se**2 + rd**2)
    np.testing.assert_allclose(a["effective_sample_size"], expected, rtol=1e-12)
    assert np.all(a["effective_sample_size"] <= PHOTONS)


def test_reference_is_the_smallest_absorption_of_the_group(both):
    _cells, rw, _direct = both
    mu_a = np.stack([c["mu_a_per_mm"] for c in rw])
    for c in rw:
        np.testing.assert_array_equal(c["reference_mu_a_per_mm"], mu_a.min(axis=0))
        assert c["reweighted"] is True
    assert all(np.isnan(c["reference_mu_a_per_mm"]).all() for c in both[2])


def test_exit_tallies_without_reweighting_equal_the_engines_own():
    # The same run's exits, not reweighted, must give the engine's own tallies (same ring rule and areas).
    settings = Settings(wavelength_nm=WAVELENGTHS, photons=PHOTONS)
    optics = cell_optics(Cell("III", 50.0, 0.5, "female", "forearm"), settings)
    grid = tally_grid(optics, settings.radius_max_mm)
    stack = transport_stack(optics, 1, dej_corrugation(optics, True, 3))
    run = transport.run(stack, photons=5000, seed=11, grid=grid, record_exits=True)
    t = exit_tallies(run.exits, np.zeros(5), grid, 5000)[0]
    np.testing.assert_allclose(t["reflectance_diffuse"], run.r_diffuse, rtol=1e-12)
    np.testing.assert_allclose(t["transmittance_total"], run.t_total, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(t["reflectance_diffuse_stderr"], run.r_diffuse_stderr, rtol=1e-9)
    np.testing.assert_allclose(t["profile_spectral_per_mm2"], run.rd_r_per_mm2, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(t["profile_spectral_beyond_radius_max"], run.rd_r_overflow, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(t["reflectance_diffuse_band"].sum(), run.r_diffuse, rtol=1e-12)


def test_same_group_and_settings_give_the_same_bits():
    settings = Settings(wavelength_nm=(550.0,), photons=2000, seed=3)
    group = plan(Axes(skin_type=("II", "V"), age=(40.0,), xi=(1.0,)).cells(), settings)[0]
    one, two = compute_group(group, settings), compute_group(group, settings)
    for a, b in zip(one, two):
        for name in a:
            np.testing.assert_array_equal(np.asarray(a[name]), np.asarray(b[name]))
