"""
Benchmark: ``skinage fit``'s inverse fit of one measured spectrum, melanin and blood free, after the
one-off set-up for an age and site.

The set-up (:class:`skinage.fit.FitModel` at one age node: 31 wavelengths x the default photons, at 32
junction positions) is timed once; then spectra the model made for types I, III and VI at that age
(direct runs, other seeds) are fitted, each ``--repeats`` times, best and median per spectrum.
Required: <= 2 s per fit on 2 cores.

Each run appends a dated record to ``bench/RESULTS.md`` (``results.py``); ``--no-record`` only prints.

Run: ``python bench/bench_spectrum_fit.py [--age 50] [--repeats 5] [--no-record]``
"""

from __future__ import annotations

import argparse
import statistics
import time

from results import Figure, record
from skinage import pipeline
from skinage.fit import FitModel, Spectrum, fit_spectrum
from skinage.subject import Subject

REQUIRED_S = 2.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--age", type=float, default=50.0)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--no-record", action="store_true", help="print only; do not append to bench/RESULTS.md")
    args = parser.parse_args()
    start = time.perf_counter()
    model = FitModel(ages=(args.age,))
    setup = time.perf_counter() - start
    print(f"set-up: {setup:.2f} s")
    figures = [Figure("set-up, one age node", setup, "s")]
    for skin_type in ("I", "III", "VI"):
        run = pipeline.profile(Subject(skin_type=skin_type, age_years=args.age), photons=20_000, seed=77)
        spectrum = Spectrum(run.wavelength_nm, run.reflectance_diffuse + run.reflectance_specular)
        times = []
        for _ in range(args.repeats):
            start = time.perf_counter()
            fit_spectrum(model, spectrum, ["melanin", "blood"], {"age": args.age, "xi": 0.5})
            times.append(time.perf_counter() - start)
        print(f"type {skin_type}: best {min(times):.3f} s, median {statistics.median(times):.3f} s")
        figures.append(Figure(f"fit, type {skin_type}, best of {args.repeats}", min(times), "s", "required", REQUIRED_S,
                              False))
        figures.append(Figure(f"fit, type {skin_type}, median", statistics.median(times), "s"))
    if not args.no_record:
        record("bench_spectrum_fit.py", figures, notes=[
            f"FitModel(ages=({args.age:g},)): 31 wavelengths x {model.photons} photons at {model.phases} junction "
            "positions; melanin and blood free, age and xi fixed; spectra from pipeline.profile (2e4 photons, seed 77)",
        ])  # fmt: skip


if __name__ == "__main__":
    main()
