"""
Benchmark: the six-Gaussian fit (:func:`skinage.profiles.fit_six_gaussians`) against the search it replaced.

Profiles: Monte Carlo profiles of skin types I, III and VI at ages 20, 50 and 80, five and three layers
(18 in all; ``--photons`` per wavelength, 400-700 nm every 20 nm, seed 1). Each is fitted by

- the baseline: ``fit_six_gaussians`` as of commit ``BASELINE_COMMIT``, loaded from git (NNLS on every ring,
  scipy ``least_squares`` with trust-region reflective steps on the 3 x 1000-row projected residual);
- the package's current fit.

Prints, per profile, the best of ``--repeats`` wall-clock times of each (alternating, so both see the same
load) and their objectives (the sum over channels of the squared relative errors ``fit_error``); the current
fit must reach the baseline's objective to 1 part in 1e6. Recorded: the mean and the largest of the
per-profile best times, each beside the baseline's, the worst objective ratio (minus 1) and fit-error
difference, and the machine's load average before the timing.

BLAS threads: ``--blas-threads N`` sets ``OPENBLAS_NUM_THREADS`` before numpy loads (default 1; ``default``
leaves OpenBLAS its own choice), and ``--busy`` keeps one more process spinning beside the timing, as on a
machine shared with other work. The machine may be shared anyway: quote the numbers with that caveat.

Each run appends a dated record (machine, commit, command, every figure with its baseline and their
ratio) to ``bench/RESULTS.md`` (see ``results.py``); ``--no-record`` only prints.

Run: ``python bench/bench_fit.py [--photons 20000] [--repeats 5] [--blas-threads 1|default] [--busy] [--no-record]``
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
import types
from pathlib import Path

from results import Figure, record  # bench/ is on the path when run as a script

BASELINE_COMMIT = "c332aaa3e29500b3cbcc60c814658f87478a08ee"  # the last commit with the least-squares search
SUBJECTS = [(skin_type, age) for skin_type in ("I", "III", "VI") for age in (20, 50, 80)]
LAYERS = (5, 3)
OBJECTIVE_RTOL = 1e-6


def baseline_fit():
    """``fit_six_gaussians`` from ``skinage/profiles.py`` at ``BASELINE_COMMIT`` (git show), as a function."""
    source = subprocess.run(
        ["git", "-C", str(Path(__file__).resolve().parent), "show", f"{BASELINE_COMMIT}:python/skinage/profiles.py"],
        check=True, capture_output=True, text=True, timeout=60,
    ).stdout  # fmt: skip
    module = types.ModuleType("skinage_profiles_baseline")
    sys.modules[module.__name__] = module  # dataclasses look their module up
    exec(compile(source, f"profiles.py@{BASELINE_COMMIT[:7]}", "exec"), module.__dict__)
    return module.fit_six_gaussians


def timed(fit, rgb) -> tuple[float, object]:
    """Wall time (s) of one fit, and the fit."""
    start = time.perf_counter()
    result = fit(rgb)
    return time.perf_counter() - start, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--photons", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--blas-threads", default="1", help="OPENBLAS_NUM_THREADS for the run, or 'default'")
    parser.add_argument("--busy", action="store_true", help="spin one more process beside the timing")
    parser.add_argument("--no-record", action="store_true", help="print only; do not append to bench/RESULTS.md")
    args = parser.parse_args()
    if args.blas_threads != "default":
        os.environ["OPENBLAS_NUM_THREADS"] = args.blas_threads  # before numpy loads
    import numpy as np

    from skinage.pipeline import profile
    from skinage.profiles import fit_six_gaussians
    from skinage.subject import Subject

    old_fit = baseline_fit()
    print(f"{len(SUBJECTS) * len(LAYERS)} profiles, {args.photons} photons per wavelength, 400:700:20 nm")
    profiles = {
        f"type {t}, {age} y, {n} layers": profile(Subject(skin_type=t, age_years=age), n_layers=n,
                                                  photons=args.photons, wavelength_nm="400:700:20").rgb
        for t, age in SUBJECTS for n in LAYERS
    }  # fmt: skip
    load = os.getloadavg()[0]  # other work on the machine, before the timing
    busy = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if args.busy else None
    try:
        rows = []
        for name, rgb in profiles.items():
            old_s = new_s = float("inf")
            for _ in range(args.repeats):
                t, old = timed(old_fit, rgb)
                old_s = min(old_s, t)
                t, new = timed(fit_six_gaussians, rgb)
                new_s = min(new_s, t)
            old_f, new_f = np.sum(old.fit_error**2), np.sum(new.fit_error**2)
            error_diff = np.max(np.abs(new.fit_error - old.fit_error) / old.fit_error)
            rows.append((old_s, new_s, new_f / old_f, error_diff))
            print(f"{name:24s} baseline {old_s * 1e3:7.1f} ms  current {new_s * 1e3:6.1f} ms  "
                  f"{old_s / new_s:5.1f}x  objective ratio {new_f / old_f:.12f}  fit errors within {error_diff:.1e}")
    finally:
        if busy is not None:
            busy.terminate()
            busy.wait()
    old_s, new_s, objective, error_diff = (np.array(column) for column in zip(*rows))
    worst = objective.max()
    verdict = "meets" if worst <= 1 + OBJECTIVE_RTOL else "MISSES"
    print(f"mean {new_s.mean() * 1e3:.1f} ms per fit against {old_s.mean() * 1e3:.1f} ms "
          f"({old_s.mean() / new_s.mean():.1f}x); slowest {new_s.max() * 1e3:.1f} ms "
          f"against {old_s.max() * 1e3:.1f} ms")
    print(f"worst objective ratio current / baseline {worst:.12f} ({verdict} <= 1 + {OBJECTIVE_RTOL:g}); "
          f"fit errors agree within {error_diff.max():.1e} (relative)")
    baseline = f"least-squares search of {BASELINE_COMMIT[:7]}"
    figures = [
        Figure("six-Gaussian fit, mean of the per-profile best", new_s.mean() * 1e3, "ms", baseline,
               old_s.mean() * 1e3, higher_is_better=False),
        Figure("six-Gaussian fit, slowest profile's best", new_s.max() * 1e3, "ms", baseline, old_s.max() * 1e3,
               higher_is_better=False),
        Figure("objective, current / baseline - 1, worst profile", worst - 1.0, "1"),
        Figure("fit error, largest relative difference", error_diff.max(), "1"),
    ]
    if not args.no_record:
        record("bench_fit.py", figures, [
            f"{len(rows)} profiles (types I, III, VI at 20, 50, 80 years; 5 and 3 layers), {args.photons} photons "
            f"per wavelength, 400:700:20 nm; best of {args.repeats} per fit, wall clock, alternating",
            f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}"
            + ("; one more process spinning beside the timing" if busy is not None else ""),
            f"load average (1 min) before the timing: {load:.1f}",
        ])


if __name__ == "__main__":
    main()
