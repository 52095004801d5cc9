"""
The whole pipeline for one subject: Subject -> Biophysics -> Optics -> Transport (per wavelength) ->
spectral reflectance, spectral and RGB diffusion profiles, fitted kernels, and the files of ``skinage profile``.

Public objects
--------------
- :func:`profile`: run it, returning a frozen :class:`ProfileResult`.
- :class:`ProfileResult`: every output, with :meth:`ProfileResult.to_dict` = the fields of ``profile.json``.
- :func:`write_profile`: ``profile.json``, ``reflectance.csv``, ``profile_rgb.csv`` and the plots.
- :func:`mci_text`: the same runs, with a planar DEJ, as an MCML input file (``skinage mci``).

Transport set-up ([IG15] section 5, SCIENCE.md section 8): a pencil beam normal to the surface, ambient
eta = 1 above and below, each layer with g = 0 and mu_s = mu_s' (SCIENCE.md section 2), the DEJ corrugated
as Eq. 1 of [IG15] when the model gives it a non-zero amplitude (``corrugated=False`` makes it planar).

Choices where the spec is silent:

- DEJ phases (phi_x, phi_y) are drawn once from ``numpy.random.default_rng(seed)``, uniform in [0, 2 pi)
  (SCIENCE.md section 6), and used at every wavelength: the spectrum is that of one patch.
- Every wavelength runs with the same ``seed`` (common random numbers): each wavelength stays an unbiased
  estimate, while the noise is correlated across wavelengths, which makes spectra smoother and
  differences between subjects or ages (same seed) more precise than independent streams would.
- Radial grid: ``N_RINGS`` rings of ``radius_max_mm / N_RINGS``; weight escaping beyond ``radius_max_mm``
  is kept apart as an overflow (see :mod:`skinage.profiles`). Depth grid: ``N_DEPTH_BINS`` bins over the
  whole stack, so no absorption falls below it.
- ``srgb_hex`` is the colour of the diffuse reflectance Rd(lambda) (specular excluded: renderers add the
  surface reflection with the Beckmann parameters in ``surface``).

References
----------
[IG15] Iglesias-Guitian, Aliaga, Jarabo & Gutierrez (2015) Comput. Graph. Forum 34(2), section 5, Eq. 1.
[WJZ95] Wang, Jacques & Zheng (1995) Comput. Methods Programs Biomed. 47:131 (MCML tallies).
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

import skinage
from skinage import transport
from skinage.biophysics import Biophysics, Overrides, biophysics
from skinage.colour import linear_srgb_to_hex, srgb_weights
from skinage.errors import SkinageValueError
from skinage.optics import DEFAULT_WAVELENGTHS, OpticalStack, optical_stack, parse_wavelengths
from skinage.profiles import (
    CHANNELS,
    BurleyFit,
    GaussianFit,
    RgbProfile,
    fit_burley,
    fit_six_gaussians,
    rgb_profile,
)
from skinage.subject import Subject

__all__ = ["DEFAULT_RADIUS_MAX_MM", "N_RINGS", "N_DEPTH_BINS", "ProfileResult", "mci_text", "profile", "write_profile"]

DEFAULT_RADIUS_MAX_MM = 10.0  # SCIENCE.md section 8: r_max >= 8-10 mm, the red tail is long
N_RINGS = 1000  # dr = 0.01 mm at the default r_max (SCIENCE.md section 8: 0.005-0.01 mm)
N_DEPTH_BINS = 2000  # 4 um bins over the 8 mm default stack: the 20 um stratum corneum gets 5
N_ANGLE_BINS = 1  # exit-angle tallies are not used here
AMBIENT_ETA = 1.0  # [IG15] section 5 / SCIENCE.md section 8: ambient n = 1 above and below


def _read_only(a: ArrayLike) -> NDArray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class ProfileResult:
    """
    Everything ``skinage profile`` computes for one subject; arrays are read-only.

    Attributes
    ----------
    subject, overrides, n_layers, corrugated
        The inputs (``corrugated`` as requested).
    biophysics
        The model's layer description (``Biophysics.to_dict()``).
    dej_amplitude_mm, dej_period_mm
        The model's DEJ peak amplitude and period, mm ([IG15] Eq. 1).
    dej_phase_rad
        (phi_x, phi_y) of the DEJ corrugation used in transport, rad (module notes); None when the DEJ
        was planar in transport (``corrugated=False``, the 3-layer model, or zero amplitude at 80).
    wavelength_nm
        (n_lambda,), nm.
    reflectance_diffuse, reflectance_diffuse_stderr
        Rd per wavelength (specular excluded) and its Monte Carlo standard error, dimensionless.
    reflectance_specular, transmittance_total, absorption_total
        Rsp, Tt (diffuse + unscattered) and A per wavelength, dimensionless.
    roulette_gain, roulette_gain_stderr, lost_weight
        The engine's energy bookkeeping per wavelength: Rsp + Rd + Tt + A = 1 + roulette_gain - lost_weight
        to rounding, and roulette_gain is zero in expectation (Russian roulette, [WJZ95] section 3.8).
    layer_names, layer_thickness_mm, absorption_per_layer
        Layer names, thicknesses (mm) and absorbed fraction per wavelength and layer (n_lambda, n_layers).
    depth_edges_mm, absorption_density_per_mm
        Depth bin edges (n_z + 1,) mm and absorption probability density A(lambda, z) (n_lambda, n_z), mm^-1.
    radius_edges_mm, profile_spectral_per_mm2, profile_overflow
        Ring edges (n_r + 1,) mm, ring-averaged Rd(lambda, r) (n_lambda, n_r) in mm^-2 and the diffuse
        reflectance beyond the last ring (n_lambda,).
    rgb
        The linear-sRGB profile (:class:`skinage.profiles.RgbProfile`).
    srgb_hex
        Display colour of Rd(lambda) under D65, gamma-encoded.
    gaussians, burley
        The six-Gaussian and Burley fits of ``rgb``.
    surface
        Beckmann roughness etc. (``Surface.to_dict()``).
    photons, seed, version
        Photons per wavelength, the seed, the skinage version.
    """

    subject: Subject
    overrides: Overrides | None
    n_layers: int
    corrugated: bool
    biophysics: dict
    dej_amplitude_mm: float
    dej_period_mm: float
    dej_phase_rad: tuple[float, float] | None
    wavelength_nm: NDArray
    reflectance_diffuse: NDArray
    reflectance_diffuse_stderr: NDArray
    reflectance_specular: NDArray
    transmittance_total: NDArray
    absorption_total: NDArray
    roulette_gain: NDArray
    roulette_gain_stderr: NDArray
    lost_weight: NDArray
    layer_names: tuple[str, ...]
    layer_thickness_mm: NDArray
    absorption_per_layer: NDArray
    depth_edges_mm: NDArray
    absorption_density_per_mm: NDArray
    radius_edges_mm: NDArray
    profile_spectral_per_mm2: NDArray
    profile_overflow: NDArray
    rgb: RgbProfile
    srgb_hex: str
    gaussians: GaussianFit
    burley: BurleyFit
    surface: dict
    photons: int
    seed: int
    version: str

    @property
    def radius_mm(self) -> NDArray:
        """Ring mid-radii (n_r,), mm."""
        return self.rgb.radius_mm

    @property
    def depth_mm(self) -> NDArray:
        """Depth bin centres (n_z,), mm."""
        return 0.5 * (self.depth_edges_mm[1:] + self.depth_edges_mm[:-1])

    def to_dict(self) -> dict:
        """
        The ``profile.json`` fields (issue 4): plain lists and numbers, units in the key names.

        Per-channel vectors are ordered as ``channels`` (r, g, b); ``weights_rgb`` is 6 x 3
        (Gaussian x channel). ``albedo_rgb`` = integral of 2 pi r R_c(r) dr to infinity: the tabulated rings
        plus ``albedo_rgb_beyond_radius_max`` (the overflow, which has no radial shape).
        """
        rgb = self.rgb.rgb_per_mm2
        return {
            "version": self.version,
            "subject": {
                **self.subject.to_dict(),
                "overrides": {} if self.overrides is None else self.overrides.given(),
                "n_layers": self.n_layers,
                "corrugated": self.corrugated,
            },
            "biophysics": self.biophysics,
            "dej": {
                "amplitude_mm": self.dej_amplitude_mm,
                "period_mm": self.dej_period_mm,
                "corrugated_in_transport": self.dej_phase_rad is not None,
                "phase_rad": None if self.dej_phase_rad is None else list(self.dej_phase_rad),
            },
            "photons": self.photons,
            "seed": self.seed,
            "channels": list(CHANNELS),
            "wavelength_nm": self.wavelength_nm.tolist(),
            "reflectance_diffuse": self.reflectance_diffuse.tolist(),
            "reflectance_diffuse_stderr": self.reflectance_diffuse_stderr.tolist(),
            "reflectance_specular": self.reflectance_specular.tolist(),
            "transmittance_total": self.transmittance_total.tolist(),
            "absorption_total": self.absorption_total.tolist(),
            "energy": {
                "roulette_gain": self.roulette_gain.tolist(),
                "roulette_gain_stderr": self.roulette_gain_stderr.tolist(),
                "lost_weight": self.lost_weight.tolist(),
            },
            "absorption_per_layer": {
                "layers": list(self.layer_names),
                "thickness_mm": self.layer_thickness_mm.tolist(),
                "fraction": self.absorption_per_layer.tolist(),
            },
            "absorption_density_per_mm": {
                "depth_mm": self.depth_mm.tolist(),
                "density": self.absorption_density_per_mm.tolist(),
            },
            "radius_mm": self.radius_mm.tolist(),
            "radius_edges_mm": self.radius_edges_mm.tolist(),
            "profile_spectral_per_mm2": self.profile_spectral_per_mm2.tolist(),
            "profile_spectral_beyond_radius_max": self.profile_overflow.tolist(),
            "profile_rgb_per_mm2": {c: rgb[:, i].tolist() for i, c in enumerate(CHANNELS)},
            "albedo_rgb": self.rgb.albedo_rgb.tolist(),
            "albedo_rgb_beyond_radius_max": self.rgb.overflow_rgb.tolist(),
            "srgb_hex": self.srgb_hex,
            "gaussians": {
                "variance_mm2": self.gaussians.variance_mm2.tolist(),
                "weights_rgb": self.gaussians.weights_rgb.tolist(),
                "fit_error": self.gaussians.fit_error.tolist(),
            },
            "burley": {
                "albedo_rgb": self.burley.albedo_rgb.tolist(),
                "d_mm": self.burley.d_mm.tolist(),
                "fit_error": self.burley.fit_error.tolist(),
            },
            "surface": self.surface,
        }


def _dej_phases(seed: int) -> tuple[float, float]:
    """(phi_x, phi_y) uniform in [0, 2 pi), SCIENCE.md section 6, fixed by the seed (module notes)."""
    phi = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, size=2)
    return float(phi[0]), float(phi[1])


def _transport_stack(optics: OpticalStack, i: int, corrugation: transport.Corrugation | None) -> transport.Stack:
    """The engine's stack at wavelength index ``i``: g = 0, mu_s = mu_s' (SCIENCE.md section 2)."""
    layers = tuple(
        transport.Layer(
            mu_a_per_mm=float(layer.mu_a_per_mm[i]),
            mu_s_per_mm=float(layer.mu_s_reduced_per_mm[i]),
            g=0.0,
            eta=layer.eta,
            thickness_mm=layer.thickness_mm,
        )
        for layer in optics.layers
    )
    interfaces = None
    if corrugation is not None:
        interfaces = tuple(
            corrugation if k == optics.dej_interface_index else None for k in range(len(layers) - 1)
        )
    return transport.Stack(layers, eta_above=AMBIENT_ETA, eta_below=AMBIENT_ETA, interfaces=interfaces)


def _corrugation(optics: OpticalStack, corrugated: bool, seed: int) -> transport.Corrugation | None:
    """The DEJ surface of [IG15] Eq. 1, or None when planar (flag off, no DEJ, or zero amplitude)."""
    if not corrugated or optics.dej_interface_index is None or optics.dej.amplitude_mm <= 0.0:
        return None
    phase_x, phase_y = _dej_phases(seed)
    return transport.Corrugation(
        amplitude_mm=optics.dej.amplitude_mm,
        period_x_mm=optics.dej.period_mm,
        period_y_mm=optics.dej.period_mm,
        phase_x=phase_x,
        phase_y=phase_y,
    )


def _check_run_inputs(photons: int, radius_max_mm: float, seed: int, threads: int | None) -> None:
    """Check the run flags before any photon is traced (the engine checks them again)."""
    if isinstance(photons, bool) or not isinstance(photons, (int, np.integer)) or photons < 1:
        raise SkinageValueError("photons", photons, "an integer >= 1 (photons per wavelength)")
    if not isinstance(radius_max_mm, (int, float, np.number)) or not 0.0 < radius_max_mm <= 1000.0:
        raise SkinageValueError("radius_max_mm", radius_max_mm, "(0, 1000] mm")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**64:
        raise SkinageValueError("seed", seed, "a whole number in [0, 2^64)")
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1):
        raise SkinageValueError("threads", threads, "an integer >= 1, or None for all cores")


def _progress_bar(disable: bool) -> Progress:
    stderr = Console(stderr=True)
    return Progress(
        TextColumn("[bold]transport[/] {task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeRemainingColumn(),
        console=stderr,
        transient=True,  # gone when done or failed: the summary or the one-line error stays
        disable=disable or not stderr.is_terminal,  # piped stderr gets no bar (it would leave a blank line)
    )


def profile(
    subject: Subject,
    overrides: Overrides | None = None,
    n_layers: int = 5,
    wavelength_nm: ArrayLike | str = DEFAULT_WAVELENGTHS,
    photons: int = 100_000,
    seed: int = 1,
    threads: int | None = None,
    radius_max_mm: float = DEFAULT_RADIUS_MAX_MM,
    corrugated: bool = True,
    progress: bool = True,
) -> ProfileResult:
    """
    Run one subject through the model and the transport engine at each wavelength.

    Parameters
    ----------
    subject
        The person and body site.
    overrides
        Age-30 baseline overrides (melanin, blood, ...); None for the model's values.
    n_layers
        5 (the full model) or 3 (the simplified model of [IG15] Fig. 15).
    wavelength_nm
        Wavelengths in nm, or a spec for :func:`skinage.optics.parse_wavelengths` (``'400:700:10'``,
        the default: [IG15] section 5).
    photons
        Photon packets per wavelength.
    seed
        Random seed in [0, 2^64): the same seed gives the same result at any thread count.
    threads
        Worker threads for the engine; None for all cores.
    radius_max_mm
        Outer radius of the tabulated profile, mm; light escaping further is the overflow.
    corrugated
        Corrugated DEJ ([IG15] Eq. 1) if True, planar if False.
    progress
        Show a progress bar over wavelengths on stderr.

    Returns
    -------
    ProfileResult

    Raises
    ------
    SkinageValueError
        For bad input (from here, the model or the engine), naming the parameter and its accepted range.
    KeyboardInterrupt
        If interrupted; nothing partial is returned (a colour needs every wavelength).

    References
    ----------
    [IG15] section 5; SCIENCE.md sections 2, 6, 8.
    """
    _check_run_inputs(photons, radius_max_mm, seed, threads)
    wl = _wavelengths(wavelength_nm)
    srgb_weights(wl)  # checks the grid for the colour step before any photon is traced
    bio: Biophysics = biophysics(subject, overrides, n_layers)
    optics = optical_stack(bio, wl)
    corrugation = _corrugation(optics, corrugated, seed)
    grid = _grid(optics, radius_max_mm)
    runs = _run_wavelengths(optics, corrugation, progress, photons=photons, seed=seed, threads=threads, grid=grid)
    inputs = dict(subject=subject, overrides=overrides, n_layers=n_layers, corrugated=corrugated)
    inputs.update(photons=photons, seed=seed)
    return _assemble(inputs, bio, optics, corrugation, grid, runs)


def mci_text(
    subject: Subject,
    overrides: Overrides | None = None,
    n_layers: int = 5,
    wavelength_nm: ArrayLike | str = DEFAULT_WAVELENGTHS,
    photons: int = 100_000,
    radius_max_mm: float = DEFAULT_RADIUS_MAX_MM,
    depth_bins: int = N_DEPTH_BINS,
    name: str = "skin",
) -> str:
    """
    The subject's runs of :func:`profile` as an MCML 1.2 input file, for MCML or ``skinage mcml``.

    One run per wavelength, written to ``{name}_{wavelength}nm.mco``, with the profile's stack (g = 0,
    mu_s = mu_s', ambient eta = 1; module notes) and grid, and the DEJ planar: MCML has no corrugated
    interface, so these runs are those of ``profile(..., corrugated=False)``.

    Parameters
    ----------
    subject, overrides, n_layers, wavelength_nm, photons, radius_max_mm
        As for :func:`profile`.
    depth_bins
        Depth bins over the whole stack, in [1, 2000]; the profile's 2000 by default. MCML writes its
        A(r, z) array whole, N_RINGS x depth_bins values per run (about 30 MB of text at 2000).
    name
        Stem of the output file names.

    Returns
    -------
    str
        The file's text (MCML units, cm and cm^-1), with the subject in its header comment.

    Raises
    ------
    SkinageValueError
        For bad input, naming the parameter and its accepted range.

    References
    ----------
    [WJ92] Wang & Jacques (1992), the MCML manual, ch. 9.1; see :func:`skinage.transport.mci_text`.
    """
    _check_run_inputs(photons, radius_max_mm, seed=1, threads=None)
    if isinstance(depth_bins, bool) or not isinstance(depth_bins, (int, np.integer)) or not 1 <= depth_bins <= N_DEPTH_BINS:
        raise SkinageValueError("depth_bins", depth_bins, f"an integer in [1, {N_DEPTH_BINS}]")
    optics = optical_stack(biophysics(subject, overrides, n_layers), _wavelengths(wavelength_nm))
    stacks = {f"{name}_{wl:g}nm.mco": _transport_stack(optics, i, None) for i, wl in enumerate(optics.wavelength_nm)}
    described = f"{subject}" + ("" if overrides is None else f", overrides {overrides}") + f", {n_layers} layers"
    comment = (
        f"skinage {skinage.__version__}: {described}\n"
        "one run per wavelength; g = 0 and mu_s = mu_s' (SCIENCE.md section 2); the DEJ planar (MCML has no corrugation)"
    )
    return transport.mci_text(stacks, photons, _grid(optics, radius_max_mm, int(depth_bins)), comment)


def _wavelengths(wavelength_nm: ArrayLike | str) -> NDArray:
    """Wavelengths in nm from a spec such as ``'400:700:10'`` or an array."""
    return parse_wavelengths(wavelength_nm) if isinstance(wavelength_nm, str) else np.asarray(wavelength_nm, float)


def _grid(optics: OpticalStack, radius_max_mm: float, depth_bins: int = N_DEPTH_BINS) -> transport.Grid:
    """The profile's tally grid (module notes): N_RINGS rings to radius_max_mm, depth_bins over the whole stack."""
    total_depth_mm = sum(layer.thickness_mm for layer in optics.layers)
    return transport.Grid(
        dz_mm=total_depth_mm / depth_bins, nz=depth_bins, dr_mm=radius_max_mm / N_RINGS, nr=N_RINGS, na=N_ANGLE_BINS
    )


def _run_wavelengths(optics: OpticalStack, corrugation, progress: bool, **engine_args) -> list:
    """One engine run per wavelength (``engine_args`` go to ``transport.run``), behind a progress bar."""
    runs = []
    with _progress_bar(disable=not progress) as bar:
        task = bar.add_task("", total=optics.wavelength_nm.size)
        for i, wl in enumerate(optics.wavelength_nm):
            bar.update(task, description=f"{wl:g} nm")
            stack = _transport_stack(optics, i, corrugation)
            run = transport.run(stack, **engine_args)
            if not run.complete:  # Ctrl-C: the engine hands back the finished batches; a colour needs all
                raise KeyboardInterrupt
            runs.append(run)
            bar.advance(task)
    return runs


def _assemble(inputs: dict, bio: Biophysics, optics: OpticalStack, corrugation, grid, runs: list) -> ProfileResult:
    """Stack the per-wavelength runs and derive colour and fits; ``inputs`` are the caller's arguments."""
    wl = optics.wavelength_nm
    radius_edges = grid.dr_mm * np.arange(grid.nr + 1)
    spectral = np.stack([r.rd_r_per_mm2 for r in runs])
    overflow = np.array([r.rd_r_overflow for r in runs])
    rgb = rgb_profile(wl, spectral, overflow, radius_edges)
    try:
        gaussians, burley = fit_six_gaussians(rgb), fit_burley(rgb)
    except SkinageValueError as err:  # no light in a channel's rings: too few photons for the fits
        if err.parameter != "profile":
            raise
        raise SkinageValueError(
            "photons", inputs["photons"], "enough photons that light leaves within radius_max_mm in every channel"
        ) from None
    return ProfileResult(
        **inputs,
        biophysics=bio.to_dict(),
        dej_amplitude_mm=float(optics.dej.amplitude_mm),
        dej_period_mm=float(optics.dej.period_mm),
        dej_phase_rad=None if corrugation is None else (corrugation.phase_x, corrugation.phase_y),
        wavelength_nm=_read_only(wl),
        reflectance_diffuse=_read_only([r.r_diffuse for r in runs]),
        reflectance_diffuse_stderr=_read_only([r.r_diffuse_stderr for r in runs]),
        reflectance_specular=_read_only([r.r_specular for r in runs]),
        transmittance_total=_read_only([r.t_total for r in runs]),
        absorption_total=_read_only([r.a_total for r in runs]),
        roulette_gain=_read_only([r.roulette_gain for r in runs]),
        roulette_gain_stderr=_read_only([r.roulette_gain_stderr for r in runs]),
        lost_weight=_read_only([r.lost_weight for r in runs]),
        layer_names=tuple(layer.name for layer in optics.layers),
        layer_thickness_mm=_read_only([layer.thickness_mm for layer in optics.layers]),
        absorption_per_layer=_read_only([r.a_layer for r in runs]),
        depth_edges_mm=_read_only(grid.dz_mm * np.arange(grid.nz + 1)),
        absorption_density_per_mm=_read_only([r.a_z_per_mm for r in runs]),
        radius_edges_mm=_read_only(radius_edges),
        profile_spectral_per_mm2=_read_only(spectral),
        profile_overflow=_read_only(overflow),
        rgb=rgb,
        srgb_hex=linear_srgb_to_hex(rgb.albedo_rgb),
        gaussians=gaussians,
        burley=burley,
        surface=bio.surface.to_dict(),
        version=skinage.__version__,
    )


def check_out_dir(out_dir: str | Path) -> Path:
    """
    Check, without creating anything, that ``out_dir`` is a folder or can be created as one.

    The CLI calls it before tracing so that a bad ``--out`` fails at once; :func:`write_profile` calls it too.

    Parameters
    ----------
    out_dir
        Folder path.

    Returns
    -------
    pathlib.Path
        The folder path.

    Raises
    ------
    SkinageValueError
        If ``out_dir``, or the nearest of its existing parents, is not a folder.
    """
    out = Path(out_dir)
    existing = next((p for p in (out, *out.parents) if p.exists()), None)
    if existing is not None and not existing.is_dir():
        raise SkinageValueError("out", str(out), "a folder (created if missing)")
    return out


def write_profile(result: ProfileResult, out_dir: str | Path, plots: bool = True) -> list[Path]:
    """
    Write ``profile.json``, ``reflectance.csv``, ``profile_rgb.csv`` and (``plots``) the PNG figures.

    Parameters
    ----------
    result
        What :func:`profile` returned.
    out_dir
        Folder, created if missing; existing files of the same names are replaced.
    plots
        Also draw the figures of :func:`skinage.plots.profile_figures`.

    Returns
    -------
    list of pathlib.Path
        The files written.

    Raises
    ------
    SkinageValueError
        If ``out_dir`` exists and is not a folder, or cannot be created.
    """
    out = check_out_dir(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise SkinageValueError("out", str(out), f"a folder that can be created ({err.strerror})") from None
    written = [out / "profile.json", out / "reflectance.csv", out / "profile_rgb.csv"]
    written[0].write_text(json.dumps(result.to_dict(), allow_nan=False) + "\n")
    _write_csv(
        written[1],
        ["wavelength_nm", "reflectance_diffuse", "reflectance_diffuse_stderr", "reflectance_specular",
         "transmittance_total", "absorption_total"],
        np.column_stack([result.wavelength_nm, result.reflectance_diffuse, result.reflectance_diffuse_stderr,
                         result.reflectance_specular, result.transmittance_total, result.absorption_total]),
    )
    _write_csv(
        written[2],
        ["radius_mm", "r_per_mm2", "g_per_mm2", "b_per_mm2"],
        np.column_stack([result.radius_mm, result.rgb.rgb_per_mm2]),
    )
    if plots:
        from skinage.plots import profile_figures  # matplotlib only when drawing

        written += profile_figures(result, out)
    return written


def _write_csv(path: Path, header: list[str], rows: NDArray) -> None:
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows([f"{v:.10g}" for v in row] for row in rows)
