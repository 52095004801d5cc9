"""
Benchmark: the paper's database grid built by absorption reweighting against the same grid run directly.

The grid of ``skinage database build``'s defaults (types I-VI x ages 20-80 every 10 years x xi 0, 0.5,
1, female forearm: 126 cells in 6 scattering groups, as ages 20 and 30 share their scattering), 31
wavelengths x 1e5 photons, corrugated DEJ, in process on every core. Both builds run in this one process, one after the other, into temporary
stores (nothing kept): the reweighted build, then ``--no-reweight``. Required: reweighted >= 10x
faster than direct; the limit, with nothing but the transport counted, is cells / groups (21x).

Where the reweighted build's time goes is measured right after it, before the direct build: the
reference runs alone (the same engine runs with exit records, timed on their own), the colour and
fits of every cell (timed on the stored profiles), and the rest (reweighting the exits, planning,
creating and writing the store) by difference. The parts are timed apart from the build, so on a
shared host the difference carries the load's drift between them.

Each run appends a dated record to ``bench/RESULTS.md`` (``results.py``); ``--no-record`` only prints.

Run: ``python bench/bench_database.py [--photons 100000] [--wavelengths 400:700:10] [--skin-types I-VI]
[--ages 20:80:10] [--xi 0,0.5,1] [--no-record]``
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr

from results import Figure, record
from skinage import transport
from skinage.database.build import build
from skinage.database.cells import Axes, parse_axis
from skinage.database.compute import Settings, cell_optics, plan
from skinage.pipeline import colour_and_fits, dej_corrugation, tally_grid, transport_stack, wavelength_grid
from skinage.database.cells import derived_seed

REQUIRED = 10.0


def reference_runs_s(axes: Axes, settings: Settings) -> float:
    """Wall time of every group's reference runs alone (as compute_group runs them)."""
    total = 0.0
    for group in plan(axes.cells(), settings):
        optics = [cell_optics(c, settings) for c in group.cells]
        mu_a = np.stack([[layer.mu_a_per_mm for layer in o.layers] for o in optics]).min(axis=0)
        ref = dataclasses.replace(
            optics[0], layers=tuple(dataclasses.replace(l, mu_a_per_mm=mu_a[k]) for k, l in enumerate(optics[0].layers))
        )
        grid = tally_grid(ref, settings.radius_max_mm)
        corrugation = dej_corrugation(ref, settings.corrugated, derived_seed(settings.seed, "dej|" + group.key))
        seed = derived_seed(settings.seed, "reference|" + group.key)
        for i in range(len(settings.wavelength_nm)):
            start = time.perf_counter()
            transport.run(transport_stack(ref, i, corrugation), photons=settings.photons, seed=seed, grid=grid,
                          record_exits=True)
            total += time.perf_counter() - start
    return total


def fits_s(store: Path) -> float:
    """Wall time of the colour step and both fits of every cell, on the stored spectral profiles."""
    ds = xr.open_zarr(store).load()
    edges = ds["radius_edges_mm"].values
    wl = ds["wavelength"].values
    spectral = ds["profile_spectral_per_mm2"].values.reshape(-1, wl.size, edges.size - 1)
    overflow = ds["profile_spectral_beyond_radius_max"].values.reshape(-1, wl.size)
    start = time.perf_counter()
    for s, o in zip(spectral, overflow):
        colour_and_fits(wl, s, o, edges, int(ds.attrs["photons"]))
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--photons", type=int, default=100_000)
    parser.add_argument("--wavelengths", default="400:700:10")
    parser.add_argument("--skin-types", default="I-VI")
    parser.add_argument("--ages", default="20:80:10")
    parser.add_argument("--xi", default="0,0.5,1")
    parser.add_argument("--no-record", action="store_true", help="print only; do not append to bench/RESULTS.md")
    args = parser.parse_args()
    axes = Axes(skin_type=parse_axis("skin_type", args.skin_types), age=parse_axis("age", args.ages),
                xi=parse_axis("xi", args.xi))
    settings = Settings(wavelength_nm=tuple(wavelength_grid(args.wavelengths).tolist()), photons=args.photons)
    cells = len(axes.cells())
    groups = len(plan(axes.cells(), settings))
    with tempfile.TemporaryDirectory(prefix="bench-db-") as tmp:
        start = time.perf_counter()
        build(Path(tmp) / "reweighted.zarr", axes, settings)
        reweighted = time.perf_counter() - start
        print(f"reweighted: {reweighted:.1f} s")
        references = reference_runs_s(axes, settings)  # right after, under the same load
        fitting = fits_s(Path(tmp) / "reweighted.zarr")
        start = time.perf_counter()
        build(Path(tmp) / "direct.zarr", axes, dataclasses.replace(settings, reweight=False))
        direct = time.perf_counter() - start
        print(f"direct: {direct:.1f} s")
    limit = cells / groups
    rest = reweighted - references - fitting
    print(f"reference runs {references:.1f} s, fits {fitting:.1f} s, rest {rest:.1f} s")
    figures = [
        Figure("reweighted build, wall", reweighted, "s", "direct build (--no-reweight), same run", direct, False),
        Figure("speed-up reweighted over direct", direct / reweighted, "x", "required", REQUIRED),
        Figure("speed-up reweighted over direct", direct / reweighted, "x", "limit, cells / groups", limit),
        Figure("reweighted: reference runs alone", references, "s"),
        Figure("reweighted: colour and fits of every cell", fitting, "s"),
        Figure("reweighted: the rest (reweighting, planning, store writes)", rest, "s"),
    ]
    for f in figures:
        print(f"{f.name}: {f.value:.3g} {f.unit}" + (f" (vs {f.baseline_label} {f.baseline:.3g})" if f.baseline else ""))
    if not args.no_record:
        record("bench_database.py", figures, notes=[
            f"grid: {cells} cells in {groups} scattering groups, {len(settings.wavelength_nm)} wavelengths x "
            f"{settings.photons:g} photons, corrugated, in process on every core; reweighted then direct",
        ])  # fmt: skip


if __name__ == "__main__":
    main()
