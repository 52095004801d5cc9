"""``skinage database build|verify|info|query|export``: the profile database over skin types, ages and exposure (docs/database.md)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated

import typer

from skinage.cli.app import app
from skinage.cli.options import (
    ForceOption,
    JsonOption,
    LayersOption,
    ModelOption,
    OutDirOption,
    PlanarOption,
    QuietOption,
    RadiusMaxOption,
    SeedOption,
    WavelengthsOption,
    as_number,
    as_whole,
)
from skinage.errors import SkinageValueError
from skinage.subject import SITES

database_app = typer.Typer(
    name="database",
    help="The profile database: every skin type x age x exposure (x sex x site) in one Zarr store.",
    no_args_is_help=True,
    rich_markup_mode=None,
)
app.add_typer(database_app)

GRID = "Grid"
DbArgument = Annotated[str, typer.Argument(metavar="DB", help="The database (a Zarr store folder).")]


@database_app.command("build")
def build_command(
    out: Annotated[str, typer.Option("--out", metavar="DB.zarr", help="The store: new, or one to continue.")],
    skin_types: Annotated[str, typer.Option("--skin-types", help="I-VI, or a list such as I,III,V.", rich_help_panel=GRID)] = "I-VI",
    ages: Annotated[str, typer.Option("--ages", help="START:STOP:STEP or A,B,C in years, 20-80.", rich_help_panel=GRID)] = "20:80:10",
    xi: Annotated[str, typer.Option("--xi", help="Exposure values, 0-1: A,B,C or START:STOP:STEP.", rich_help_panel=GRID)] = "0,0.5,1",
    sexes: Annotated[str, typer.Option("--sexes", help="female, male or female,male.", rich_help_panel=GRID)] = "female",
    sites: Annotated[str, typer.Option("--sites", help="Comma list of " + ", ".join(SITES) + ".", rich_help_panel=GRID)] = "forearm",
    layers: LayersOption = "5",
    model: ModelOption = "paper",
    wavelengths: WavelengthsOption = "400:700:10",
    photons: Annotated[str, typer.Option("--photons", metavar="N", help="Photon packets per run and wavelength.")] = "100000",
    radius_max: RadiusMaxOption = "10",
    seed: SeedOption = "1",
    planar: PlanarOption = False,
    no_reweight: Annotated[bool, typer.Option("--no-reweight", metavar=" ", help="Run every cell directly (no absorption reweighting).")] = False,
    workers: Annotated[str | None, typer.Option("--workers", metavar="K", help="Run on a local Dask cluster of K worker processes.")] = None,
    scheduler: Annotated[str | None, typer.Option("--scheduler", metavar="tcp://HOST:PORT", help="Run on an existing Dask cluster.")] = None,
    dry_run: Annotated[bool, typer.Option("--dry-run", metavar=" ", help="Print the plan and an estimated time; compute nothing.")] = False,
    quiet: QuietOption = False,
) -> None:
    """Compute every missing cell of the grid into DB.zarr (resumable: run the same command again)."""
    from skinage.database import build as builder
    from skinage.database.cells import Axes, parse_axis
    from skinage.database.compute import Settings
    from skinage.pipeline import wavelength_grid

    axes = Axes(
        skin_type=parse_axis("skin_type", skin_types), age=parse_axis("age", ages), xi=parse_axis("xi", xi),
        sex=parse_axis("sex", sexes), site=parse_axis("site", sites),
    )  # fmt: skip
    settings = Settings(
        n_layers=as_whole(layers), wavelength_nm=tuple(wavelength_grid(wavelengths).tolist()),
        photons=as_whole(photons), radius_max_mm=as_number(radius_max), seed=as_whole(seed),
        corrugated=not planar, reweight=not no_reweight, model=model,
    )  # fmt: skip
    n_workers = None if workers is None else as_whole(workers)
    if isinstance(n_workers, str):
        raise SkinageValueError("--workers", workers, "a whole number in [1, 1024]")
    path = Path(out)
    if dry_run:
        plan = builder.dry_run(path, axes, settings)
        estimate = builder.estimate_seconds(axes, settings, plan)
        lines = {
            "cells": plan.cells, "complete": plan.complete, "to compute": plan.cells - plan.complete,
            "scattering groups": plan.groups, "groups to run": plan.groups_to_run,
            "transport runs": plan.transport_runs, "photons per run": settings.photons,
            "estimated time": f"{estimate['total_s']:.0f} s on this machine (transport {estimate['transport_s']:.0f} s, "
                              f"colour and fits {estimate['fits_s']:.0f} s)",
        }  # fmt: skip
        for key, value in lines.items():
            typer.echo(f"{key}: {value}")
        return
    try:
        with _progress(quiet) as on_progress:
            plan = builder.build(path, axes, settings, workers=n_workers, scheduler=scheduler, on_progress=on_progress)
    except builder.ClusterError as err:
        where = f"--scheduler={scheduler!r}" if scheduler is not None else f"--workers={n_workers}"
        typer.echo(f"error: {where}: {err}; the cells written are kept: run the same command to continue", err=True)
        raise typer.Exit(1) from None
    if not quiet:
        typer.echo(f"{plan.cells - plan.complete} cells computed, {plan.complete} already complete, "
                   f"{plan.groups_to_run} of {plan.groups} scattering groups run -> {path}")


def _progress(quiet: bool):
    """A progress bar over cells with the time remaining, on a terminal's stderr only."""
    import contextlib

    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    @contextlib.contextmanager
    def bar():
        stderr = Console(stderr=True)
        columns = (TextColumn("[bold]cells[/]"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
        with Progress(*columns, console=stderr, transient=True, disable=quiet or not stderr.is_terminal) as progress:
            task = progress.add_task("", total=None)
            yield lambda done, total: progress.update(task, completed=done, total=total)

    return bar()


@database_app.command("verify")
def verify_command(db: DbArgument) -> None:
    """Check every cell (present, finite, energy balance, integrals, schema); exit 1 naming each problem."""
    from skinage.database.build import verify

    problems = verify(Path(db))
    for line in problems:
        typer.echo(line, err=True)
    if problems:
        raise typer.Exit(1)
    typer.echo(f"{db}: every cell complete and consistent")


@database_app.command("info")
def info_command(db: DbArgument, json_out: JsonOption = False) -> None:
    """The grid, the run settings, the version and how many cells are complete."""
    from skinage.database.build import info

    data = info(Path(db))
    if json_out:
        json.dump(data, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return
    for key, value in data.items():
        typer.echo(f"{key}: {value}")


QUERY = "Query"


def query_as_typed(db: str, skin_type: str, age: str, xi: str, sex: str | None, site: str | None) -> dict:
    """:func:`skinage.database.query.query` of the flags as typed; an error names a number as it was typed."""
    from skinage.database.query import query

    typed = {"--age": age, "--xi": xi}
    try:
        return query(Path(db), skin_type, as_number(age), as_number(xi), sex, site)
    except SkinageValueError as err:
        if err.parameter in typed:
            raise SkinageValueError(err.parameter, typed[err.parameter], err.accepted) from None
        raise


@database_app.command("query")
def query_command(
    db: DbArgument,
    skin_type: Annotated[str, typer.Option("--skin-type", metavar="I-VI", help="One of the database's skin types.", rich_help_panel=QUERY)],
    age: Annotated[str, typer.Option("--age", metavar="YEARS", help="Within the database's age nodes (interpolated between them).", rich_help_panel=QUERY)],
    xi: Annotated[str, typer.Option("--xi", metavar="0-1", help="Within the database's xi nodes (interpolated between them).", rich_help_panel=QUERY)],
    sex: Annotated[str | None, typer.Option("--sex", metavar="female|male", help="One of the database's sexes (default: its only one).", rich_help_panel=QUERY)] = None,
    site: Annotated[str | None, typer.Option("--site", metavar="SITE", help="One of the database's sites (default: its only one).", rich_help_panel=QUERY)] = None,
    json_out: JsonOption = False,
) -> None:
    """One subject's profile from DB: a cell, or bilinear in age and xi between cells (colour and fits recomputed)."""
    result = query_as_typed(db, skin_type, age, xi, sex, site)
    if json_out:
        json.dump(result, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return
    for line in _summary(result):
        typer.echo(line)


def _summary(result: dict) -> list[str]:
    """A few lines: which cells, the colour, the albedo, Burley's d and Rd at up to five wavelengths."""
    nodes = result["interpolated"]["nodes"]
    s = result["subject"]
    subject = f"type {s['skin_type']}, age {s['age_years']:g}, xi {s['xi']:g}, {s['sex']}, {s['site']}"
    if result["interpolated"]["between_nodes"]:
        how = "interpolated from " + ", ".join(f"{n['cell']} ({n['weight']:.3g})" for n in nodes)
    else:
        how = f"the cell {nodes[0]['cell']}"
    wl, rd = result["wavelength_nm"], result["reflectance_diffuse"]
    picks = sorted({round(k * (len(wl) - 1) / 4) for k in range(5)})
    return [
        f"subject: {subject}",
        f"from: {how}",
        f"sRGB: {result['srgb_hex']}",
        "albedo (linear sRGB): " + ", ".join(f"{c} {a:.4f}" for c, a in zip(result["channels"], result["albedo_rgb"])),
        "Burley d (mm): " + ", ".join(f"{c} {d:.4f}" for c, d in zip(result["channels"], result["burley"]["d_mm"])),
        "Rd: " + ", ".join(f"{wl[i]:g} nm {rd[i]:.4f}" for i in picks),
    ]


@database_app.command("export")
def export_command(
    db: DbArgument,
    format: Annotated[str, typer.Option("--format", metavar="csv|json|gaussians|blender|unreal|unity",
                                        help="csv: one table; json: the query of each cell; gaussians: d'Eon's "
                                             "normalised six Gaussians; blender, unreal, unity: each engine's preset.")],
    out: OutDirOption,
    force: ForceOption = False,
) -> None:
    """Every complete cell of DB as files (one per cell, named by the cell; csv: one table), written as a whole."""
    from skinage.database.query import export

    summary = export(Path(db), format, out, replace=force)
    if summary.skipped:
        typer.echo(f"note: {summary.skipped} incomplete cells skipped (not yet computed)", err=True)
    typer.echo(f"{summary.cells} cells -> {out} ({len(summary.files)} files)")
