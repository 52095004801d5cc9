"""``skinage describe`` and ``skinage optics``, and the subject options every command shares.

Other commands reuse the subject options: declare the parameters with the ``*Option`` aliases below
(defaults from ``DEFAULT_SUBJECT``) and call :func:`subject_from_options` with them.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from skinage import spectra
from skinage.biophysics import Biophysics, Overrides, biophysics
from skinage.cli.app import app
from skinage.errors import SkinageValueError
from skinage.optics import DEFAULT_WAVELENGTHS, OpticalStack, fibre_bins_um, optical_stack, parse_wavelengths
from skinage.subject import AGE_RANGE_YEARS, SEXES, SITES, SKIN_TYPES, Subject

__all__ = [
    "AgeOption",
    "BloodFractionPdOption",
    "BloodFractionRdOption",
    "DEFAULT_SUBJECT",
    "LayersOption",
    "MelaninFractionOption",
    "SetOption",
    "SexOption",
    "SiteOption",
    "SkinTypeOption",
    "XiOption",
    "subject_from_options",
]

DEFAULT_SUBJECT = Subject()
PANEL = "Subject"
LAYER_LABELS = {"stratum_corneum": "SC", "living_epidermis": "LE", "papillary_dermis": "PD", "reticular_dermis": "RD",
                "hypodermis": "HD", "epidermis": "epidermis", "dermis": "dermis"}

AgeOption = Annotated[
    float,
    typer.Option("--age", help=f"Age in years, {AGE_RANGE_YEARS[0]:g}-{AGE_RANGE_YEARS[1]:g} (age-30 values hold below 30).",
                 rich_help_panel=PANEL),
]
SexOption = Annotated[str, typer.Option("--sex", help=" | ".join(SEXES), rich_help_panel=PANEL)]
SkinTypeOption = Annotated[str, typer.Option("--skin-type", help="Fitzpatrick type: " + " | ".join(SKIN_TYPES), rich_help_panel=PANEL)]
SiteOption = Annotated[str, typer.Option("--site", help=" | ".join(SITES), rich_help_panel=PANEL)]
XiOption = Annotated[
    float, typer.Option("--xi", help="Exposure to external aging agents, 0-1 (Eq. 4; 0 = none).", rich_help_panel=PANEL)
]
MelaninFractionOption = Annotated[
    float | None,
    typer.Option("--melanin-fraction", help="Age-30 melanosome volume fraction in the living epidermis, 0-1 "
                 "(default: by skin type and site).", rich_help_panel=PANEL),
]
BloodFractionPdOption = Annotated[
    float | None,
    typer.Option("--blood-fraction-pd", help="Age-30 blood volume fraction in the papillary dermis, 0-1 (default: by site).",
                 rich_help_panel=PANEL),
]
BloodFractionRdOption = Annotated[
    float | None,
    typer.Option("--blood-fraction-rd", help="Age-30 blood volume fraction in the reticular dermis, 0-1 (default: by site).",
                 rich_help_panel=PANEL),
]
LayersOption = Annotated[
    int, typer.Option("--layers", help="5 (SC, LE, PD, RD, HD) or 3 (the simplified model of section 6.1).",
                      rich_help_panel=PANEL)
]
SetOption = Annotated[
    list[str] | None,
    typer.Option("--set", metavar="NAME=VALUE", help="Override any age-30 baseline value (repeatable), e.g. "
                 "--set thickness_hd_mm=3; names as in 'describe --json' under 'baseline' and docs/model.md.",
                 rich_help_panel=PANEL),
]


def subject_from_options(
    age: float,
    sex: str,
    skin_type: str,
    site: str,
    xi: float,
    melanin_fraction: float | None = None,
    blood_fraction_pd: float | None = None,
    blood_fraction_rd: float | None = None,
    layers: int = 5,
    set_values: list[str] | None = None,
) -> tuple[Subject, Overrides, int]:
    """
    The model inputs from the shared subject options.

    Parameters
    ----------
    age, sex, skin_type, site, xi
        See :class:`skinage.subject.Subject`.
    melanin_fraction, blood_fraction_pd, blood_fraction_rd
        Age-30 overrides (volume fractions), None for the model default.
    layers
        5 or 3 (checked by :func:`skinage.biophysics.biophysics`).
    set_values
        ``NAME=VALUE`` overrides of any :class:`skinage.biophysics.Baseline` field.

    Returns
    -------
    tuple
        (Subject, Overrides, n_layers), the first two validated.

    Raises
    ------
    SkinageValueError
        On any invalid value, a malformed ``NAME=VALUE``, an unknown name, or a name given twice.
    """
    subject = Subject(age_years=age, sex=sex, skin_type=skin_type, site=site, xi=xi)
    flags = {"melanin_fraction": melanin_fraction, "blood_fraction_pd": blood_fraction_pd,
             "blood_fraction_rd": blood_fraction_rd}
    values = {name: value for name, value in flags.items() if value is not None}
    for item in set_values or []:
        name, sep, text = item.partition("=")
        try:
            value = float(text)
        except ValueError:
            value = None
        if not sep or value is None:
            raise SkinageValueError("set", item, "NAME=VALUE with a number VALUE")
        if name in values:
            raise SkinageValueError("set", item, f"each name once ({name} is already given)")
        values[name] = value
    return subject, Overrides.from_mapping(values), layers


def _model(age, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values):
    subject, overrides, n_layers = subject_from_options(
        age, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values
    )
    return biophysics(subject, overrides, n_layers)


@app.command()
def describe(
    age: AgeOption = DEFAULT_SUBJECT.age_years,
    sex: SexOption = DEFAULT_SUBJECT.sex,
    skin_type: SkinTypeOption = DEFAULT_SUBJECT.skin_type,
    site: SiteOption = DEFAULT_SUBJECT.site,
    xi: XiOption = DEFAULT_SUBJECT.xi,
    melanin_fraction: MelaninFractionOption = None,
    blood_fraction_pd: BloodFractionPdOption = None,
    blood_fraction_rd: BloodFractionRdOption = None,
    layers: LayersOption = 5,
    set_values: SetOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the full description as JSON.")] = False,
) -> None:
    """Biophysics of a skin patch at the subject's age: layers, chromophores, DEJ, collagen, surface."""
    bio = _model(age, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values)
    if as_json:
        typer.echo(json.dumps(bio.to_dict(), indent=2))
    else:
        _print_biophysics(bio)


@app.command()
def optics(
    age: AgeOption = DEFAULT_SUBJECT.age_years,
    sex: SexOption = DEFAULT_SUBJECT.sex,
    skin_type: SkinTypeOption = DEFAULT_SUBJECT.skin_type,
    site: SiteOption = DEFAULT_SUBJECT.site,
    xi: XiOption = DEFAULT_SUBJECT.xi,
    melanin_fraction: MelaninFractionOption = None,
    blood_fraction_pd: BloodFractionPdOption = None,
    blood_fraction_rd: BloodFractionRdOption = None,
    layers: LayersOption = 5,
    set_values: SetOption = None,
    wavelengths: Annotated[str, typer.Option("--wavelengths", help="START:STOP:STEP in nm (inclusive) or A,B,C.")] = DEFAULT_WAVELENGTHS,
    as_json: Annotated[bool, typer.Option("--json", help="Print the optics as JSON.")] = False,
    csv_path: Annotated[Path | None, typer.Option("--csv", metavar="FILE", help="Write a tidy CSV table.")] = None,
    plot_path: Annotated[Path | None, typer.Option("--plot", metavar="FILE.png", help="Plot spectra (Figs. 7 and 11).")] = None,
) -> None:
    """Per-layer absorption mu_a and reduced scattering mu_s' (mm^-1) on a wavelength grid."""
    if csv_path is not None:
        check_output_file("csv", csv_path)
    if plot_path is not None:
        from matplotlib.backend_bases import FigureCanvasBase

        check_output_file("plot", plot_path, FigureCanvasBase.get_supported_filetypes())
    bio = _model(age, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values)
    stack = optical_stack(bio, parse_wavelengths(wavelengths))
    if csv_path is not None:
        _write_csv(stack, csv_path)
    if plot_path is not None:
        _plot(bio, stack, plot_path)
    if as_json:
        typer.echo(json.dumps(stack.to_dict(), indent=2))
    elif csv_path is None and plot_path is None:
        _print_optics(stack)


def _print_biophysics(bio: Biophysics) -> None:
    s = bio.subject
    table = Table(title=f"{s.sex}, {s.age_years:g} y, type {s.skin_type}, {s.site}, xi = {s.xi:g}")
    table.add_column("layer", no_wrap=True)
    for column in ("d (mm)", "eta", "melanin", "blood", "water", "collagen loc/scale/shape"):
        table.add_column(column, justify="right", no_wrap=True)
    for layer in bio.layers:
        c = layer.collagen
        table.add_row(
            LAYER_LABELS[layer.name], f"{layer.thickness_mm:.4g}", f"{layer.eta:g}", f"{layer.melanin_fraction:.2%}",
            f"{layer.blood_fraction:.2%}", f"{layer.water_fraction:.0%}",
            "-" if c is None else f"{c.location_um:.3g} um/{c.scale_um:.3g} um/{c.shape:.3g}",
        )
    console = Console()
    console.print(table)
    f = bio.surface
    console.print(f"DEJ: amplitude {bio.dej.amplitude_mm * 1000:.1f} um, period {bio.dej.period_mm:g} mm")
    console.print(f"Surface: Rz {f.rz_um:.1f} um, alpha {f.beckmann_alpha:.4f} rad")
    console.print(f"Sebum: {f.sebum_um:.2f} um, psi_s {f.psi_s:.3f}, alpha' {f.beckmann_alpha_sebum:.4f} rad")


def _print_optics(stack: OpticalStack) -> None:
    console = Console()
    for title, key in (("mu_a (mm^-1)", "mu_a_per_mm"), ("mu_s' (mm^-1)", "mu_s_reduced_per_mm")):
        table = Table(title=title)
        table.add_column("nm", justify="right")
        for layer in stack.layers:
            table.add_column(LAYER_LABELS[layer.name], justify="right")
        for i, lam in enumerate(stack.wavelength_nm):
            table.add_row(f"{lam:g}", *(f"{getattr(layer, key)[i]:.4g}" for layer in stack.layers))
        console.print(table)


def check_output_file(parameter: str, path: Path, formats: dict[str, str] | None = None) -> None:
    """Before any work: ``path`` names a file (not a folder) in an existing folder, ending in one of ``formats``."""
    accepted = "a file path in an existing folder"
    if formats is not None:
        accepted += f", ending in .{' or .'.join(sorted(formats))}"
    bad_suffix = formats is not None and path.suffix.lower().lstrip(".") not in formats
    if path.is_dir() or not path.parent.is_dir() or bad_suffix:
        raise SkinageValueError(parameter, str(path), accepted)


def _write_csv(stack: OpticalStack, path: Path) -> None:
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["wavelength_nm", "layer", "mu_a_per_mm", "mu_s_reduced_per_mm"])
        for layer in stack.layers:
            for lam, mu_a, mu_s in zip(stack.wavelength_nm, layer.mu_a_per_mm, layer.mu_s_reduced_per_mm, strict=True):
                writer.writerow([f"{lam:g}", layer.name, repr(float(mu_a)), repr(float(mu_s))])


def _plot(bio: Biophysics, stack: OpticalStack, path: Path) -> None:
    # Fig. 7 (chromophore spectra incl. baseline; per-layer mu_a) and Fig. 11 (collagen h(d); per-layer mu_s').
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy.stats import skewnorm

    lam, b = stack.wavelength_nm, bio.baseline
    chromophores = {  # name: (concentration shown, mu_a in mm^-1)
        "eumelanin": (b.eumelanin_g_per_l, spectra.mua_melanin_per_mm("eumelanin", lam, b.eumelanin_g_per_l)),
        "pheomelanin": (b.pheomelanin_g_per_l, spectra.mua_melanin_per_mm("pheomelanin", lam, b.pheomelanin_g_per_l)),
        "HbO2": (b.hb_g_per_l, spectra.mua_molar_per_mm("hbo2", lam, b.hb_g_per_l)),
        "Hb": (b.hb_g_per_l, spectra.mua_molar_per_mm("hb", lam, b.hb_g_per_l)),
        "bilirubin": (b.c_bilirubin_g_per_l, spectra.mua_molar_per_mm("bilirubin", lam, b.c_bilirubin_g_per_l)),
        "beta-carotene": (b.c_carotene_epidermis_g_per_l,
                          spectra.mua_molar_per_mm("carotene", lam, b.c_carotene_epidermis_g_per_l)),
        "water": (None, spectra.mua_water_per_mm(lam)),
        "baseline (Saidi)": (None, spectra.mua_baseline_per_mm(lam)),
    }
    s = bio.subject
    fig, axes = plt.subplots(2, 2, figsize=(12, 9), constrained_layout=True)
    fig.suptitle(f"{s.sex}, {s.age_years:g} y, type {s.skin_type}, {s.site}, xi = {s.xi:g}, {len(stack.layers)} layers")
    marker = "o" if lam.size == 1 else None
    for name, (c_g_per_l, values) in chromophores.items():
        label = name if c_g_per_l is None else f"{name} {c_g_per_l:g} g/L"
        axes[0, 0].plot(lam, np.where(values > 0, values, np.nan), label=label, marker=marker)
    axes[0, 0].set(title="Chromophores (cf. Fig. 7 left)", yscale="log", ylabel="mu_a (mm^-1)")
    for layer in stack.layers:
        axes[0, 1].plot(lam, layer.mu_a_per_mm, label=layer.name, marker=marker)
        axes[1, 1].plot(lam, layer.mu_s_reduced_per_mm, label=layer.name, marker=marker)
    axes[0, 1].set(title="Layer absorption (cf. Fig. 7 right)", yscale="log", ylabel="mu_a (mm^-1)")
    axes[1, 1].set(title="Layer reduced scattering (cf. Fig. 11 right)", ylabel="mu_s' (mm^-1)")
    d = fibre_bins_um()
    for layer in bio.layers:
        if layer.collagen is not None:
            c = layer.collagen
            axes[1, 0].plot(d, skewnorm.pdf(d, c.shape, loc=c.location_um, scale=c.scale_um), label=layer.name)
    axes[1, 0].set(title="Collagen fibre diameters h(d) (cf. Fig. 11 left)", xlabel="d (um)", ylabel="density (1/um)")
    if not any(layer.collagen for layer in bio.layers):
        axes[1, 0].text(0.5, 0.5, "3-layer model: fixed gamma, no collagen distribution",
                        ha="center", transform=axes[1, 0].transAxes)
    for ax in axes.flat:
        if ax is not axes[1, 0]:
            ax.set_xlabel("wavelength (nm)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.savefig(path, dpi=100)
    plt.close(fig)
