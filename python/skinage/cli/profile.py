"""``skinage profile``, ``skinage compare`` and ``skinage mci``: the subject through model and transport.

``profile`` writes one folder (see :func:`skinage.pipeline.write_profile`); ``compare`` runs one person at
several ages and writes a folder per age plus ``compare.png`` (profiles, spectra and sRGB swatches overlaid,
[IG15] Figs. 9 and 10) and ``compare.json`` (a summary per age); ``mci`` writes the profile's runs, with a
planar DEJ, as an MCML input file (:func:`skinage.pipeline.mci_text`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from skinage.cli.app import app
from skinage.cli.model import (
    DEFAULT_SUBJECT,
    AgeOption,
    BloodFractionPdOption,
    BloodFractionRdOption,
    LayersOption,
    MelaninFractionOption,
    SetOption,
    SexOption,
    SiteOption,
    SkinTypeOption,
    XiOption,
    check_output_file,
    subject_from_options,
)
from skinage.errors import SkinageValueError
from skinage.optics import DEFAULT_WAVELENGTHS

RUN = "Run"
PhotonsOption = Annotated[int, typer.Option("--photons", help="Photon packets per wavelength.", rich_help_panel=RUN)]
WavelengthsOption = Annotated[
    str, typer.Option("--wavelengths", help="START:STOP:STEP in nm (inclusive) or A,B,C.", rich_help_panel=RUN)
]
RadiusMaxOption = Annotated[
    float,
    typer.Option("--radius-max", metavar="MM", help="Outer radius of the tabulated profile (mm); light escaping "
                 "further is kept as an overflow.", rich_help_panel=RUN),
]
SeedOption = Annotated[int, typer.Option("--seed", help="Random seed (same seed, same result at any thread count).",
                                         rich_help_panel=RUN)]
ThreadsOption = Annotated[int | None, typer.Option("--threads", help="Engine threads (default: all cores).",
                                                   rich_help_panel=RUN)]
CorrugatedOption = Annotated[
    bool, typer.Option("--corrugated/--planar", help="Corrugated DEJ (Eq. 1) or a planar one.", rich_help_panel=RUN)
]
QuietOption = Annotated[bool, typer.Option("--quiet", help="No progress bar and no summary.", rich_help_panel=RUN)]
OutOption = Annotated[Path, typer.Option("--out", metavar="DIR", help="Output folder (created if missing).")]
AgesOption = Annotated[str, typer.Option("--ages", help="Comma-separated ages in years, at least two, e.g. 30,80.",
                                         rich_help_panel="Subject")]

DEFAULT_PHOTONS = 100_000  # per wavelength: 31 x 1e5 photons is the benchmark size
DEFAULT_RADIUS_MAX_MM = 10.0  # = skinage.pipeline.DEFAULT_RADIUS_MAX_MM (not imported: it loads the engine)


def _parse_ages(text: str) -> list[float]:
    """Ages from ``'30,80'``; each is checked later by Subject."""
    accepted = "at least two different comma-separated ages in years, e.g. 30,80"
    try:
        ages = [float(part) for part in text.split(",")]
    except ValueError:
        raise SkinageValueError("ages", text, accepted) from None
    if len(ages) < 2 or len(set(ages)) != len(ages):
        raise SkinageValueError("ages", text, accepted)
    return ages


def _run_options(wavelengths, photons, seed, threads, radius_max, corrugated, quiet) -> dict:
    """The run flags as keyword arguments of :func:`skinage.pipeline.profile`."""
    return dict(wavelength_nm=wavelengths, photons=photons, seed=seed, threads=threads, radius_max_mm=radius_max,
                corrugated=corrugated, progress=not quiet)


def _summary(console: Console, label: str, folder: Path, data: dict) -> None:
    albedo = ", ".join(f"{a:.3f}" for a in data["albedo_rgb"])
    d_mm = ", ".join(f"{d:.3f}" for d in data["burley"]["d_mm"])
    console.print(f"{label}: sRGB {data['srgb_hex']}, albedo r,g,b {albedo}, Burley d {d_mm} mm -> {folder}",
                  soft_wrap=True)  # one line per subject, also when piped


@app.command()
def profile(
    out: OutOption,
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
    photons: PhotonsOption = DEFAULT_PHOTONS,
    wavelengths: WavelengthsOption = DEFAULT_WAVELENGTHS,
    radius_max: RadiusMaxOption = DEFAULT_RADIUS_MAX_MM,
    seed: SeedOption = 1,
    threads: ThreadsOption = None,
    corrugated: CorrugatedOption = True,
    quiet: QuietOption = False,
) -> None:
    """Spectral reflectance, diffusion profiles (spectral, sRGB), six-Gaussian and Burley fits, plots."""
    from skinage import pipeline  # the engine and matplotlib load only when a command needs them

    subject, overrides, n_layers = subject_from_options(
        age, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values
    )
    run = _run_options(wavelengths, photons, seed, threads, radius_max, corrugated, quiet)
    pipeline.check_out_dir(out)  # a bad --out fails before any photon is traced
    result = pipeline.profile(subject, overrides, n_layers, **run)
    pipeline.write_profile(result, out)
    if not quiet:
        _summary(Console(), f"age {subject.age_years:g}", out, result.to_dict())


@app.command()
def compare(
    out: OutOption,
    ages: AgesOption = "30,80",
    sex: SexOption = DEFAULT_SUBJECT.sex,
    skin_type: SkinTypeOption = DEFAULT_SUBJECT.skin_type,
    site: SiteOption = DEFAULT_SUBJECT.site,
    xi: XiOption = DEFAULT_SUBJECT.xi,
    melanin_fraction: MelaninFractionOption = None,
    blood_fraction_pd: BloodFractionPdOption = None,
    blood_fraction_rd: BloodFractionRdOption = None,
    layers: LayersOption = 5,
    set_values: SetOption = None,
    photons: PhotonsOption = DEFAULT_PHOTONS,
    wavelengths: WavelengthsOption = DEFAULT_WAVELENGTHS,
    radius_max: RadiusMaxOption = DEFAULT_RADIUS_MAX_MM,
    seed: SeedOption = 1,
    threads: ThreadsOption = None,
    corrugated: CorrugatedOption = True,
    quiet: QuietOption = False,
) -> None:
    """One person at several ages: a profile folder per age, compare.png ([IG15] Figs. 9-10) and compare.json."""
    from skinage import pipeline
    from skinage.plots import compare_figure

    people = [
        subject_from_options(
            a, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values
        )
        for a in _parse_ages(ages)
    ]  # every subject is validated before any photon is traced
    run = _run_options(wavelengths, photons, seed, threads, radius_max, corrugated, quiet)
    pipeline.check_out_dir(out)
    console = Console()
    results, labels, summary = [], [], []
    for subject, overrides, n_layers in people:
        result = pipeline.profile(subject, overrides, n_layers, **run)
        label = f"age {subject.age_years:g}"
        folder = out / f"age-{subject.age_years:g}"
        pipeline.write_profile(result, folder)
        data = result.to_dict()
        summary.append({"age_years": subject.age_years, "folder": folder.name, "srgb_hex": data["srgb_hex"],
                        "albedo_rgb": data["albedo_rgb"], "burley_d_mm": data["burley"]["d_mm"]})
        results.append(result)
        labels.append(label)
        if not quiet:
            _summary(console, label, folder, data)
    compare_figure(results, labels, out / "compare.png")
    (out / "compare.json").write_text(json.dumps({"subjects": summary}, indent=2) + "\n")
    if not quiet:
        console.print(f"comparison -> {out / 'compare.png'}")


@app.command()
def mci(
    out: Annotated[Path, typer.Option("--out", metavar="FILE.mci", help="The MCML input file to write.")],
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
    photons: PhotonsOption = DEFAULT_PHOTONS,
    wavelengths: WavelengthsOption = DEFAULT_WAVELENGTHS,
    radius_max: RadiusMaxOption = DEFAULT_RADIUS_MAX_MM,
    depth_bins: Annotated[int, typer.Option("--depth-bins", help="Depth bins over the stack, 1-2000 (MCML writes "
                                            "1000 x this many A(r,z) values per run).", rich_help_panel=RUN)] = 2000,
) -> None:
    """The profile's runs with a planar DEJ as an MCML input file: one run per wavelength, for MCML or skinage mcml."""
    from skinage import pipeline

    subject, overrides, n_layers = subject_from_options(
        age, sex, skin_type, site, xi, melanin_fraction, blood_fraction_pd, blood_fraction_rd, layers, set_values
    )
    check_output_file("out", out)
    text = pipeline.mci_text(subject, overrides, n_layers, wavelengths, photons, radius_max, depth_bins, name=out.stem)
    out.write_text(text)
