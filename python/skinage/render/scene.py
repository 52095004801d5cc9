"""
Scenes in millimetres: meshes and shapes, surface samples, Embree ray casting, lights, camera, and the
render itself (irradiance samples -> octree -> hierarchical subsurface sum + Torrance-Sparrow specular).

Public objects
--------------
- :class:`Mesh`: triangles (mm) with smooth vertex normals and an Embree scene (through embreex).
- :func:`load_mesh`, :func:`shape`: a user mesh (trimesh) or a bundled procedural shape.
- :class:`Light`, :class:`Lighting`, :class:`Camera`, :class:`Material`.
- :func:`surface_samples`: area-uniform stratified points.
- :func:`irradiance_samples`: the samples and their octree (:class:`Samples`); ``Samples.exitance`` gives the
  diffuse exitance B(x) at points ([JB02]).
- :func:`render`: a linear HDR radiance image (:class:`Render`).

Radiance is in the lights' unit: a directional light of irradiance 1 facing a white Lambertian
surface makes it radiance 1/pi.

References
----------
[JB02] Jensen & Buhler (2002) ACM Trans. Graph. 21(3):576-581.
[IG15] Iglesias-Guitian et al. (2015) Comput. Graph. Forum 34(2), section 4.2 (surface), section 6.
[Tur90] Turk (1990) "Generating random points in triangles", Graphics Gems I: the square-root map
        from the unit square to a triangle.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from skinage import _core
from skinage.errors import SkinageValueError
from skinage.profiles import BurleyFit, RgbProfile
from skinage.render.kernel import DiffusionKernel, diffusion_kernel
from skinage.render.maps import Blend
from skinage.results import ProfileResult

__all__ = ["Camera", "Fits", "Light", "Lighting", "Material", "Mesh", "Render", "DEFAULT_EPSILON", "load_mesh", "render",
           "render_steps", "row_blocks",
           "shape", "SHAPES", "Samples", "irradiance_samples", "surface_samples"]

DEFAULT_EPSILON = 0.02  # JB02's threshold on A_node / |x - P_node|^2 (sr-like); docs/render.md, "Error"
SHAPES = ("sphere", "ear", "finger", "patch", "plane")
MAX_FACES = 20_000_000
SKY_RAYS = 32  # shadow rays per point for the sky view (Mesh.sky_view)


@dataclass(frozen=True)
class Light:
    """``kind`` "directional" (``vector``: unit direction toward the light; ``rgb``: irradiance facing it)
    or "point" (``vector``: position in mm; ``rgb``: intensity, so E = rgb cos / d^2 with d in mm)."""

    kind: str
    vector: tuple[float, float, float]
    rgb: tuple[float, float, float]

    def as_tuple(self):
        return (self.kind, tuple(map(float, self.vector)), tuple(map(float, self.rgb)))


@dataclass(frozen=True)
class Lighting:
    """Lights with shadows, and a uniform sky of radiance ``sky_rgb`` over the hemisphere of ``up``, shadowed
    through each point's sky view (:meth:`Mesh.sky_view`)."""

    lights: tuple[Light, ...]
    sky_rgb: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Camera:
    """A pinhole at ``eye`` (mm) looking at ``target`` with ``up`` and vertical field of view ``fov_deg``."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]
    fov_deg: float
    width: int
    height: int

    def rays(self, spp: int, seed: int, rows: range) -> tuple[NDArray, NDArray]:
        """
        Origins and unit directions (len(rows) * width * spp, 3) of the pixel rows ``rows``: ``spp`` rays
        per pixel, jittered (seeded per row) when spp > 1, through the pixel centre otherwise.
        """
        eye = np.asarray(self.eye, dtype=float)
        w = eye - np.asarray(self.target, dtype=float)
        w /= np.linalg.norm(w)
        u = np.cross(np.asarray(self.up, dtype=float), w)
        u /= np.linalg.norm(u)
        v = np.cross(w, u)
        half = np.tan(np.radians(self.fov_deg) / 2.0)
        if spp > 1:
            jitter = np.stack([np.random.default_rng([seed, 1, r]).random((self.width, spp, 2)) for r in rows])
        else:
            jitter = np.full((len(rows), self.width, 1, 2), 0.5)
        j, i = np.meshgrid(np.arange(self.width), np.asarray(rows))
        sx = ((j[..., None] + jitter[..., 0]) / self.width * 2.0 - 1.0) * half * self.width / self.height
        sy = (1.0 - (i[..., None] + jitter[..., 1]) / self.height * 2.0) * half
        d = sx[..., None] * u + sy[..., None] * v - w
        d = d.reshape(-1, 3)
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        return np.broadcast_to(eye, d.shape).copy(), d


@dataclass(frozen=True)
class Material:
    """
    The subject's skin for rendering: its profile (a :class:`ProfileResult`, or only the :class:`Fits`
    the subsurface term reads, from a database query), the Beckmann roughness used, eta of the stratum
    corneum, and optionally the blend of bracketing profiles of heterogeneous skin
    (:mod:`skinage.render.maps`), which then replaces ``profile`` in the subsurface term.
    """

    profile: ProfileResult | Fits
    alpha_rad: float
    eta: float
    blend: Blend | None = None

    @classmethod
    def from_profile(cls, profile: ProfileResult, sebum: bool = True, blend: Blend | None = None) -> Material:
        """alpha'_sr (with the sebum film, [IG15] section 4.2) by default, alpha_sr with ``sebum=False``."""
        eta = float(profile.biophysics["layers"][0]["eta"])
        return cls(profile, _alpha(profile.surface, sebum), eta, blend)

    @classmethod
    def from_fits(cls, rgb: RgbProfile, burley: BurleyFit, surface: dict, eta: float, sebum: bool = True) -> Material:
        """
        The material from the pieces the renderer uses: the RGB profile, its Burley fit, the surface
        (``Surface.to_dict()``) and eta of the outermost layer, as a database query gives them
        (:func:`skinage.database.query.fits_of`); the roughness as :meth:`from_profile` chooses it.
        """
        return cls(Fits(rgb, burley), _alpha(surface, sebum), float(eta))


@dataclass(frozen=True)
class Fits:
    """What the subsurface term reads of a profile: its RGB profile and Burley fit (for the kernel's tail)."""

    rgb: RgbProfile
    burley: BurleyFit


def _alpha(surface: dict, sebum: bool) -> float:
    """alpha' (sebum-smoothed) or alpha (bare) of a surface dict."""
    return float(surface["beckmann_alpha_sebum"] if sebum else surface["beckmann_alpha"])


class Mesh:
    """Triangles in mm with area-weighted smooth vertex normals and an Embree scene for ray queries."""

    def __init__(self, vertices: NDArray, faces: NDArray):
        from embreex import rtcore_scene
        from embreex.mesh_construction import TriangleMesh

        self.vertices = np.ascontiguousarray(vertices, dtype=float)
        self.faces = np.ascontiguousarray(faces, dtype=np.int64)
        tri = self.vertices[self.faces]
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        self.face_area_mm2 = 0.5 * np.linalg.norm(cross, axis=1)
        self.face_normals = cross / np.where(self.face_area_mm2 > 0, 2.0 * self.face_area_mm2, 1.0)[:, None]
        normals = np.zeros_like(self.vertices)
        for k in range(3):
            np.add.at(normals, self.faces[:, k], cross)
        length = np.linalg.norm(normals, axis=1, keepdims=True)
        self.vertex_normals = normals / np.where(length > 0, length, 1.0)
        lo, hi = self.vertices.min(axis=0), self.vertices.max(axis=0)
        self.origin = lo
        self.extent_mm = float(np.linalg.norm(hi - lo))
        self.offset_mm = 1e-4 * self.extent_mm  # shadow-ray offset along the normal (embree works in float32)
        self._scene = rtcore_scene.EmbreeScene()
        TriangleMesh(scene=self._scene, vertices=(self.vertices - lo).astype(np.float32),
                     indices=self.faces.astype(np.int32))

    def point(self, face: NDArray, b1: NDArray, b2: NDArray) -> tuple[NDArray, NDArray]:
        """Position (mm) and unit smooth normal at barycentrics (1 - b1 - b2, b1, b2) of ``face``."""
        idx = self.faces[face]
        b0 = 1.0 - b1 - b2
        v = self.vertices
        p = b0[:, None] * v[idx[:, 0]] + b1[:, None] * v[idx[:, 1]] + b2[:, None] * v[idx[:, 2]]
        vn = self.vertex_normals
        n = b0[:, None] * vn[idx[:, 0]] + b1[:, None] * vn[idx[:, 1]] + b2[:, None] * vn[idx[:, 2]]
        length = np.linalg.norm(n, axis=1, keepdims=True)
        # Where the smooth normals cancel (opposite faces sharing vertices), the face's own normal.
        return p, np.where(length > 1e-9, n / np.where(length > 1e-9, length, 1.0), self.face_normals[face])

    def first_hit(self, origins: NDArray, directions: NDArray) -> tuple[NDArray, NDArray, NDArray]:
        """Face index (-1: no hit) and barycentrics (b1, b2) of each ray's first hit."""
        out = self._scene.run((origins - self.origin).astype(np.float32), directions.astype(np.float32), output=1)
        return out["primID"].astype(np.int64), out["u"].astype(float), out["v"].astype(float)

    def occluded(self, origins: NDArray, directions: NDArray, dist_mm: NDArray) -> NDArray:
        """Whether anything lies between each origin and ``dist_mm`` along its unit direction."""
        hits = self._scene.run((origins - self.origin).astype(np.float32), directions.astype(np.float32),
                               dists=dist_mm.astype(np.float32), query="OCCLUDED")
        return np.asarray(hits) != -1

    def visibility(self, pos: NDArray, nrm: NDArray, lighting: Lighting) -> NDArray:
        """(lights, n) bool: light l reaches point i (its shadow ray, offset along the normal, is free)."""
        vis = np.zeros((len(lighting.lights), len(pos)), dtype=bool)
        for l, light in enumerate(lighting.lights):
            v = np.asarray(light.vector, dtype=float)
            if light.kind == "directional":
                d = np.broadcast_to(v, pos.shape)
                dist = np.full(len(pos), 1e30)
            else:
                d = v - pos
                dist = np.linalg.norm(d, axis=1)
                d = d / dist[:, None]
            facing = np.einsum("ij,ij->i", nrm, d) > 0.0
            o = pos[facing] + self.offset_mm * nrm[facing]
            vis[l, facing] = ~self.occluded(o, np.ascontiguousarray(d[facing]), dist[facing] - 2 * self.offset_mm)
        return vis


    def sky_view(self, pos: NDArray, nrm: NDArray, up: NDArray, rays: int = SKY_RAYS) -> NDArray:
        """
        (n,) sky view V of each point: the cosine-weighted fraction of the hemisphere around its normal
        that sees the sky (directions d with d.up > 0 whose shadow ray is free). Estimated with ``rays``
        cosine-weighted directions per point from a fixed Hammersley set (Malley's method: the unit
        disk lifted to the hemisphere, Pharr, Jakob & Humphreys, PBRT 3rd ed., section 13.6.3), turned
        about the normal by the golden-ratio sequence of the point's index so neighbours interleave; no
        random numbers, so the same points give the same bits. Unoccluded, E[V] = (1 + n.up) / 2.
        """
        k = np.arange(rays)
        u1 = (k + 0.5) / rays
        u2 = _radical_inverse2(k)
        turn = (np.arange(len(pos)) * 0.6180339887498949) % 1.0  # golden-ratio sequence
        phi = 2.0 * np.pi * ((u2[None, :] + turn[:, None]) % 1.0)
        r = np.sqrt(u1)[None, :]
        local = np.stack([r * np.cos(phi), r * np.sin(phi), np.broadcast_to(np.sqrt(1.0 - u1), phi.shape)], axis=-1)
        # Orthonormal basis around n (Duff et al. 2017, JCGT 6(1), "Building an Orthonormal Basis, Revisited").
        sign = np.where(nrm[:, 2] >= 0.0, 1.0, -1.0)
        a = -1.0 / (sign + nrm[:, 2])
        b = nrm[:, 0] * nrm[:, 1] * a
        t1 = np.stack([1.0 + sign * nrm[:, 0] ** 2 * a, sign * b, -sign * nrm[:, 0]], axis=1)
        t2 = np.stack([b, sign + nrm[:, 1] ** 2 * a, -nrm[:, 1]], axis=1)
        view = np.zeros(len(pos))
        per = max(1, BLOCK_RAYS // rays)
        for start in range(0, len(pos), per):
            sl = slice(start, start + per)
            d = (local[sl, :, 0:1] * t1[sl, None, :] + local[sl, :, 1:2] * t2[sl, None, :]
                 + local[sl, :, 2:3] * nrm[sl, None, :])  # fmt: skip
            sky = d @ np.asarray(up, dtype=float) > 0.0
            o = np.repeat(pos[sl] + self.offset_mm * nrm[sl], rays, axis=0)[sky.ravel()]
            free = ~self.occluded(o, np.ascontiguousarray(d.reshape(-1, 3)[sky.ravel()]), np.full(len(o), 1e30))
            counts = np.zeros(sky.size)
            counts[np.flatnonzero(sky.ravel())] = free
            view[sl] = counts.reshape(sky.shape).mean(axis=1)
        return view


def load_mesh(path: str | Path, scale_mm: float) -> Mesh:
    """
    A user mesh (OBJ, PLY, GLB/glTF, STL, ... through trimesh), its units times ``scale_mm``.

    Raises
    ------
    SkinageValueError
        If it does not load, has no faces, or has more than 20 million.
    """
    import trimesh

    accepted = "a mesh file trimesh can read (obj, ply, glb, stl, ...) with at least one face"
    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)
    except Exception as err:  # trimesh raises many types for unreadable files  # noqa: BLE001
        raise SkinageValueError("FILE", str(path), f"{accepted} ({type(err).__name__})") from None
    faces = getattr(mesh, "faces", None)
    if faces is None or len(faces) == 0 or len(faces) > MAX_FACES:
        raise SkinageValueError("FILE", str(path), f"{accepted}, at most {MAX_FACES} faces")
    vertices = np.asarray(mesh.vertices, dtype=float) * scale_mm
    if not np.isfinite(vertices).all():
        raise SkinageValueError("FILE", str(path), f"{accepted}, finite vertices")
    m = Mesh(vertices, np.asarray(faces))
    if not m.face_area_mm2.sum() > 0.0:
        raise SkinageValueError("FILE", str(path), f"{accepted}, of non-zero area")
    return m


def _grid_sheet(nx: int, ny: int, xy: Callable[[NDArray, NDArray], NDArray]) -> tuple[NDArray, NDArray]:
    """Vertices xy(u, v) on an nx x ny grid of (u, v) in [0, 1]^2 and its triangles (counter-clockwise)."""
    u, v = np.meshgrid(np.linspace(0, 1, nx), np.linspace(0, 1, ny), indexing="ij")
    verts = xy(u.ravel(), v.ravel())
    idx = np.arange(nx * ny).reshape(nx, ny)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    return verts, np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def shape(name: str) -> Mesh:
    """
    A bundled procedural shape, mm:

    - ``sphere``: 50 mm across (the benchmark's);
    - ``ear``: an ear-like fin, a flattened curled ellipsoid 30 x 55 mm and 2 mm thick at its centre;
    - ``finger``: a capsule 16 mm across and 76 mm long;
    - ``patch``: a square 40 mm wide curved as a sphere of radius 60 mm (Fig. 12 style), facing +z;
    - ``plane``: a flat square 40 mm wide facing +z (the tests' patch).
    """
    import trimesh

    if name == "sphere":
        m = trimesh.creation.icosphere(subdivisions=6, radius=25.0)
        return Mesh(m.vertices, m.faces)
    if name == "ear":
        m = trimesh.creation.icosphere(subdivisions=6, radius=1.0)
        v = np.asarray(m.vertices) * np.array([15.0, 27.5, 1.0])
        v[:, 2] += 0.012 * v[:, 0] ** 2 + 0.004 * v[:, 1] ** 2  # a gentle curl, as an outer ear's helix
        return Mesh(v, m.faces)
    if name == "finger":
        m = trimesh.creation.capsule(height=60.0, radius=8.0, count=[64, 64])
        v = np.asarray(m.vertices)[:, [0, 2, 1]]  # along y
        return Mesh(v, np.asarray(m.faces)[:, [0, 2, 1]])
    if name in ("patch", "plane"):
        radius = 60.0 if name == "patch" else np.inf

        def xy(u, v):
            x, y = (u - 0.5) * 40.0, (v - 0.5) * 40.0
            z = -(x * x + y * y) / (2.0 * radius) if np.isfinite(radius) else np.zeros_like(x)
            return np.stack([x, y, z], 1)

        verts, faces = _grid_sheet(161, 161, xy)
        return Mesh(verts, faces)
    raise SkinageValueError("--shape", name, " | ".join(SHAPES))


def _radical_inverse2(i: NDArray) -> NDArray:
    """Van der Corput radical inverse in base 2 of the integers ``i`` (< 2^32)."""
    i = i.astype(np.uint64)
    r = np.zeros(len(i))
    f = 0.5
    for _ in range(32):
        r += f * (i & 1)
        i >>= np.uint64(1)
        f *= 0.5
    return r


def surface_samples(mesh: Mesh, n: int, seed: int) -> tuple[NDArray, NDArray, float]:
    """
    ``n`` area-uniform points (mm), their smooth normals, and the area each stands for (mm^2).

    Stratified: the i-th point takes u_i = (i + xi_i) / n along the cumulative face area (so every
    face gets its share of points to within one) and, inside its face, the fraction of u_i within that
    face's share and a Cranley-Patterson-rotated van der Corput coordinate, mapped by
    P = (1 - sqrt(s)) A + sqrt(s) (1 - t) B + sqrt(s) t C ([Tur90]). Same seed, same points.
    """
    rng = np.random.default_rng([seed, 0])
    share = mesh.face_area_mm2 / mesh.face_area_mm2.sum()
    cdf = np.cumsum(share)
    u = (np.arange(n) + rng.random(n)) / n
    face = np.minimum(np.searchsorted(cdf, u, side="right"), len(share) - 1)
    s = np.clip((u - (cdf[face] - share[face])) / np.maximum(share[face], 1e-300), 0.0, 1.0)
    t = (_radical_inverse2(np.arange(n)) + rng.random()) % 1.0
    q = np.sqrt(s)
    pos, nrm = mesh.point(face, q * (1.0 - t), q * t)
    return pos, nrm, float(mesh.face_area_mm2.sum()) / n


def _lights(lighting: Lighting) -> list:
    return [light.as_tuple() for light in lighting.lights]


def transmitted_irradiance(mesh: Mesh, pos: NDArray, nrm: NDArray, lighting: Lighting, eta: float,
                           threads: int | None) -> NDArray:
    """(n, 3) irradiance transmitted into the skin at the points, normal incidence counting 1 (docs/render.md)."""
    vis = mesh.visibility(pos, nrm, lighting)
    sky = mesh.sky_view(pos, nrm, np.asarray(lighting.up, dtype=float)) if any(lighting.sky_rgb) else np.zeros(len(pos))
    flat = _core.render_transmitted(np.ascontiguousarray(pos), np.ascontiguousarray(nrm), _lights(lighting), vis,
                                    tuple(map(float, lighting.sky_rgb)), tuple(map(float, lighting.up)), eta, sky,
                                    threads)  # fmt: skip
    return flat.reshape(-1, 3)


@dataclass
class Samples:
    """
    Irradiance samples of a mesh in a material under a lighting ([JB02] section 3.1): positions (mm),
    transmitted irradiance, the area each stands for (mm^2), a kernel per profile of the material, the
    octree of E A; ``timings_s`` of each stage. Built by :func:`irradiance_samples`.
    """

    mesh: Mesh
    material: Material
    lighting: Lighting
    pos: NDArray
    irradiance: NDArray
    area_mm2: float
    kernels: tuple[DiffusionKernel, ...]
    octree: object
    timings_s: dict = field(default_factory=dict)

    def far(self, xs: NDArray, epsilon: float | None, threads: int | None, k: int = 0) -> NDArray:
        """Far part of B at ``xs`` with kernel ``k``: sum_i Rd_far(|x - P_i|) E_i A_i, hierarchically ([JB02] 3.2)
        or by brute force (``epsilon`` None)."""
        kernel = self.kernels[k]
        return self.octree.eval(np.ascontiguousarray(xs, dtype=float), kernel.dr_mm, kernel.far_per_mm2,
                                epsilon, threads).reshape(-1, 3)

    def exitance(self, x: NDArray, n: NDArray, epsilon: float | None, threads: int | None) -> NDArray:
        """
        Diffuse exitance B(x) (len(x), 3) at surface points x with normals n: R_loc E(x) + the far sum
        (docs/render.md; :mod:`skinage.render.kernel`); for heterogeneous skin the blend of the corner
        profiles' exitances with the weights at x (:mod:`skinage.render.maps`). ``epsilon`` None sums
        every sample (brute force).
        """
        e = transmitted_irradiance(self.mesh, x, n, self.lighting, self.material.eta, threads)
        blend = self.material.blend
        if blend is None:
            return e * self.kernels[0].local_rgb + self.far(x, epsilon, threads)
        w = blend.weights(x)
        return sum(w[:, k, None] * (e * kernel.local_rgb + self.far(x, epsilon, threads, k))
                   for k, kernel in enumerate(self.kernels))


def irradiance_samples(mesh: Mesh, material: Material, lighting: Lighting, n: int, seed: int,
                       threads: int | None) -> Samples:
    """``n`` samples, their transmitted irradiance with shadows, the kernels and the octree of E A."""
    t0 = time.perf_counter()
    pos, nrm, area = surface_samples(mesh, n, seed)
    t1 = time.perf_counter()
    e = transmitted_irradiance(mesh, pos, nrm, lighting, material.eta, threads)
    t2 = time.perf_counter()
    profiles = (material.profile,) if material.blend is None else material.blend.profiles
    kernels = tuple(diffusion_kernel(p.rgb, p.burley, np.sqrt(area)) for p in profiles)
    tree = _core.Octree(pos, np.ascontiguousarray(e * area), np.full(n, area))
    t3 = time.perf_counter()
    return Samples(mesh, material, lighting, pos, e, area, kernels, tree,
                   {"samples": t1 - t0, "irradiance": t2 - t1, "octree": t3 - t2})


@dataclass
class Render:
    """A linear radiance image (height, width, 3), float64, and where the time went (s)."""

    image: NDArray
    timings_s: dict
    octree_nodes: int


BLOCK_RAYS = 1 << 18  # camera rays traced and shaded together (bounds the memory of a large image)


def row_blocks(camera: Camera, spp: int) -> list[range]:
    """The blocks of pixel rows :func:`render` shades together (fixed by width and spp alone)."""
    per = max(1, BLOCK_RAYS // (camera.width * spp))
    return [range(r, min(r + per, camera.height)) for r in range(0, camera.height, per)]


def render_steps(camera: Camera, spp: int) -> int:
    """How many times :func:`render` calls ``on_progress``: the samples, then each block of rows."""
    return 1 + len(row_blocks(camera, spp))


def render(mesh: Mesh, material: Material, lighting: Lighting, camera: Camera, n_samples: int = 100_000,
           spp: int = 1, seed: int = 1, epsilon: float = DEFAULT_EPSILON, threads: int | None = None,
           background_rgb: tuple[float, float, float] | None = None,
           on_progress: Callable[[str], None] | None = None) -> Render:
    """
    Render ``mesh`` in ``material`` under ``lighting`` through ``camera``.

    Each primary ray's hit x gets L = Ft(wo) / (pi (1 - F_dr)) B(x) + L_spec(x) (docs/render.md), with
    B(x) from :meth:`Samples.exitance` and L_spec the Torrance-Sparrow reflection of the lights
    (roughness ``material.alpha_rad``, Fresnel at ``material.eta``); rays that miss see
    ``background_rgb`` (default: the sky's radiance). Pixels average their ``spp`` rays. Rows are shaded
    in blocks of about 2^18 rays; ``on_progress(label)`` is called after the samples and after each block.
    """
    step = on_progress or (lambda stage: None)
    samples = irradiance_samples(mesh, material, lighting, n_samples, seed, threads)
    step("irradiance samples")
    timings = dict(samples.timings_s) | {"primary rays": 0.0, "evaluation": 0.0, "specular": 0.0}
    background = np.asarray(lighting.sky_rgb if background_rgb is None else background_rgb, dtype=float)
    image = np.empty((camera.height, camera.width, 3))
    for rows in row_blocks(camera, spp):
        t0 = time.perf_counter()
        origins, dirs = camera.rays(spp, seed, rows)
        face, b1, b2 = mesh.first_hit(origins, dirs)
        hit = face >= 0
        x, n = mesh.point(face[hit], b1[hit], b2[hit])
        t1 = time.perf_counter()
        b = samples.exitance(x, n, epsilon, threads)
        t2 = time.perf_counter()
        vis = mesh.visibility(x, n, lighting)
        spec, exit_factor = _core.render_specular(x, n, tuple(map(float, camera.eye)), material.alpha_rad,
                                                  _lights(lighting), vis, material.eta, threads)
        radiance = np.empty((len(dirs), 3))
        radiance[:] = background
        radiance[hit] = exit_factor[:, None] * b + spec.reshape(-1, 3)
        image[rows.start:rows.stop] = radiance.reshape(len(rows), camera.width, spp, 3).mean(axis=2)
        t3 = time.perf_counter()
        timings["primary rays"] += t1 - t0
        timings["evaluation"] += t2 - t1
        timings["specular"] += t3 - t2
        step(f"rows {rows.start + 1}-{rows.stop} of {camera.height}")
    return Render(image, timings, samples.octree.n_nodes)
