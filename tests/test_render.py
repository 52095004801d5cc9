"""
The renderer against independent references: a flat patch renders to the albedo; the hierarchical sum
against the brute-force sum; on a plane, against the FFT convolution of the irradiance with the
profile; the specular lobe's white furnace against quadrature in half-vector space; same bits at any
thread count; and the trends the paper shows (Figs. 12, 13), not tuned.
"""

import numpy as np
import pytest
from scipy import integrate, signal

from skinage import _core, pipeline
from skinage.render import scene as S
from skinage.render.kernel import diffusion_kernel
from skinage.subject import Subject

ETA = 1.53  # stratum corneum, [IG15] Table 1


@pytest.fixture(scope="module")
def young():
    return pipeline.profile(Subject(age_years=30, sex="female", skin_type="II", site="forearm", xi=1.0),
                            photons=20_000, seed=3)


@pytest.fixture(scope="module")
def plane():
    return S.shape("plane")


def fresnel_textbook(cos_i, eta):
    """Unpolarised Fresnel reflectance from air (Born & Wolf section 1.5), written out independently."""
    cos_t = np.sqrt(1.0 - (1.0 - cos_i**2) / eta**2)
    rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t)
    rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
    return 0.5 * (rs**2 + rp**2)


def grid_points(half_mm, n):
    g = np.linspace(-half_mm, half_mm, n)
    x, y = np.meshgrid(g, g)
    pts = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    return pts, np.tile([0.0, 0.0, 1.0], (len(pts), 1))


def test_kernel_keeps_the_albedo(young):
    k = diffusion_kernel(young.rgb, young.burley, 0.1)
    ring_area = np.pi * k.dr_mm**2 * (2 * np.arange(len(k.far_per_mm2)) + 1)
    far = (k.far_per_mm2 * ring_area[:, None]).sum(axis=0)
    np.testing.assert_allclose(far + k.local_rgb, young.rgb.albedo_rgb, rtol=1e-12)
    assert (k.local_rgb > 0).all() and k.support_mm > young.radius_edges_mm[-1]


def test_flat_patch_renders_to_the_albedo(young, plane):
    """Normal light, camera along the normal: pi L (1 - F_dr) / (1 - F(0)) = albedo x E (docs/render.md)."""
    lighting = S.Lighting((S.Light("directional", (0.0, 0.0, 1.0), (1.0, 1.0, 1.0)),))
    camera = S.Camera((0.0, 0.0, 4000.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.15, 48, 48)  # 10.5 mm, 14 from the edges
    material = S.Material(young, alpha_rad=0.1, eta=ETA)
    lit = S.render(plane, material, lighting, camera, n_samples=100_000, seed=5)
    mu = (np.arange(200_000) + 0.5) / 200_000
    fdr = np.mean(2 * fresnel_textbook(mu, ETA) * mu)  # F_dr = 2 int F(mu) mu dmu, midpoint rule
    # The exitance B itself at points of the central 10 mm, then the rendered pixels less their specular.
    pos, nrm = grid_points(5.0, 24)
    samples = S.irradiance_samples(plane, material, lighting, 100_000, 5, None)
    b = samples.exitance(pos, nrm, S.DEFAULT_EPSILON, None)
    albedo = young.rgb.albedo_rgb
    np.testing.assert_allclose(b.mean(axis=0), albedo, rtol=0.01)
    assert np.all(np.abs(b / albedo - 1) < 0.04)  # every point, noise included (about 0.5-0.9 % rms)
    spec = _core.render_specular(pos, nrm, (0.0, 0.0, 4000.0), 0.1, [("directional", (0.0, 0.0, 1.0), (1.0, 1.0, 1.0))],
                                 np.ones((1, len(pos)), dtype=bool), ETA, None)[0].reshape(-1, 3)
    diffuse = lit.image.reshape(-1, 3) - spec.mean(axis=0)
    reflectance_factor = np.pi * diffuse * (1 - fdr) / (1 - fresnel_textbook(np.array(1.0), ETA))
    np.testing.assert_allclose(reflectance_factor.mean(axis=0), albedo, rtol=0.01)


def test_hierarchy_agrees_with_brute_force_and_converges(young):
    """The sphere under one light with shadows: the default epsilon within 1 %, tighter epsilon closer."""
    sphere = S.shape("sphere")
    lighting = S.Lighting((S.Light("directional", (-0.48, 0.58, 0.66), (1.0, 1.0, 1.0)),))
    material = S.Material.from_profile(young)
    samples = S.irradiance_samples(sphere, material, lighting, 60_000, 2, None)
    rng = np.random.default_rng(0)
    d = rng.normal(size=(400, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    x, n = 25.0 * d, d
    brute = samples.far(x, None, None)
    scale = np.abs(brute).max(axis=0)
    errors = []
    for eps in (0.2, 0.05, S.DEFAULT_EPSILON, 0.005):
        errors.append(np.max(np.abs(samples.far(x, eps, None) - brute) / scale))
    assert errors[2] < 0.01, errors
    assert errors[0] > errors[1] > errors[2] > errors[3], errors
    # per point, where the point is lit enough to matter
    lit = brute[:, 0] > 0.1 * scale[0]
    hier = samples.far(x, S.DEFAULT_EPSILON, None)
    assert np.max(np.abs(hier[lit] / brute[lit] - 1)) < 0.01


def test_plane_equals_the_fft_convolution(young, plane):
    """A point light 8 mm above a plane: B(x) against irradiance (*) Rd on a 0.05 mm grid by FFT."""
    height = 8.0
    light = S.Light("point", (3.0, -2.0, height), (height**2,) * 3)
    lighting = S.Lighting((light,))
    material = S.Material(young, alpha_rad=0.1, eta=ETA)
    samples = S.irradiance_samples(plane, material, lighting, 200_000, 9, None)
    pos, nrm = grid_points(8.0, 33)
    jitter = np.random.default_rng(1).uniform(-0.5, 0.5, size=(25, len(pos), 2))  # average 25 points per 1 mm block
    b = np.mean([samples.exitance(pos + np.column_stack([j, np.zeros(len(pos))]), nrm, S.DEFAULT_EPSILON, None)
                 for j in jitter], axis=0)
    # Reference: transmitted irradiance on a grid (textbook Fresnel), the ring profile on the same grid.
    h = 0.05
    g = (np.arange(800) + 0.5) * h - 20.0
    gx, gy = np.meshgrid(g, g, indexing="ij")
    dx, dy = 3.0 - gx, -2.0 - gy
    dist = np.sqrt(dx**2 + dy**2 + height**2)
    cos_i = height / dist
    e = height**2 * cos_i / dist**2 * (1 - fresnel_textbook(cos_i, ETA)) / (1 - fresnel_textbook(np.array(1.0), ETA))
    edges = young.radius_edges_mm
    sub = (np.arange(4) + 0.5) / 4 * h - h / 2
    kg = np.arange(-260, 261) * h
    kx, ky = np.meshgrid(kg, kg, indexing="ij")
    mass = np.zeros(kx.shape + (3,))
    for sx in sub:
        for sy in sub:
            r = np.hypot(kx + sx, ky + sy)
            ring = np.searchsorted(edges, r, side="right") - 1
            inside = ring < len(edges) - 1
            mass[inside] += young.rgb.rgb_per_mm2[ring[inside]] * h * h / 16
    mass[260, 260] += young.rgb.tabulated_albedo_rgb - mass.sum(axis=(0, 1))  # the sub-cell peak
    ref = np.stack([signal.fftconvolve(e, mass[..., c], mode="same") for c in range(3)], axis=-1)
    ix = np.clip(np.round((pos[:, 0] + 20.0) / h - 0.5).astype(int), 0, 799)
    iy = np.clip(np.round((pos[:, 1] + 20.0) / h - 0.5).astype(int), 0, 799)
    block = np.mean([ref[np.clip(np.round((pos[:, 0] + j[:, 0] + 20) / h - 0.5).astype(int), 0, 799),
                         np.clip(np.round((pos[:, 1] + j[:, 1] + 20) / h - 0.5).astype(int), 0, 799)] for j in jitter],
                    axis=0)
    assert ix.max() < 800 and iy.max() < 800
    # The renderer also carries the overflow beyond 10 mm (under 0.3 % of the red albedo here).
    np.testing.assert_allclose(b, block, rtol=0.01)


def _ts_albedo_half_vector(theta_o, alpha):
    """Directional albedo of the Torrance-Sparrow lobe with F = 1, integrated over the half vector:
    f cos(theta_i) dw_i = D G (wo.h) / (n.wo) dw_h, with dw_i = 4 (wo.h) dw_h (Walter et al. 2007 Eq. 14)."""
    wo = np.array([np.sin(theta_o), 0.0, np.cos(theta_o)])

    def integrand(phi, th):
        hv = np.array([np.sin(th) * np.cos(phi), np.sin(th) * np.sin(phi), np.cos(th)])
        oh = wo @ hv
        if oh <= 0:
            return 0.0
        wi = 2 * oh * hv - wo
        if wi[2] <= 0:
            return 0.0
        d = np.exp(-np.tan(th) ** 2 / alpha**2) / (np.pi * alpha**2 * np.cos(th) ** 4)
        g = min(1.0, 2 * hv[2] * wo[2] / oh, 2 * hv[2] * wi[2] / oh)
        return d * g * oh / wo[2] * np.sin(th)

    value, _ = integrate.nquad(integrand, [(0.0, 2 * np.pi), (0.0, min(np.pi / 2, 8 * alpha))],
                               opts={"limit": 200, "epsabs": 1e-6, "epsrel": 1e-4})
    return value


@pytest.mark.parametrize("alpha", [0.0666, 0.156, 0.35])
def test_specular_white_furnace(alpha):
    """The lobe alone (F = 1): directional albedo <= 1, equal to the half-vector quadrature within 0.5 %."""
    n_t, n_p = 1500, 720
    t = (np.arange(n_t) + 0.5) * (np.pi / 2) / n_t
    p = (np.arange(n_p) + 0.5) * 2 * np.pi / n_p
    tt, pp = np.meshgrid(t, p, indexing="ij")
    wi = np.column_stack([(np.sin(tt) * np.cos(pp)).ravel(), (np.sin(tt) * np.sin(pp)).ravel(), np.cos(tt).ravel()])
    dw = (np.pi / 2 / n_t) * (2 * np.pi / n_p) * np.sin(tt).ravel()
    for theta_o in (0.0, 0.6, 1.2):
        wo = np.tile([np.sin(theta_o), 0.0, np.cos(theta_o)], (len(wi), 1))
        f = _core.torrance_sparrow(wo, np.ascontiguousarray(wi), alpha, ETA, False)
        rho = float(np.sum(f * wi[:, 2] * dw))
        assert rho <= 1.0 + 1e-3
        assert rho == pytest.approx(_ts_albedo_half_vector(theta_o, alpha), rel=0.005)


def test_same_bits_on_one_and_two_threads(young):
    sphere = S.shape("sphere")
    lighting = S.Lighting((S.Light("directional", (-0.48, 0.58, 0.66), (1.0, 1.0, 1.0)),), (0.02, 0.02, 0.02),
                          (0.0, 1.0, 0.0))
    camera = S.Camera((0.0, 0.0, 150.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), 22.0, 40, 32)
    material = S.Material.from_profile(young)
    one = S.render(sphere, material, lighting, camera, n_samples=20_000, spp=2, seed=4, threads=1).image
    two = S.render(sphere, material, lighting, camera, n_samples=20_000, spp=2, seed=4, threads=2).image
    again = S.render(sphere, material, lighting, camera, n_samples=20_000, spp=2, seed=4, threads=2).image
    other = S.render(sphere, material, lighting, camera, n_samples=20_000, spp=2, seed=5, threads=2).image
    assert one.tobytes() == two.tobytes() == again.tobytes()
    assert one.tobytes() != other.tobytes()


def _subject_profile(age, **kw):
    return pipeline.profile(Subject(age_years=age, **kw), photons=20_000, seed=1)


@pytest.mark.slow
def test_backlit_fin_transmits_more_at_80_than_at_30():
    """[IG15] Fig. 13 (male face, type III, xi = 1): 'the increased translucency in the ears'."""
    fin = S.shape("ear")
    back = np.array([0.25, 0.35, -1.0])
    lighting = S.Lighting((S.Light("directional", tuple(back / np.linalg.norm(back)), (3.0, 3.0, 3.0)),))
    camera = S.Camera((0.0, 0.0, 150.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), 24.0, 64, 96)
    seen = {}
    for age in (30, 80):
        prof = _subject_profile(age, sex="male", skin_type="III", site="face", xi=1.0)
        img = S.render(fin, S.Material.from_profile(prof), lighting, camera, n_samples=30_000, seed=1,
                       background_rgb=(0.0, 0.0, 0.0)).image
        seen[age] = img.reshape(-1, 3).sum(axis=0)
    assert seen[80][0] > 1.3 * seen[30][0] and seen[80][1] > seen[30][1], seen


@pytest.mark.slow
def test_young_patch_has_the_sharper_brighter_highlight():
    """[IG15] Fig. 12: 'the change of shape of the specular lobes gives a more glossy appearance to young skin'."""
    patch = S.shape("patch")
    key = np.array([-0.25, 0.62, 0.74])
    lighting = S.Lighting((S.Light("directional", tuple(key / np.linalg.norm(key)), (1.0, 1.0, 1.0)),))
    camera = S.Camera((0.0, -96.4, 114.9), (0.0, 0.0, -2.0), (0.0, 0.0, 1.0), 16.0, 96, 96)
    peak, width = {}, {}
    for age in (30, 80):
        prof = _subject_profile(age, sex="female", skin_type="III", site="forearm", xi=1.0)
        lum = S.render(patch, S.Material.from_profile(prof), lighting, camera, n_samples=20_000, seed=1).image.sum(axis=2)
        base = np.median(lum)
        peak[age] = lum.max() - base
        width[age] = int(np.sum(lum - base > 0.5 * peak[age]))  # pixels above half the highlight's height
    assert peak[30] > 1.5 * peak[80] and width[30] < width[80], (peak, width)


def test_maps_are_seeded_bounded_and_blend_convexly(young, plane):
    """The noise stays in [-1, 1] and follows its seed; the weights are a partition of unity; the blended
    exitance of four identical corners is the homogeneous one, and of different corners lies between them."""
    from skinage.render.maps import Blend, corner_overrides, noise

    pts = np.random.default_rng(2).uniform(-30, 30, size=(5000, 3))
    n1 = noise(pts, 4.0, 1, 0)
    assert np.all(np.abs(n1) <= 1.0) and n1.std() > 0.1
    assert np.array_equal(n1, noise(pts, 4.0, 1, 0)) and not np.array_equal(n1, noise(pts, 4.0, 2, 0))
    corners = corner_overrides(0.1, 0.05, 0.04, 0.3)
    assert corners[0] == pytest.approx({"melanin_fraction": 0.07, "blood_fraction_pd": 0.035, "blood_fraction_rd": 0.028})
    assert corners[3] == pytest.approx({"melanin_fraction": 0.13, "blood_fraction_pd": 0.065, "blood_fraction_rd": 0.052})
    w = Blend((young,) * 4, 0.3, 4.0, 1).weights(pts)
    assert np.all(w >= 0) and np.allclose(w.sum(axis=1), 1.0, rtol=0, atol=1e-12)

    lighting = S.Lighting((S.Light("directional", (0.3, 0.0, 0.95), (1.0, 1.0, 1.0)),))
    pos, nrm = grid_points(6.0, 15)
    flat = S.Material(young, alpha_rad=0.1, eta=ETA)
    same = S.Material(young, alpha_rad=0.1, eta=ETA, blend=Blend((young,) * 4, 0.3, 4.0, 1))

    def exitance(material):
        return S.irradiance_samples(plane, material, lighting, 20_000, 1, None).exitance(pos, nrm, S.DEFAULT_EPSILON, None)

    np.testing.assert_allclose(exitance(same), exitance(flat), rtol=1e-12)
    old = pipeline.profile(Subject(age_years=80, sex="female", skin_type="II", site="forearm", xi=1.0),
                           photons=20_000, seed=3)
    b_mixed = exitance(S.Material(young, alpha_rad=0.1, eta=ETA, blend=Blend((young, old, old, young), 0.3, 4.0, 1)))
    each = [exitance(S.Material(p, alpha_rad=0.1, eta=ETA)) for p in (young, old)]
    lo, hi = np.minimum(*each), np.maximum(*each)
    assert np.all(b_mixed >= lo - 1e-12) and np.all(b_mixed <= hi + 1e-12)
    assert b_mixed.std(axis=0).min() > 0


# --- The sky view: the cosine-weighted fraction of the hemisphere that sees the sky ---------------------

def _quad(corners):
    """Two triangles of the quad with corners a, b, c, d (counter-clockwise)."""
    return np.array(corners, dtype=float), np.array([[0, 1, 2], [0, 2, 3]])


def test_sky_view_of_an_open_plane_facing_up_is_exactly_one():
    v, f = _quad([[-50, -50, 0], [50, -50, 0], [50, 50, 0], [-50, 50, 0]])
    mesh = S.Mesh(v, f)
    pos = np.column_stack([np.linspace(-10, 10, 200), np.zeros(200), np.zeros(200)])
    nrm = np.tile([0.0, 0.0, 1.0], (200, 1))
    np.testing.assert_array_equal(mesh.sky_view(pos, nrm, np.array([0.0, 0.0, 1.0])), 1.0)


@pytest.mark.parametrize("tilt_deg", [30.0, 90.0, 150.0])
def test_sky_view_of_an_open_tilted_normal_is_the_view_factor(tilt_deg):
    # Nothing in the scene near the points: E[V] = (1 + n.up) / 2 (view factor of the sky hemisphere).
    v, f = _quad([[1e3, 1e3, -1e3], [1e3 + 1, 1e3, -1e3], [1e3 + 1, 1e3 + 1, -1e3], [1e3, 1e3 + 1, -1e3]])
    mesh = S.Mesh(v, f)
    t = np.radians(tilt_deg)
    n = np.array([np.sin(t), 0.0, np.cos(t)])
    pos = np.zeros((2000, 3))
    view = mesh.sky_view(pos, np.tile(n, (2000, 1)), np.array([0.0, 0.0, 1.0]))
    # 32 stratified rays per point, rotations interleaved over 2000 points: quadrature error well below 1 %.
    assert abs(view.mean() - (1.0 + np.cos(t)) / 2.0) < 0.01


def test_sky_view_at_the_foot_of_a_wall_is_one_half():
    # A floor point 0.01 mm from a wall 200 mm high and wide: the wall hides the half of the hemisphere on
    # its side, whose cosine-weighted measure is 1/2 (to O(0.01/200) for the wall's finite size).
    v, f = _quad([[0, -100, 0], [0, 100, 0], [0, 100, 200], [0, -100, 200]])
    mesh = S.Mesh(v, f)
    pos = np.column_stack([np.full(1000, 0.01), np.linspace(-1, 1, 1000), np.zeros(1000)])
    view = mesh.sky_view(pos, np.tile([0.0, 0.0, 1.0], (1000, 1)), np.array([0.0, 0.0, 1.0]))
    assert abs(view.mean() - 0.5) < 0.01


def test_sky_view_under_a_roof_is_zero():
    v, f = _quad([[-100, -100, 1], [100, -100, 1], [100, 100, 1], [-100, 100, 1]])
    mesh = S.Mesh(v, f)
    pos = np.column_stack([np.linspace(-1, 1, 100), np.zeros(100), np.zeros(100)])
    view = mesh.sky_view(pos, np.tile([0.0, 0.0, 1.0], (100, 1)), np.array([0.0, 0.0, 1.0]))
    # Directions within atan(1/99) of the horizon can pass the roof's edge: at most that share of rays.
    assert view.max() <= 1.0 / 32


def test_material_from_fits_renders_as_from_profile(young):
    """The pieces a database query gives (RGB profile, Burley fit, surface, eta) make the same material."""
    patch = S.shape("patch")
    lighting = S.Lighting((S.Light("directional", (-0.25, 0.62, 0.74), (1.0, 1.0, 1.0)),), (0.05, 0.05, 0.05))
    camera = S.Camera((0.0, -96.0, 115.0), (0.0, 0.0, -2.0), (0.0, 0.0, 1.0), 16.0, 20, 16)
    whole = S.Material.from_profile(young, sebum=False)
    pieces = S.Material.from_fits(young.rgb, young.burley, young.surface, ETA, sebum=False)
    assert (pieces.alpha_rad, pieces.eta) == (young.surface["beckmann_alpha"], young.biophysics["layers"][0]["eta"])
    a = S.render(patch, whole, lighting, camera, n_samples=3000, seed=2, threads=2).image
    b = S.render(patch, pieces, lighting, camera, n_samples=3000, seed=2, threads=2).image
    assert a.tobytes() == b.tobytes()
