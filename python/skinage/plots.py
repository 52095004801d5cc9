"""
Figures of a profile run, as a researcher would draw them (matplotlib, Agg; no display needed).

Public objects
--------------
- :func:`profile_figures`: the four PNGs of ``skinage profile`` (written by
  :func:`skinage.exports.write_profile`):
  ``profile.png`` RGB and selected spectral profiles on a log radial axis ([IG15] Fig. 9 middle),
  ``reflectance.png`` the spectral diffuse reflectance ([IG15] Fig. 9 right),
  ``absorption_depth.png`` the absorption probability density against depth at 550 nm ([IG15] Fig. 4 left),
  ``fits.png`` the six-Gaussian and Burley fits against the tabulated profile, per channel.
- :func:`compare_figure`: several subjects (e.g. ages) overlaid, with a strip of their sRGB swatches
  ([IG15] Figs. 9 and 10 layout).

Profiles are drawn on log-log axes; values <= 0 (G and B can dip below zero in the deep-red tail, outside
the sRGB gamut) cannot be drawn on a log axis and are left out of the line, not clipped.

References
----------
[IG15] Iglesias-Guitian et al. (2015) Comput. Graph. Forum 34(2), Figs. 4, 9, 10.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle
from matplotlib.ticker import LogLocator, NullLocator

if TYPE_CHECKING:
    from skinage.results import ProfileResult

__all__ = ["SPECTRAL_PROFILE_NM", "compare_figure", "fit_figure", "profile_figures"]

SPECTRAL_PROFILE_NM = (450.0, 550.0, 650.0)  # spectral profiles drawn beside the RGB ones
ABSORPTION_DEPTH_NM = 550.0  # [IG15] Fig. 4 left
CHANNEL_COLOURS = {"r": "tab:red", "g": "tab:green", "b": "tab:blue"}
AGE_LINESTYLES = ("-", "--", ":", "-.")
SPECTRAL_LINESTYLES = (":", "--", "-.")
DPI = 130


def _positive(values: np.ndarray) -> np.ndarray:
    """Values for a log axis: non-positive ones become NaN (a gap in the line)."""
    values = np.asarray(values, dtype=float)
    return np.where(values > 0, values, np.nan)


def _log_ylim(ax, *curves: np.ndarray) -> None:
    """
    Eight decades below the highest tabulated value: fitted kernels fall off far faster than the data.
    With no positive value at all (a channel wholly outside the sRGB gamut, as R is for a 550 nm-only
    spectrum), the axis stays linear and says so.
    """
    positive = [c[np.asarray(c) > 0] for c in curves]
    if not any(p.size for p in positive):
        ax.set_yscale("linear")
        ax.text(0.5, 0.5, "no positive values\n(outside the sRGB gamut)", ha="center", va="center",
                transform=ax.transAxes, fontsize=8, color="0.4")
        return
    top = max(float(p.max()) for p in positive if p.size)
    ax.set_ylim(top * 1e-8, top * 3)


def _nearest_index(wavelength_nm: np.ndarray, target_nm: float) -> int:
    return int(np.argmin(np.abs(wavelength_nm - target_nm)))


def _draw_rgb_profiles(ax, result: ProfileResult, linestyle: str = "-", label_suffix: str = "") -> None:
    for i, channel in enumerate("rgb"):
        ax.plot(
            result.radius_mm,
            _positive(result.rgb.rgb_per_mm2[:, i]),
            color=CHANNEL_COLOURS[channel],
            linestyle=linestyle,
            label=f"{channel.upper()}{label_suffix}",
        )
    ax.set(xscale="log", yscale="log", xlabel="radius r (mm)", ylabel="R(r) (mm$^{-2}$)")


def _profile_axes(result: ProfileResult) -> Figure:
    fig = Figure(figsize=(6.4, 4.6), layout="constrained")
    ax = fig.add_subplot()
    _draw_rgb_profiles(ax, result)
    wanted = sorted({_nearest_index(result.wavelength_nm, nm) for nm in SPECTRAL_PROFILE_NM})
    for k, i in enumerate(wanted):
        ax.plot(
            result.radius_mm,
            _positive(result.profile_spectral_per_mm2[i]),
            color="0.25",
            linestyle=SPECTRAL_LINESTYLES[k % len(SPECTRAL_LINESTYLES)],
            linewidth=1.0,
            label=f"{result.wavelength_nm[i]:g} nm",
        )
    _log_ylim(ax, result.rgb.rgb_per_mm2, result.profile_spectral_per_mm2[wanted])
    ax.set_title(f"Diffusion profiles, {_subject_label(result)}", fontsize=10)
    ax.legend(fontsize=8, ncols=2)
    return fig


def _reflectance_axes(result: ProfileResult) -> Figure:
    fig = Figure(figsize=(6.4, 4.2), layout="constrained")
    ax = fig.add_subplot()
    wl, rd, se = result.wavelength_nm, result.reflectance_diffuse, result.reflectance_diffuse_stderr
    ax.fill_between(wl, rd - 2 * se, rd + 2 * se, color="tab:orange", alpha=0.3, linewidth=0, label="±2 s.e.")
    ax.plot(wl, rd, color="tab:orange", marker=".", label="diffuse $R_d$ (specular excluded)")
    ax.set(xlabel="wavelength (nm)", ylabel="reflectance", ylim=(0, max(0.05, 1.15 * float(np.max(rd)))))
    ax.set_title(f"Spectral reflectance, {_subject_label(result)}", fontsize=10)
    ax.add_patch(Rectangle((0.02, 0.80), 0.1, 0.15, transform=ax.transAxes, color=result.srgb_hex, ec="0.3"))
    ax.text(0.14, 0.87, result.srgb_hex, transform=ax.transAxes, va="center", fontsize=8)
    ax.legend(fontsize=8, loc="lower right")
    return fig


def _absorption_axes(result: ProfileResult) -> Figure:
    fig = Figure(figsize=(6.4, 4.2), layout="constrained")
    ax = fig.add_subplot()
    i = _nearest_index(result.wavelength_nm, ABSORPTION_DEPTH_NM)
    ax.plot(result.depth_mm, _positive(result.absorption_density_per_mm[i]), color="k", linewidth=1.0)
    bottoms = np.cumsum(result.layer_thickness_mm)
    tops = np.maximum(bottoms - result.layer_thickness_mm, result.depth_mm[0])
    for top, bottom, name in zip(tops, bottoms, result.layer_names):
        ax.axvline(bottom, color="0.6", linewidth=0.7)
        label_z = np.sqrt(top * bottom)  # the middle of the layer on the log axis
        ax.text(label_z, 0.02, name, rotation=90, ha="center", va="bottom", fontsize=7, color="0.35",
                transform=ax.get_xaxis_transform())
    ax.set(xscale="log", yscale="log", xlabel="depth z (mm)", ylabel="absorption density A(z) (mm$^{-1}$)")
    ax.set_title(f"Absorption vs depth at {result.wavelength_nm[i]:g} nm, {_subject_label(result)}", fontsize=10)
    return fig


def _fits_axes(result: ProfileResult) -> Figure:
    fig = Figure(figsize=(11, 6.4), layout="constrained")
    axes = fig.subplots(2, 3, sharex=True)
    r = result.radius_mm
    edges = result.radius_edges_mm
    dr = np.diff(edges)
    fitted = {
        "6 Gaussians": (result.gaussians, "k", "-"),
        "Burley": (result.burley, "tab:purple", "--"),
    }
    for c, channel in enumerate("rgb"):
        top, bottom = axes[0, c], axes[1, c]
        tabulated = result.rgb.rgb_per_mm2[:, c]
        top.plot(r, _positive(tabulated), color=CHANNEL_COLOURS[channel], linewidth=2.5, alpha=0.5, label="Monte Carlo")
        bottom.plot(r, result.rgb.ring_fraction_rgb[:, c] / dr, color=CHANNEL_COLOURS[channel], linewidth=2.5,
                    alpha=0.5, label="Monte Carlo")
        for name, (fit, colour, style) in fitted.items():
            label = f"{name} (err {fit.fit_error[c]:.3f})"
            point = _positive(fit.profile_per_mm2(r)[:, c])
            top.plot(r, point, color=colour, linestyle=style, linewidth=1, label=label)
            bottom.plot(r, fit.ring_fraction_rgb(edges)[:, c] / dr, color=colour, linestyle=style, linewidth=1,
                        label=label)
        top.set(xscale="log", yscale="log", title=f"channel {channel.upper()}", ylabel="R(r) (mm$^{-2}$)")
        _log_ylim(top, tabulated)
        bottom.set(xscale="log", xlabel="radius r (mm)", ylabel="2πr R(r) (mm$^{-1}$), the fitted quantity")
        top.legend(fontsize=7)
    fig.suptitle(f"Kernel fits, {_subject_label(result)}", fontsize=10)
    return fig


def _subject_label(result: ProfileResult) -> str:
    s = result.subject
    return f"{s.sex} {s.site}, type {s.skin_type}, age {s.age_years:g}, ξ={s.xi:g} ({result.n_layers} layers)"


def _save(fig: Figure, path: Path) -> Path:
    """Write ``fig`` as PNG, with sparse minor ticks on its log axes (below)."""
    for ax in fig.axes:
        _sparse_log_ticks(ax)
    fig.savefig(path, dpi=DPI)
    return path


def _sparse_log_ticks(ax) -> None:
    """
    Minor ticks at 2 and 5 on a log x axis (radius, depth: a few decades) and none on a log y axis
    (up to eight decades, where eight unlabelled ticks per decade are clutter). Each tick also costs
    layout time: the six-panel fits figure drew in 5.7 s with matplotlib's default minor ticks and in
    2.8 s with these (2-core 2 GHz Xeon).
    """
    if ax.get_xscale() == "log":
        ax.xaxis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
    if ax.get_yscale() == "log":
        ax.yaxis.set_minor_locator(NullLocator())


def profile_figures(result: ProfileResult, out_dir: str | Path) -> list[Path]:
    """
    Draw the four figures of one profile run into ``out_dir``.

    Parameters
    ----------
    result
        A :class:`skinage.results.ProfileResult`.
    out_dir
        Existing folder.

    Returns
    -------
    list of pathlib.Path
        ``profile.png``, ``reflectance.png``, ``absorption_depth.png``, ``fits.png``.

    References
    ----------
    [IG15] Fig. 4 left, Fig. 9 middle and right.
    """
    out = Path(out_dir)
    return [
        _save(_profile_axes(result), out / "profile.png"),
        _save(_reflectance_axes(result), out / "reflectance.png"),
        _save(_absorption_axes(result), out / "absorption_depth.png"),
        _save(_fits_axes(result), out / "fits.png"),
    ]


def compare_figure(results: Sequence[ProfileResult], labels: Sequence[str], path: str | Path) -> Path:
    """
    Overlay several runs: RGB profiles, diffuse reflectance spectra, and a strip of sRGB swatches.

    Parameters
    ----------
    results
        The runs, e.g. one subject at ages 30 and 80.
    labels
        One label per run (e.g. ``'age 30'``).
    path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        ``path``.

    References
    ----------
    [IG15] Figs. 9 and 10 (patch, scattering profiles, spectral reflectance per age).
    """
    fig = Figure(figsize=(11, 6.0), layout="constrained")
    grid = fig.add_gridspec(2, 2, height_ratios=(3, 1.3))
    ax_profile, ax_spectrum = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    ax_swatch = fig.add_subplot(grid[1, :])
    for k, (result, label) in enumerate(zip(results, labels)):
        style = AGE_LINESTYLES[k % len(AGE_LINESTYLES)]
        _draw_rgb_profiles(ax_profile, result, linestyle=style, label_suffix=f", {label}")
        ax_spectrum.plot(result.wavelength_nm, result.reflectance_diffuse, color="k", linestyle=style, label=label)
        ax_swatch.add_patch(Rectangle((k, 0), 0.9, 1, color=result.srgb_hex, ec="0.3"))
        ax_swatch.text(k + 0.45, -0.12, f"{label}\n{result.srgb_hex}", ha="center", va="top", fontsize=9)
    _log_ylim(ax_profile, *(result.rgb.rgb_per_mm2 for result in results))
    ax_profile.set_title("RGB diffusion profiles", fontsize=10)
    ax_profile.legend(fontsize=7, ncols=len(results))
    ax_spectrum.set(xlabel="wavelength (nm)", ylabel="diffuse reflectance $R_d$ (specular excluded)", ylim=(0, None))
    ax_spectrum.set_title("Spectral reflectance", fontsize=10)
    ax_spectrum.legend(fontsize=8)
    ax_swatch.set(xlim=(-0.05, len(results)), ylim=(-0.6, 1.0), aspect="equal")
    ax_swatch.axis("off")
    s = results[0].subject
    fig.suptitle(f"{s.sex} {s.site}, type {s.skin_type}: " + " vs ".join(labels), fontsize=11)
    return _save(fig, Path(path))


def fit_figure(result, path: str | Path) -> Path:
    """
    A spectrum fit (:class:`skinage.fit.FitResult` of kind "spectrum"): the measured and fitted
    reflectance against wavelength, the fitted parameters with their standard deviations in the
    legend, and the residuals below.
    """
    fig = Figure(figsize=(6.4, 5.2))
    top, bottom = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    label = ", ".join(
        f"{name} {result.values[name]:.4g}" + ("" if result.stderr.get(name) is None else f" ± {result.stderr[name]:.2g}")
        for name in result.free
    )
    top.errorbar(result.wavelength_nm, result.measured, yerr=result.measured_sd, fmt="o", ms=3, color="black",
                 elinewidth=0.8, label="measured" + ("" if result.measured_sd is None else " ± SD"))
    top.plot(result.wavelength_nm, result.fitted, "-", color="tab:red", label=f"model: {label}")
    top.set_ylabel("reflectance")
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    bottom.axhline(0.0, color="grey", lw=0.8)
    bottom.plot(result.wavelength_nm, result.fitted - result.measured, "-o", ms=2, color="tab:red")
    bottom.set_xlabel("wavelength (nm)")
    bottom.set_ylabel("model − measured")
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    return _save(fig, Path(path))
