"""A run stopped at any moment resumes, through the command line, to the uninterrupted tables.

The stopped runs go through ``tests/helpers/slowed_cli.py``: the real command line with sleeps
at chosen places (and markers naming them), so that a stop lands where the test means it to.
"""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from helpers.tiny import tiny_experiment
from surrogate_mdo.cli import main

HELPER = Path(__file__).parent / "helpers" / "slowed_cli.py"
TINY = tiny_experiment(seed=5, budget=22)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run: its config and its evaluations.csv."""
    root = tmp_path_factory.mktemp("reference")
    config = root / "tiny.toml"
    config.write_text(TINY)
    assert main(["run", "--config", str(config), "--out", str(root / "run"), "--no-plots"]) == 0
    return config, (root / "run" / "evaluations.csv").read_bytes()


def _start(config, out, markers):
    # SIGINT as a terminal delivers it, even when the tests themselves run in a background job
    # (which a shell starts with SIGINT ignored, and a child inherits that)
    return subprocess.Popen([sys.executable, str(HELPER), str(markers), "run", "--config", str(config),
                             "--out", str(out), "--no-plots"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _batch_state(out):
    """(cycle, evaluated, pending) of the newest cycle in the archive, or None."""
    try:
        with sqlite3.connect(f"file:{out / 'archive.sqlite'}?mode=ro", uri=True, timeout=1) as db:
            row = db.execute("SELECT cycle, SUM(status != 'pending'), SUM(status = 'pending') FROM evaluations"
                             " GROUP BY cycle ORDER BY cycle DESC LIMIT 1").fetchone()
    except sqlite3.Error:
        return None
    return row


def _inside_batch(out, min_cycle):
    s = _batch_state(out)
    return s is not None and s[0] >= min_cycle and s[1] > 0 and s[2] > 0


def _marked(markers, name, count=1):
    return markers.exists() and markers.read_text().split().count(name) >= count


def _stop_when(proc, condition, sig, timeout=900):
    deadline = time.monotonic() + timeout
    while not condition():
        assert proc.poll() is None, f"the run ended before it could be stopped: {proc.stderr.read()}"
        assert time.monotonic() < deadline, "the moment to stop never came"
        time.sleep(0.005)
    os.kill(proc.pid, sig)
    proc.wait(timeout=300)
    err = proc.stderr.read()
    proc.stderr.close()
    return proc.returncode, err


def _check_clean_stop(rc, err, sig, out):
    """Ctrl-C and SIGTERM: exit 130/143 and one last line that says how to resume."""
    assert rc == {signal.SIGINT: 130, signal.SIGTERM: 143}[sig], err
    assert "Traceback" not in err, err
    assert f"surrogate-mdo resume {out}" in err.strip().splitlines()[-1], err
    sessions = json.loads((out / "manifest.json").read_text())["sessions"]
    assert sessions[-1]["outcome"] == "interrupted"


def test_kill_9_inside_an_infill_batch_then_cli_resume(reference, tmp_path):
    config, expected = reference
    out = tmp_path / "run"
    proc = _start(config, out, tmp_path / "markers")
    _stop_when(proc, lambda: _inside_batch(out, 1), signal.SIGKILL)
    cycle, evaluated, pending = _batch_state(out)
    assert cycle >= 1 and evaluated > 0 and pending > 0  # it really was stopped inside a batch
    r = subprocess.run([sys.executable, "-m", "surrogate_mdo.cli", "resume", str(out), "--no-plots"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (out / "evaluations.csv").read_bytes() == expected
    sessions = json.loads((out / "manifest.json").read_text())["sessions"]
    assert [s["outcome"] for s in sessions] == ["killed", "finished"]
    # each session names the machine it ran on: a resume elsewhere would continue another's study
    assert all(s["machine"]["cpu_count"] == os.cpu_count() for s in sessions)


def test_ctrl_c_inside_an_infill_batch_stops_cleanly_and_resumes(reference, tmp_path):
    config, expected = reference
    out = tmp_path / "run"
    proc = _start(config, out, tmp_path / "markers")
    rc, err = _stop_when(proc, lambda: _inside_batch(out, 1), signal.SIGINT)
    _check_clean_stop(rc, err, signal.SIGINT, out)
    cycle, evaluated, pending = _batch_state(out)
    assert cycle >= 1 and evaluated > 0 and pending > 0
    assert main(["resume", str(out), "--no-plots"]) == 0
    assert (out / "evaluations.csv").read_bytes() == expected


def _resume_and_compare(out, config, expected):
    if not (out / "experiment.toml").exists():  # stopped before the run was written: it never started
        assert main(["resume", str(out), "--no-plots"]) == 2
        assert main(["run", "--config", str(config), "--out", str(out), "--no-plots", "--force"]) == 0
    else:
        assert main(["resume", str(out), "--no-plots"]) == 0
    assert (out / "evaluations.csv").read_bytes() == expected


@pytest.mark.slow
@pytest.mark.parametrize("phase, sig", [
    ("initial design", signal.SIGKILL), ("initial design", signal.SIGTERM), ("fit", signal.SIGKILL),
    ("fit", signal.SIGINT), ("search", signal.SIGTERM), ("search", signal.SIGKILL),
    ("infill", signal.SIGTERM), ("tables", signal.SIGKILL), ("tables", signal.SIGINT)])
def test_stop_in_every_phase_then_resume(reference, tmp_path, phase, sig):
    config, expected = reference
    out, markers = tmp_path / "run", tmp_path / "markers"
    when = {"initial design": lambda: _inside_batch(out, 0),
            "fit": lambda: _marked(markers, "fit", 2), "search": lambda: _marked(markers, "search", 2),
            "infill": lambda: _inside_batch(out, 2), "tables": lambda: _marked(markers, "tables", 2)}[phase]
    rc, err = _stop_when(_start(config, out, markers), when, sig)
    if sig != signal.SIGKILL:
        _check_clean_stop(rc, err, sig, out)
    _resume_and_compare(out, config, expected)


@pytest.mark.slow
def test_stop_at_random_moments_then_resume(reference, tmp_path):
    """Stops at moments drawn from a fixed generator over a whole slowed run, each resumed."""
    config, expected = reference
    t0 = time.monotonic()
    full = _start(config, tmp_path / "full", tmp_path / "full-markers")
    assert full.wait(timeout=1800) == 0
    full.stderr.close()
    duration = time.monotonic() - t0
    rng = np.random.default_rng(14)
    for i, (fraction, sig) in enumerate(zip(rng.uniform(0.05, 0.98, 6),
                                            rng.choice([signal.SIGKILL, signal.SIGINT, signal.SIGTERM], 6))):
        out = tmp_path / f"run{i}"
        proc = _start(config, out, tmp_path / f"markers{i}")
        t_stop = time.monotonic() + fraction * duration
        _stop_when(proc, lambda: time.monotonic() >= t_stop or proc.poll() is not None, sig)
        if proc.returncode != 0:
            _resume_and_compare(out, config, expected)
