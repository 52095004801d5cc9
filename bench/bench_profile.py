"""
Benchmark (issue 4): a full spectral profile, 31 wavelengths x 1e5 photons, one subject, 2 threads.

Required <= 4 s wall time, aim <= 1 s. MCML baselines on one core for the same photons: the issue's
2.0e5 photons/s (about 16 s, so the requirement is 4x MCML) and MCML 1.2.2 as measured on the issue-3
5-layer case (the machines and rates are in bench_transport.py, or give this machine's with
``--mcml-photons-per-s``); each ratio is printed. On a machine slower or faster than the issue's the ratio
to MCML measured there is the fair reading. Prints the wall time of the whole pipeline (model, 31 engine
runs, colour, both fits; no files written) and of the fits alone, best and median of ``--repeats`` runs,
and the same pipeline with a planar junction, for the corrugated junction's cost over the whole profile.
The machine may be shared: quote the numbers with that caveat.

Run: ``python bench/bench_profile.py [--photons 100000] [--threads 2] [--repeats 3] [--mcml-photons-per-s RATE]``
"""

from __future__ import annotations

import argparse
import statistics
import time

from bench_transport import mcml_baselines, mcml_rate  # bench/ is on the path when run as a script
from skinage.pipeline import profile
from skinage.profiles import fit_burley, fit_six_gaussians
from skinage.subject import Subject

REQUIRED_S, AIM_S = 4.0, 1.0  # issue 4, "Speed"
N_WAVELENGTHS = 31  # 400:700:10


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--photons", type=int, default=100_000)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--mcml-photons-per-s", type=mcml_rate, default=None,
                        help="MCML 1.2.2's rate on one core of this machine (default: the stored measurements)")
    args = parser.parse_args()

    subject = Subject()  # SCIENCE.md section 9b default: 30-year-old female forearm, type II
    walls, fits, planar = [], [], []
    for _ in range(args.repeats):
        start = time.perf_counter()
        result = profile(subject, photons=args.photons, seed=1, threads=args.threads, progress=False)
        walls.append(time.perf_counter() - start)
        start = time.perf_counter()
        fit_six_gaussians(result.rgb)
        fit_burley(result.rgb)
        fits.append(time.perf_counter() - start)
        start = time.perf_counter()
        profile(subject, photons=args.photons, seed=1, threads=args.threads, corrugated=False, progress=False)
        planar.append(time.perf_counter() - start)

    best, median = min(walls), statistics.median(walls)
    print(f"subject: {subject}")
    print(f"{N_WAVELENGTHS} wavelengths x {args.photons:.0e} photons, {args.threads} threads, {args.repeats} runs")
    print(f"pipeline wall time: best {best:.2f} s, median {median:.2f} s (of which fits {min(fits):.2f} s)")
    print(f"photons/s through the pipeline: {N_WAVELENGTHS * args.photons / best:.3g}")
    print(f"with a planar junction: best {min(planar):.2f} s; the corrugated junction costs {best / min(planar):.2f}x")
    baselines = mcml_baselines("quoted in issue 4", args.mcml_photons_per_s)
    for name, rate in baselines.items():
        mcml_s = N_WAVELENGTHS * args.photons / rate
        print(f"vs MCML on one core ({name}, {rate:.3g}/s, ~{mcml_s:.1f} s): {mcml_s / best:.1f}x faster")
    if (args.photons, args.threads) != (100_000, 2):
        print(f"the issue's verdicts (<= {REQUIRED_S:g} s, aim <= {AIM_S:g} s) apply to 1e5 photons on 2 threads only")
        return
    print(f"required <= {REQUIRED_S:g} s: {'PASS' if best <= REQUIRED_S else 'FAIL'}; aim <= {AIM_S:g} s: "
          f"{'met' if best <= AIM_S else 'not met'}")


if __name__ == "__main__":
    main()
