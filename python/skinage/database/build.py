"""
Building a profile database: the plan, the work in process or on a Dask cluster, resuming, verifying.

Public objects
--------------
- :func:`build`: compute every missing cell of a store (creating it when new).
- :func:`dry_run`: the plan of a build without computing anything.
- :func:`verify`: every cell of a store checked; the problems found.

One writer: whoever computes a group (this process, or Dask workers), the cells are written here,
by the process that runs :func:`build`, one at a time, under an exclusive lock on the store, so
writes never race and two builds never interleave. A group is a pure function of its key and the
settings (:func:`skinage.database.compute.compute_group`), so a group recomputed after a crash, a
killed worker or a resumed build gives the same bits; only cells not yet complete are written, so
nothing finished is ever rewritten.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from skinage.database import store
from skinage.database.cells import AXES, Axes, Cell
from skinage.database.compute import Group, Settings, cell_optics, compute_group, plan
from skinage.errors import SkinageValueError

__all__ = ["BuildPlan", "build", "dry_run", "estimate_seconds", "info", "verify"]

LOCK_NAME = ".skinage-build.lock"
SCHEDULER_TIMEOUT_S = 5.0

ProgressCallback = Callable[[int, int], None]
"""``on_progress(cells_done, cells_to_do)``, called after each cell is written."""


@dataclass(frozen=True)
class BuildPlan:
    """What a build will do: cells in the grid, already complete, to compute, groups and engine runs."""

    cells: int
    complete: int
    groups: int
    groups_to_run: int
    transport_runs: int
    work: tuple[Group, ...]


def _check_settings(settings: Settings) -> None:
    from skinage.colour import srgb_weights
    from skinage.pipeline import check_run_inputs

    check_run_inputs(settings.photons, settings.radius_max_mm, settings.seed, settings.threads)
    if settings.n_layers not in (3, 5) or isinstance(settings.n_layers, bool):
        raise SkinageValueError("n_layers", settings.n_layers, "5 or 3")
    srgb_weights(np.asarray(settings.wavelength_nm))  # the colour step needs the grid
    if settings.photons < 2:
        raise SkinageValueError("photons", settings.photons, "at least 2 (a database stores standard errors)")


def _plan(axes: Axes, settings: Settings, done: np.ndarray | None) -> BuildPlan:
    cells = axes.cells()
    groups = plan(cells, settings)
    missing = {c for c in cells if done is None or not done[axes.index(c)]}
    work = tuple(g for g in groups if any(c in missing for c in g.cells))
    n_wl = len(settings.wavelength_nm)
    runs = sum(n_wl if settings.reweight else n_wl * len(g.cells) for g in work)
    return BuildPlan(len(cells), len(cells) - len(missing), len(groups), len(work), runs, work)


def _existing(path: Path) -> bool:
    """True for a store to continue; False for a path to create; refuses a file or a foreign folder."""
    if not path.exists():
        return False
    if not path.is_dir():
        raise SkinageValueError("--out", str(path), "a folder for the Zarr store (this path is a file)")
    if not any(path.iterdir()):
        return False
    store.read_attrs(path)  # refuses a folder that is not a skinage database
    return True


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    """An exclusive lock on the store for the build's lifetime (released by the OS if the process dies)."""
    fd = os.open(path / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SkinageValueError("--out", str(path), "a store no other build is writing (one is running)") from None
        yield
    finally:
        os.close(fd)


def _remove_partials(path: Path) -> None:
    """Chunk files a killed build left half-written under their temporary names (never read)."""
    for partial in path.rglob("*.partial"):
        partial.unlink(missing_ok=True)


def dry_run(path: Path, axes: Axes, settings: Settings) -> BuildPlan:
    """The plan of ``build(path, axes, settings)``; reads the store if it exists, writes nothing."""
    _check_settings(settings)
    done = None
    if _existing(path):
        done = store.complete_mask(store.open_for_build(path, axes, settings))
    return _plan(axes, settings, done)


def build(
    path: str | Path,
    axes: Axes,
    settings: Settings,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    on_progress: ProgressCallback | None = None,
) -> BuildPlan:
    """
    Compute every cell of ``axes`` not yet complete in the store at ``path`` and write it.

    Parameters
    ----------
    path
        The Zarr store: created when absent (or an empty folder), continued when it holds the same build.
    axes, settings
        The grid and what its cells share.
    workers
        Run the groups on a local Dask cluster of this many worker processes.
    scheduler
        Run them on the Dask cluster at this address (``tcp://HOST:PORT``).
    on_progress
        Called as ``on_progress(done, to_do)`` after each cell is written.

    Returns
    -------
    BuildPlan
        The plan that was carried out.

    Raises
    ------
    SkinageValueError
        For a path that is a file or another store, a store of another build, a scheduler that does not
        answer, or bad settings; nothing in an existing store is changed.
    KeyboardInterrupt
        Interrupted: the cells written so far stay; building again continues from them.
    """
    path = Path(path)
    _check_settings(settings)
    if workers is not None and scheduler is not None:
        raise SkinageValueError("--workers", workers, "not together with --scheduler (choose one)")
    if workers is not None and not (isinstance(workers, int) and 1 <= workers <= 1024):
        raise SkinageValueError("--workers", workers, "a whole number in [1, 1024]")
    if not _existing(path):
        first = axes.cells()[0]
        from skinage.pipeline import N_RINGS

        names = tuple(layer.name for layer in cell_optics(first, settings).layers)
        store.create(path, axes, settings, names, N_RINGS)
    with _locked(path):
        group = store.open_for_build(path, axes, settings)
        _remove_partials(path)
        the_plan = _plan(axes, settings, store.complete_mask(group))
        to_do = the_plan.cells - the_plan.complete
        done = [0]
        done_mask = store.complete_mask(group)

        def write(g: Group, values: list[dict]) -> None:
            for cell, cell_values in zip(g.cells, values):
                index = axes.index(cell)
                if done_mask[index]:
                    continue  # complete already: never rewritten
                store.write_cell(group, index, cell_values)
                done_mask[index] = True
                done[0] += 1
                if on_progress is not None:
                    on_progress(done[0], to_do)

        if workers is None and scheduler is None:
            for g in the_plan.work:
                write(g, compute_group(g, settings))
        else:
            _on_dask(the_plan.work, settings, workers, scheduler, write)
    return the_plan


def _client(workers: int | None, scheduler: str | None):
    """A Dask client: on a new local cluster of ``workers`` processes, or on the cluster at ``scheduler``."""
    import logging

    from distributed import Client, LocalCluster

    logging.getLogger("distributed").setLevel(logging.ERROR)
    if scheduler is not None:
        try:
            return Client(scheduler, timeout=SCHEDULER_TIMEOUT_S), None
        except (OSError, TimeoutError, ValueError, TypeError):
            raise SkinageValueError(
                "--scheduler", scheduler,
                f"the address of a running Dask scheduler, tcp://HOST:PORT (none answered within {SCHEDULER_TIMEOUT_S:g} s)",
            ) from None  # fmt: skip
    cluster = LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=logging.ERROR
    )
    return Client(cluster), cluster


def _on_dask(work, settings: Settings, workers, scheduler, write) -> None:
    """The groups as Dask tasks; results are written here, in the order they finish."""
    from distributed import as_completed

    client, cluster = _client(workers, scheduler)
    try:
        if workers is not None:  # the local cores shared among the workers
            settings = replace(settings, threads=max(1, (os.cpu_count() or 1) // workers))
        futures = {client.submit(compute_group, g, settings, pure=False): g for g in work}
        for future in as_completed(futures):
            write(futures[future], future.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def verify(path: str | Path) -> list[str]:
    """
    Every cell of the store checked: present (``complete``), every value finite where it is defined,
    energy (Rsp + Rd + Tt <= 1 within 5 standard errors, each >= 0), the profile's integral plus its
    overflow equal to Rd, and the bands summing to Rd (both to 1e-9), the colour albedo equal to the
    RGB profile's integral plus overflow (1e-9), and the schema. Returns one line per problem.
    """
    import xarray as xr

    path = Path(path)
    if not path.is_dir():
        raise SkinageValueError("DB", str(path), "a skinage database folder")
    store.read_attrs(path)
    ds = xr.open_zarr(path, consolidated=True).load()
    problems = []
    missing_vars = [name for name in store.VARIABLES if name not in ds]
    if missing_vars:
        return [f"schema: missing variables {', '.join(missing_vars)}"]
    complete = ds["complete"].values
    for index in np.ndindex(*complete.shape):
        label = Cell(*(ds[a].values[i].tolist() if hasattr(ds[a].values[i], "tolist") else ds[a].values[i] for a, i in zip(AXES, index))).key
        if not complete[index]:
            problems.append(f"{label}: absent")
            continue
        cell = ds.isel(dict(zip(AXES, index)))
        undefined = {  # NaN by definition: no phases for a planar DEJ, no reference for a direct cell
            "dej_phase_rad": not (ds.attrs["corrugated"] and float(cell["dej_amplitude_mm"]) > 0),
            "reference_mu_a_per_mm": not bool(cell["reweighted"]),
        }
        for name, (_dims, _units, _meaning, dtype) in store.VARIABLES.items():
            if dtype != "f8":
                continue
            values = cell[name].values
            if undefined.get(name, False):
                if not np.all(np.isnan(values)):
                    problems.append(f"{label}: {name} should be undefined (NaN)")
            elif not np.all(np.isfinite(values)):
                problems.append(f"{label}: {name} is not finite")
        rd, tt, rsp = (cell[n].values for n in ("reflectance_diffuse", "transmittance_total", "reflectance_specular"))
        se = cell["reflectance_diffuse_stderr"].values + cell["transmittance_total_stderr"].values
        if np.any(rsp + rd + tt > 1.0 + 5.0 * se + 1e-12) or np.any(np.minimum(np.minimum(rd, tt), rsp) < 0):
            problems.append(f"{label}: energy: Rsp + Rd + Tt outside [0, 1]")
        ring_area = np.pi * np.diff(ds["radius_edges_mm"].values ** 2)
        integral = cell["profile_spectral_per_mm2"].values @ ring_area + cell["profile_spectral_beyond_radius_max"].values
        if not np.allclose(integral, rd, rtol=1e-9, atol=1e-12):
            problems.append(f"{label}: the profile's integral is not Rd")
        if not np.allclose(cell["reflectance_diffuse_band"].values.sum(axis=-1), rd, rtol=1e-9, atol=1e-12):
            problems.append(f"{label}: the radial bands do not sum to Rd")
        rgb = ring_area @ cell["profile_rgb_per_mm2"].values + cell["albedo_rgb_beyond_radius_max"].values
        if not np.allclose(rgb, cell["albedo_rgb"].values, rtol=1e-9, atol=1e-12):
            problems.append(f"{label}: albedo_rgb is not the RGB profile's integral")
    return problems


def estimate_seconds(axes: Axes, settings: Settings, the_plan: BuildPlan) -> dict[str, float]:
    """
    The plan's time on this machine, measured: one engine run of a first cell at its middle wavelength
    (a tenth of the photons, at most 20 000) gives the photon rate, and one colour-and-fit step on that
    run's profile the per-cell cost; both scaled to the plan.
    """
    from skinage import transport
    from skinage.pipeline import colour_and_fits, dej_corrugation, tally_grid, transport_stack

    if not the_plan.work:
        return {"total_s": 0.0, "transport_s": 0.0, "fits_s": 0.0}
    optics = cell_optics(the_plan.work[0].cells[0], settings)
    grid = tally_grid(optics, settings.radius_max_mm)
    photons = max(2, min(20_000, settings.photons // 10))
    stack = transport_stack(optics, optics.wavelength_nm.size // 2, dej_corrugation(optics, settings.corrugated, 1))
    start = time.perf_counter()
    run = transport.run(stack, photons=photons, seed=1, threads=settings.threads, grid=grid, record_exits=True)
    per_run = (time.perf_counter() - start) * settings.photons / photons
    wl = optics.wavelength_nm
    spectral = np.tile(run.rd_r_per_mm2, (wl.size, 1))
    start = time.perf_counter()
    colour_and_fits(wl, spectral, np.full(wl.size, run.rd_r_overflow), grid.dr_mm * np.arange(grid.nr + 1), photons)
    per_cell = time.perf_counter() - start
    transport_s = per_run * the_plan.transport_runs
    fits_s = per_cell * sum(len(g.cells) for g in the_plan.work)
    return {"total_s": transport_s + fits_s, "transport_s": transport_s, "fits_s": fits_s}


def info(path: str | Path) -> dict:
    """The store's grid, run settings, versions and completeness, as a JSON-ready dict."""
    import zarr

    path = Path(path)
    if not path.is_dir():
        raise SkinageValueError("DB", str(path), "a skinage database folder")
    attrs = store.read_attrs(path)
    done = store.complete_mask(zarr.open_group(path, mode="r", zarr_format=3))
    return {
        "path": str(path),
        "skinage_version": attrs["skinage_version"],
        "schema_version": attrs["skinage_schema_version"],
        "axes": attrs["axes"],
        "cells": int(done.size),
        "complete": int(done.sum()),
        "n_layers": attrs["n_layers"],
        "wavelength_nm": attrs["wavelength_nm"],
        "photons": attrs["photons"],
        "radius_max_mm": attrs["radius_max_mm"],
        "seed": attrs["seed"],
        "corrugated": attrs["corrugated"],
        "reweight": attrs["reweight"],
    }
