"""Experiments, run directories and the study commands, end to end on tiny budgets."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import pandas as pd
import pytest

from surrogate_mdo.cli import main
from surrogate_mdo.errors import InputError
from surrogate_mdo.experiment import DEMO_FILE, load_experiment

TINY = """
name = "tiny"
seed = 3
budget = {budget}
[optimizer]
batch_size = 6
pop_size = 20
generations = 10
gp_restarts = 0
[executor]
kind = "serial"
"""


def _config(tmp_path, budget=40, extra=""):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY.format(budget=budget) + extra)
    return path


def _archive_rows(run_dir):
    """Completed evaluations in the archive (0 while it is being created)."""
    with sqlite3.connect(run_dir / "archive.sqlite") as db:
        tables = {r[0] for r in db.execute("select name from sqlite_master where type='table'")}
        if "evaluations" not in tables:
            return 0
        return db.execute("select count(*) from evaluations where t_completed is not null").fetchone()[0]


def test_shipped_experiments_load():
    for path in (DEMO_FILE, "experiments/microlauncher.toml"):
        exp = load_experiment(path)
        assert exp.problem().n_obj == 3 and exp.budget > 0


def test_small_end_to_end_run_writes_its_tables(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "--config", str(_config(tmp_path, 24)), "--out", str(out), "--no-plots"]) == 0
    for name in ("manifest.json", "archive.sqlite", "evaluations.csv", "pareto.csv",
                 "history.csv", "experiment.toml"):
        assert (out / name).exists(), name
    ev = pd.read_csv(out / "evaluations.csv")
    assert len(ev) == 24
    assert {"payload_kg", "cost_per_launch_musd", "touchdown_speed_mps", "g_perigee",
            "glom_kg", "status"} <= set(ev.columns)
    pareto = pd.read_csv(out / "pareto.csv")
    assert pareto["feasible"].all() if len(pareto) else True
    # a second run into the same directory is refused with a clear message
    with pytest.raises(InputError, match="resume"):
        from surrogate_mdo import study
        study.start(_config(tmp_path, 24), out)


def test_experiment_keeps_one_matern_unless_it_asks_for_two(tmp_path):
    assert load_experiment(_config(tmp_path)).algorithm().gp_kernel == "matern"
    path = tmp_path / "two.toml"
    path.write_text(TINY.format(budget=40).replace("[optimizer]\n", "[optimizer]\ngp_kernel = 'matern+matern'\n"))
    assert load_experiment(path).algorithm().gp_kernel == "matern+matern"


def test_experiment_offers_every_gp_kernel():
    from dataclasses import fields

    from surrogate_mdo.experiment import OptimizerSettings
    from surrogate_mdo.optimizer.surrogate import GP_KERNELS

    field = next(f for f in fields(OptimizerSettings) if f.name == "gp_kernel")
    assert tuple(field.metadata["choices"]) == GP_KERNELS


@pytest.mark.parametrize("text, key", [
    ("budget = 'many'\n", "budget"),
    ("colour = 1\n", "colour"),
    ("[optimizer]\ninfill = 'magic'\n", "optimizer.infill"),
    ("[optimizer]\ngp_kernel = 'rbf'\n", "optimizer.gp_kernel"),
    ("[mission.orbit]\naltitude_m = -5.0\n", "mission.orbit.altitude_m"),
    ("[design_space.variables.diameter_m]\nlower = 2.0\nupper = 1.0\n", "variables.diameter_m"),
])
def test_bad_experiment_is_one_line_naming_the_key(tmp_path, text, key):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    r = subprocess.run([sys.executable, "-m", "surrogate_mdo.cli", "run", "--config", str(path),
                        "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0
    assert key in r.stderr and str(path) in r.stderr


def test_resume_of_a_missing_run_is_a_clear_error(tmp_path):
    r = subprocess.run([sys.executable, "-m", "surrogate_mdo.cli", "resume", str(tmp_path / "none")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "experiment.toml" in r.stderr


def test_killed_run_resumes_to_the_uninterrupted_archive(tmp_path):
    config = _config(tmp_path, 40)
    killed, clean = tmp_path / "killed", tmp_path / "clean"
    cmd = [sys.executable, "-m", "surrogate_mdo.cli", "run", "--config", str(config), "--no-plots",
           "--out"]
    proc = subprocess.Popen(cmd + [str(killed)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline:
        if (killed / "archive.sqlite").exists():
            try:
                if _archive_rows(killed) >= 27:  # past the initial design, inside a cycle
                    break
            except sqlite3.Error:
                pass
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert main(["resume", str(killed), "--no-plots"]) == 0
    assert main(["run", "--config", str(config), "--out", str(clean), "--no-plots"]) == 0
    a = pd.read_csv(killed / "evaluations.csv")
    b = pd.read_csv(clean / "evaluations.csv")
    assert len(a) == len(b) == 40
    cols = [c for c in b.columns if c not in ("evaluation",)]
    pd.testing.assert_frame_equal(a[cols], b[cols])
