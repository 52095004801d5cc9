"""
Benchmark: ``skinage mcml`` with all of MCML's arrays against MCML 1.2.2 itself, on the five-layer skin case.

The case of ``bench_transport.py`` (five layers at 550 nm, g = 0, air above and below, planar) as an
MCML input file: 0.01 mm bins, 800 depth bins x 200 rings x 1 angle bin, so every run fills A_rz
(200 x 800), Rd_ra and Tt_ra besides the 1-D arrays, and writes them to its ``.mco``. Times, wall
clock around the whole process (parse, transport, file), best of ``--repeats``, side by side in
each round:

- MCML 1.2 given with ``--mcml PATH`` (the Wang-Jacques source built with ``gcc -O3 -march=native``;
  one core, as it is single-threaded);
- ``skinage mcml``'s Rust core (``mcml::run_file``, through the example ``mcml_file``; the CLI adds
  the interpreter's start) on 1 and 2 threads.

Figures: photons/s of each, and skinage's ratio to MCML (1 thread: per core; 2 threads: the
machine's two cores against MCML's one). Targets: at least 6x per core (aim 10x) and 11x on two
cores. Without ``--mcml`` only skinage's rates are printed and recorded. Rd of each is printed (MCML
and skinage differ by their random numbers only). The machine may be shared: quote the numbers with
that caveat.

Each run appends a dated record to ``bench/RESULTS.md`` (see ``results.py``); ``--no-record`` only
prints. The example is built first (``cargo build --release``), outside the timing.

Run: ``python3 bench/bench_mcml.py [--mcml PATH] [--photons 1000000] [--repeats 3] [--no-record]``
"""

from __future__ import annotations

import argparse
import re
import resource
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from results import Figure, record  # bench/ is on the path when run as a script

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "target" / "release" / "examples" / "mcml_file"
REQUIRED = {1: 6.0, 2: 11.0}  # skinage mcml over MCML 1.2.2 on one core
AIM_PER_CORE = 10.0
# (eta, mu_a, mu_s in cm^-1, g, d in cm): the five-layer skin case of bench_transport.py in MCML's units.
LAYERS = [(1.53, 2.0, 60.0, 0.0, 0.002), (1.34, 8.0, 60.0, 0.0, 0.008), (1.395, 2.5, 35.0, 0.0, 0.018),
          (1.39, 1.5, 30.0, 0.0, 0.182), (1.44, 0.3, 15.0, 0.0, 0.59)]


def mci_text(photons: int) -> str:
    """The case as an MCML 1.2 input file (one run, ASCII output skin5.mco)."""
    rows = "\n".join(" ".join(f"{v:g}" for v in layer) for layer in LAYERS)
    return (f"1.0\n1\nskin5.mco A\n{photons}\n0.001 0.001\n800 200 1\n{len(LAYERS)}\n1.0\n{rows}\n1.0\n")


def rd_of_mco(path: Path) -> float:
    """Diffuse reflectance from an .mco's RAT block."""
    m = re.search(r"^\s*(\S+)\s+#Diffuse reflectance", path.read_text(), re.MULTILINE)
    if m is None:
        raise RuntimeError(f"no diffuse reflectance in {path}")
    return float(m.group(1))


def timed(cmd: list[str], cwd: Path) -> tuple[float, float]:
    """(wall-clock seconds, CPU seconds: user + system of the process and its threads)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--mcml", metavar="PATH", default=None, help="an MCML 1.2 executable (the baseline)")
    parser.add_argument("--photons", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--no-record", action="store_true", help="print only; do not append to bench/RESULTS.md")
    args = parser.parse_args()
    mcml = None if args.mcml is None else shutil.which(args.mcml)
    if args.mcml is not None and mcml is None:
        parser.error(f"--mcml: {args.mcml!r} is not an executable")
    subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "skinage-mc", "--example", "mcml_file"], cwd=ROOT, check=True)
    best: dict[str, float] = {}
    best_cpu: dict[str, float] = {}
    rd: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "skin5.mci").write_text(mci_text(args.photons))
        for _ in range(args.repeats):
            runs = {f"skinage mcml, {t} thread{'s' if t > 1 else ''}": [str(EXAMPLE), "skin5.mci", f"out{t}", str(t)] for t in (1, 2)}
            if mcml is not None:
                runs = {"MCML 1.2.2": [mcml, "skin5.mci"], **runs}
            for name, cmd in runs.items():
                wall, cpu = timed(cmd, folder)
                best[name] = min(best.get(name, float("inf")), wall)
                best_cpu[name] = min(best_cpu.get(name, float("inf")), cpu)
                out = folder / "skin5.mco" if name.startswith("MCML") else folder / cmd[2] / "skin5.mco"
                rd[name] = rd_of_mco(out)
    rates = {name: args.photons / s for name, s in best.items()}
    figures = []
    base = rates.get("MCML 1.2.2")
    for name, rate in rates.items():
        print(f"{name:24s} {best[name]:7.3f} s  {rate:.3e} photons/s  Rd {rd[name]:.6f}"
              + (f"  {rate / base:5.2f}x MCML" if base and not name.startswith("MCML") else ""))
        if name.startswith("MCML"):
            figures.append(Figure(name, rate, "photons/s"))
            continue
        figures.append(Figure(name, rate, "photons/s", "MCML 1.2.2, one core, same run" if base else None, base))
    cpu_notes = []
    if base:
        # CPU time per photon, the per-core comparison least disturbed by other work on a shared host.
        one = best_cpu["skinage mcml, 1 thread"]
        cpu_ratio = best_cpu["MCML 1.2.2"] / one
        print(f"CPU time: MCML {best_cpu['MCML 1.2.2']:.3f} s, skinage 1 thread {one:.3f} s: {cpu_ratio:.2f}x per core")
        cpu_notes.append(f"CPU time (user + system, best of the rounds): MCML {best_cpu['MCML 1.2.2']:.3f} s, skinage mcml on 1 thread "
                         f"{one:.3f} s, {cpu_ratio:.2f}x per core")
        figures.append(Figure("skinage mcml, 1 thread, CPU time", one, "s", "MCML 1.2.2, CPU time", best_cpu["MCML 1.2.2"],
                              higher_is_better=False))
        for t in (1, 2):
            ratio = rates[f"skinage mcml, {t} thread{'s' if t > 1 else ''}"] / base
            aim = f", aim {AIM_PER_CORE:g}x" if t == 1 else ""
            print(f"{t} thread(s): {ratio:.2f}x MCML [{'meets' if ratio >= REQUIRED[t] else 'BELOW'} the required {REQUIRED[t]:g}x{aim}]")
    if not args.no_record:
        record("bench_mcml.py", figures, [
            f"{args.photons} photons, one run of the five-layer skin case as an .mci (0.01 mm bins, 800 depth x 200 rings x 1 angle: "
            "A_rz, Rd_ra, Tt_ra recorded and written); wall clock of the whole process, best of "
            f"{args.repeats} rounds, each round MCML then skinage on 1 and 2 threads",
            "MCML: " + (f"{args.mcml} (the Wang-Jacques source, gcc -O3 -march=native)" if mcml else "not run"),
            "Rd: " + ", ".join(f"{name} {value:.6f}" for name, value in rd.items()),
            f"required: {REQUIRED[1]:g}x MCML per core (aim {AIM_PER_CORE:g}x), {REQUIRED[2]:g}x on two cores",
            *cpu_notes,
        ])


if __name__ == "__main__":
    main()
