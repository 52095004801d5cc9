"""``skinage database build`` as a user runs it: real processes killed and resumed, local and remote Dask
clusters (a worker killed mid-build), interrupts, and bad input.

Every build here is compared with an uninterrupted in-process build of the same command into another
path, variable by variable and bit for bit (NaN equal to NaN, text equal). Processes are started in
their own sessions and killed by process group in ``finally`` blocks; every wait is bounded.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from interrupt import sigint_default

import skinage
from skinage.cli import main

pytest.importorskip("zarr")
pytest.importorskip("xarray")
pytest.importorskip("distributed")

import xarray as xr  # noqa: E402
import zarr  # noqa: E402

# 6 cells in 3 scattering groups (age changes the scattering), 3 wavelengths, few photons.
GRID = ["--skin-types", "I", "--ages", "20,50,80", "--xi", "0,1", "--wavelengths", "450,550,650",
        "--photons", "2000", "--seed", "3"]  # fmt: skip
N_CELLS = 6
CLI = [sys.executable, "-m", "skinage.cli"]
# The package's parent first on the path: subprocesses (and Dask workers) import this very skinage.
ENV = {
    **os.environ,
    "PYTHONPATH": os.pathsep.join(
        [str(Path(skinage.__file__).resolve().parent.parent), *filter(None, [os.environ.get("PYTHONPATH")])]
    ),
}
BUILD_TIMEOUT_S = 240


def _build_command(out: Path, *extra: str) -> list[str]:
    return [*CLI, "database", "build", "--out", str(out), *GRID, "--quiet", *extra]


def _start(command: list[str], **kwargs) -> subprocess.Popen:
    """A child in its own session (its process group is killed as a whole), SIGINT as Ctrl-C."""
    return subprocess.Popen(command, env=ENV, start_new_session=True, preexec_fn=sigint_default, **kwargs)


def _kill_group(proc: subprocess.Popen) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)
    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.wait(timeout=30)


def _session_processes(sid: int) -> list[int]:
    """Live (not zombie) processes of a session: what a command left behind."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            fields = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[3]) == sid:
            found.append(int(entry))
    return found


def _no_leftovers(sid: int, within_s: float = 10.0) -> list[int]:
    deadline = time.monotonic() + within_s
    while (left := _session_processes(sid)) and time.monotonic() < deadline:
        time.sleep(0.2)
    return left


def _complete(out: Path) -> int:
    """Cells whose ``complete`` flag is set; 0 while the store does not exist or is not readable yet."""
    try:
        return int(np.count_nonzero(zarr.open_group(out, mode="r")["complete"][...]))
    except Exception:  # noqa: BLE001 - not there yet
        return 0


def _complete_files(out: Path) -> int:
    """The same count, cheaply, for polling: a set flag is a chunk file of ``complete`` (an unset one is not stored)."""
    try:
        return sum(len([f for f in files if not f.endswith(".partial")]) for _, _, files in os.walk(out / "complete" / "c"))
    except OSError:
        return 0


def _wait_for(predicate, proc: subprocess.Popen, timeout_s: float = BUILD_TIMEOUT_S, poll_s: float = 0.05) -> bool:
    """Poll until ``predicate()``; False when the process ended first."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return True
        if proc.poll() is not None:
            return bool(predicate())
        time.sleep(poll_s)
    raise AssertionError("timed out waiting")


def _assert_same(store: Path, reference: Path, only_complete: bool = False) -> None:
    """Every variable and coordinate equal to the reference's, bit for bit; ``only_complete``: its complete cells."""
    a = xr.open_zarr(store, consolidated=True).load()
    b = xr.open_zarr(reference, consolidated=True).load()
    assert sorted(a.variables) == sorted(b.variables)
    assert a.attrs == b.attrs
    mask = a["complete"].values if only_complete else np.ones(a["complete"].shape, bool)
    assert only_complete or mask.all()
    for name in a.variables:
        x, y = a[name].values, b[name].values
        if only_complete and a[name].dims[:5] == b["complete"].dims:
            x, y = x[mask], y[mask]
        assert x.dtype == y.dtype, name
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), name


def _verify_lines(out: Path, capsys) -> tuple[int, list[str]]:
    capsys.readouterr()
    code = main(["database", "verify", str(out)])
    return code, capsys.readouterr().err.splitlines()


def _tree_hash(root: Path) -> str:
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*")):
        digest.update(str(path.relative_to(root)).encode())
        if path.is_file():
            digest.update(path.read_bytes())
    return digest.hexdigest()


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    """The uninterrupted build, in this process (the same command as every other build here)."""
    out = tmp_path_factory.mktemp("reference") / "db.zarr"
    assert main(["database", "build", "--out", str(out), *GRID, "--quiet"]) == 0
    return out


def test_killed_or_interrupted_at_any_moment_the_resumed_build_gives_the_same_store(reference, tmp_path, capsys):
    # One store, one command run again and again: SIGKILLed early (importing), while creating the store, and
    # after its first cell (a second build meanwhile is refused); then SIGTERM and Ctrl-C (SIGINT) after a
    # further cell each (exit 143 / 130, one line). After each, verify sees only absent cells (never a torn
    # one), every complete cell equals the reference's and every cell written before the signal stays; the
    # run to the end equals the uninterrupted build bit for bit and leaves no temporary (chunk or store).
    out = tmp_path / "db.zarr"
    creating = lambda: any(p.name.startswith(".db.zarr.") for p in tmp_path.iterdir())  # noqa: E731
    moments = [
        ("early", signal.SIGKILL, None),
        ("creating the store", signal.SIGKILL, creating),
        ("first cell", signal.SIGKILL, "a new cell"),
        ("a further cell", signal.SIGTERM, "a new cell"),
        ("a further cell", signal.SIGINT, "a new cell"),
    ]
    stopped = []
    for name, signum, moment in moments:
        before = _complete(out)
        if moment == "a new cell":
            moment = lambda: _complete_files(out) > before  # noqa: E731
        proc = _start(_build_command(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            if moment is None:
                time.sleep(0.5)
            elif not _wait_for(moment, proc, poll_s=0.002 if name == "creating the store" else 0.01):
                assert proc.wait(timeout=30) == 0, proc.stderr.read()
                continue  # it finished first (a fast machine): nothing to stop at this moment
            if name == "first cell":  # a second build of the store meanwhile is refused: the first holds the lock
                capsys.readouterr()
                assert main(["database", "build", "--out", str(out), *GRID, "--quiet"]) == 2
                assert "no other build is writing" in capsys.readouterr().err
            written = _complete_files(out)  # cells seen written when the signal is sent: all must stay
            (os.killpg if signum == signal.SIGKILL else os.kill)(proc.pid, signum)
            stdout, stderr = proc.communicate(timeout=30)
        finally:
            _kill_group(proc)
        if proc.returncode == 0 and _complete(out) == N_CELLS:
            break  # it finished just before the signal: nothing was stopped
        if signum == signal.SIGKILL:
            assert proc.returncode == -signal.SIGKILL
        else:
            assert proc.returncode == 128 + signum, stderr
            assert stderr.splitlines() == ["terminated" if signum == signal.SIGTERM else "interrupted"], stderr
            assert stdout == ""
        stopped.append((name, signum.name, _complete(out)))
        if not out.exists():
            assert name in ("early", "creating the store"), name  # the store appears whole or not at all
            continue
        assert _complete(out) >= written
        code, lines = _verify_lines(out, capsys)
        assert code in (0, 1) and all(line.endswith(": absent") for line in lines), lines
        assert len(lines) == N_CELLS - _complete(out)
        _assert_same(out, reference, only_complete=True)
        if name == "first cell":  # a chunk half-written under zarr's temporary name, as a kill can leave one
            chunk = next(p for p in (out / "reflectance_diffuse").rglob("*") if p.is_file() and p.name != "zarr.json")
            chunk.with_name(chunk.name + ".1f2e3d4c.partial").write_bytes(b"torn")
    assert [n for n, *_ in stopped][:1] == ["early"] and len(stopped) >= 4, stopped
    result = subprocess.run(_build_command(out), env=ENV, capture_output=True, text=True, timeout=BUILD_TIMEOUT_S)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    _assert_same(out, reference)
    assert list(out.rglob("*.partial")) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["db.zarr"]  # no creation temporary either
    assert _verify_lines(out, capsys) == (0, [])


def test_local_cluster_ctrl_c_ends_quickly_and_a_resumed_build_equals_the_in_process_one(reference, tmp_path):
    # Ctrl-C at a terminal signals the whole process group (the workers too): the build ends within a few
    # seconds with 130 and one line, leaving no worker process; the same command then completes the store on
    # two workers (both runs' cells computed by workers) and it equals the in-process build bit for bit.
    out = tmp_path / "db.zarr"
    out.mkdir()  # an empty folder is a new store (created beside it and renamed onto it)
    proc = _start(_build_command(out, "--workers", "2"), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert _wait_for(lambda: _complete(out) >= 1, proc)
        assert proc.poll() is None  # a group takes seconds: the build is still running
        start = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=30)
        took = time.monotonic() - start
        assert proc.returncode == 130, stderr
        assert stderr.splitlines() == ["interrupted"] and stdout == ""
        assert took < 15.0, took  # the close is bounded (5 s per client and cluster; 2 loaded cores)
        assert _no_leftovers(proc.pid) == []
    finally:
        _kill_group(proc)
    assert _complete(out) >= 1
    _assert_same(out, reference, only_complete=True)
    kept = _complete(out)
    command = [c for c in _build_command(out, "--workers", "2") if c != "--quiet"]
    result = subprocess.run(command, env=ENV, capture_output=True, text=True, timeout=BUILD_TIMEOUT_S)
    assert result.returncode == 0 and result.stderr == "", result.stderr  # nothing from distributed
    summary = result.stdout.splitlines()  # without --quiet, off a terminal: the summary line only
    assert len(summary) == 1, summary
    assert summary[0].startswith(f"{N_CELLS - kept} cells computed, {kept} already complete"), summary
    _assert_same(out, reference)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_text(path: Path, text: str, procs: list[subprocess.Popen], timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.exists() and text in path.read_text(errors="replace"):
            return
        for proc in procs:
            assert proc.poll() is None, path.read_text(errors="replace")
        time.sleep(0.1)
    raise AssertionError(f"{path.name}: no {text!r} within {timeout_s} s")


def test_scheduler_cluster_survives_a_killed_worker_and_equals_the_local_build(reference, tmp_path):
    # A scheduler and two workers as a user starts them (no nanny: a killed worker stays dead); the build
    # runs on them; once a first cell is written one worker is SIGKILLed; the scheduler reruns its group on
    # the other, the build exits 0 and the store equals the in-process build bit for bit.
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    procs: list[subprocess.Popen] = []
    logs = []
    try:
        scheduler_log = tmp_path / "scheduler.log"
        with scheduler_log.open("w") as log:
            procs.append(_start([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                 "--port", str(port), "--no-dashboard"], stdout=log, stderr=log, cwd=tmp_path))  # fmt: skip
        _wait_for_text(scheduler_log, "Scheduler at:", procs)
        for k in range(2):
            logs.append(tmp_path / f"worker{k}.log")
            with logs[-1].open("w") as log:
                procs.append(_start([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                                     "--no-nanny", "--no-dashboard", "--local-directory", str(tmp_path / f"w{k}")],
                                    stdout=log, stderr=log, cwd=tmp_path))  # fmt: skip
        for log_path in logs:
            _wait_for_text(log_path, "Registered to:", procs)
        out = tmp_path / "db.zarr"
        build = _start(_build_command(out, "--scheduler", address), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        procs.append(build)
        assert _wait_for(lambda: _complete(out) >= 1, build)
        victim = procs[1]
        os.killpg(victim.pid, signal.SIGKILL)
        assert victim.wait(timeout=30) == -signal.SIGKILL
        stdout, stderr = build.communicate(timeout=BUILD_TIMEOUT_S)
        assert build.returncode == 0, stderr
        assert stderr == "" and stdout == ""
        assert procs[2].poll() is None  # the other worker carried on
        _assert_same(out, reference)
        # The scheduler lost mid-build: one line naming it, exit 1, the cells written kept.
        out = tmp_path / "lost.zarr"
        build = _start(_build_command(out, "--scheduler", address), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        procs.append(build)
        assert _wait_for(lambda: _complete(out) >= 1, build)
        os.killpg(procs[0].pid, signal.SIGKILL)
        stdout, stderr = build.communicate(timeout=60)
        assert build.returncode == 1, stderr
        assert stderr.splitlines() == [
            f"error: --scheduler='{address}': the connection to the Dask scheduler was lost; the cells written are "
            "kept: run the same command to continue"
        ]  # fmt: skip
        assert _complete(out) >= 1
        _assert_same(out, reference, only_complete=True)
    finally:
        for proc in reversed(procs):
            _kill_group(proc)


# Bad input: one line naming the flag as typed, exit 2, and an existing store left byte for byte.

BAD = [
    (["--skin-types", "VII"], "--skin-types='VII'"),
    (["--skin-types", "I,I"], "--skin-types='I,I'"),
    (["--sites", "elbow"], "--sites='elbow'"),
    (["--sites", "forearm,forearm"], "--sites='forearm,forearm'"),
    (["--sexes", "x"], "--sexes='x'"),
    (["--ages", "80:20:10"], "--ages='80:20:10'"),
    (["--ages", ""], "--ages=''"),
    (["--ages", "10,30"], "[20, 80]"),
    (["--ages", "20:90:10"], "[20, 80]"),
    (["--ages", "20,20"], "--ages='20,20'"),
    (["--ages", "50,20"], "--ages='50,20'"),
    (["--xi", "2"], "[0, 1]"),
    (["--xi", "0,0"], "--xi='0,0'"),
    (["--photons", "1"], "--photons=1"),
    (["--wavelengths", "400:300:10"], "--wavelengths='400:300:10'"),
    (["--workers", "0"], "--workers=0"),
    (["--workers", "abc"], "--workers='abc'"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "--workers=2"),
    (["--scheduler", "foo"], "--scheduler='foo'"),
    (["--scheduler", "tcp://127.0.0.1:99999"], "--scheduler="),
    (["--scheduler", "tcp://127.0.0.1:1"], "--scheduler='tcp://127.0.0.1:1'"),
    (["--ages", "20,50"], "--out="),  # another grid
    (["--photons", "3000"], "--out="),  # another photon count
    (["--planar"], "--out="),  # another DEJ
]


@pytest.fixture(scope="module")
def existing(reference, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("existing") / "db.zarr"
    shutil.copytree(reference, out)
    return out


@pytest.mark.parametrize(("extra", "named"), BAD, ids=[" ".join(e) or "empty" for e, _ in BAD])
def test_bad_input_is_one_line_and_leaves_an_existing_store_unchanged(existing, capsys, extra, named):
    before = _tree_hash(existing)
    capsys.readouterr()
    start = time.monotonic()
    code = main(["database", "build", "--out", str(existing), *GRID, "--quiet", *extra])
    took = time.monotonic() - start
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out == "" and len(captured.err.splitlines()) == 1, captured.err
    assert captured.err.startswith("error: ") and named in captured.err, captured.err
    assert took < 10.0  # an unreachable scheduler is refused at once (connection refused) or in 5 s
    assert _tree_hash(existing) == before


def test_out_that_is_not_a_store_is_refused(reference, tmp_path, capsys):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    other_schema = tmp_path / "schema.zarr"
    shutil.copytree(reference, other_schema)
    meta = json.loads((other_schema / "zarr.json").read_text())
    meta["attributes"]["skinage_schema_version"] = 99
    (other_schema / "zarr.json").write_text(json.dumps(meta))
    cases = (
        (a_file, "this path is a file"),
        (a_file / "db.zarr", "a path where a folder can be created"),
        (foreign, "a skinage database"),
        (other_schema, "schema 1"),
    )
    for out, accepted in cases:
        before = _tree_hash(tmp_path)
        capsys.readouterr()
        assert main(["database", "build", "--out", str(out), *GRID, "--quiet"]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: --out='{out}") and accepted in err and len(err.splitlines()) == 1, err
        assert _tree_hash(tmp_path) == before


def test_a_worker_running_another_skinage_is_refused():
    # The client's version travels with every task: a worker of another version computes nothing.
    import pickle

    from skinage.database import build
    from skinage.database.cells import Axes
    from skinage.database.compute import Settings, plan

    settings = Settings(wavelength_nm=(450.0, 550.0, 650.0), photons=2000)
    group = plan(Axes(skin_type=("I",), age=(20.0,), xi=(0.0,)).cells(), settings)[0]
    with pytest.raises(build._WorkerVersionError) as err:
        build._compute_on_worker(group, settings, skinage.__version__ + ".other")
    assert str(pickle.loads(pickle.dumps(err.value))) == skinage.__version__  # it travels back from a worker
