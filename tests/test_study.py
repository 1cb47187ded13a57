"""Experiments, run directories and the study commands, end to end on tiny budgets."""

import subprocess
import sys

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
[optimizer.gp]
restarts = 0
[executor]
kind = "serial"
"""


def _config(tmp_path, budget=40, extra=""):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY.format(budget=budget) + extra)
    return path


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
    # the front is exactly the non-dominated feasible rows (payload maximised, the others minimised)
    from surrogate_mdo.optimizer import non_dominated
    feasible = ev[ev["feasible"]]
    F = feasible[["payload_kg", "cost_per_launch_musd", "touchdown_speed_mps"]].to_numpy() * [-1, 1, 1]
    assert sorted(pareto["evaluation"]) == sorted(feasible["evaluation"].to_numpy()[non_dominated(F)])
    # a second run into the same directory is refused with a clear message
    with pytest.raises(InputError, match="resume"):
        from surrogate_mdo import study
        study.start(_config(tmp_path, 24), out)


def test_experiment_defaults_are_the_optimizers_own(tmp_path):
    from surrogate_mdo.experiment import OptimizerSettings, surrogate_algorithm
    from surrogate_mdo.optimizer import SurrogateNSGA2

    assert surrogate_algorithm(OptimizerSettings()) == SurrogateNSGA2()
    path = tmp_path / "one.toml"
    path.write_text(TINY.format(budget=40).replace("[optimizer.gp]\n", "[optimizer.gp]\nkernel = 'matern'\n"))
    algorithm = load_experiment(path).algorithm()
    assert algorithm.gp.kernel == "matern" and algorithm.gp.restarts == 0 and algorithm.batch_size == 6


@pytest.mark.parametrize("name, module, offered", [("kernel", "gp", "GP_KERNELS"), ("select", "gp", "GP_SELECTIONS"),
                                                   ("constraint_warp", "surrogate", "CONSTRAINT_WARPS")])
def test_experiment_offers_every_gp_choice(name, module, offered):
    from dataclasses import fields
    from importlib import import_module

    from surrogate_mdo.experiment import GPSection

    field = next(f for f in fields(GPSection) if f.name == name)
    assert tuple(field.metadata["choices"]) == getattr(import_module(f"surrogate_mdo.optimizer.{module}"), offered)


@pytest.mark.parametrize("text, key", [
    ("budget = 'many'\n", "budget"),
    ("colour = 1\n", "colour"),
    ("[optimizer.infill]\ncriterion = 'magic'\n", "optimizer.infill.criterion"),
    ("[optimizer.gp]\nkernel = 'rbf'\n", "optimizer.gp.kernel"),
    ("[optimizer.gp]\nselect = 'aic'\n", "optimizer.gp.select"),
    ("[optimizer.gp]\nconstraint_warp = 'log'\n", "optimizer.gp.constraint_warp"),
    ("[optimizer]\ngp_restarts = 2\n", "optimizer.gp_restarts"),
    ("[optimizer]\ninfill = 'hvi_lcb'\n", "optimizer.infill"),
    ("[optimizer.trust_region]\nradius_max = 3.0\n", "optimizer.trust_region.radius_max"),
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


def test_a_return_to_launch_site_run_folder_describes_the_same_space(tmp_path):
    """The run's copy of its design space, read back in the run's recovery mode, is the space
    the run started with (the RTLS space, not the downrange one), so that it resumes."""
    from surrogate_mdo.experiment import load_experiment
    from surrogate_mdo.run_folder import CONFIG, populate
    config = tmp_path / "rtls.toml"
    config.write_text('name = "r"\nbudget = 10\n[mission.recovery]\nmode = "rtls"\n')
    run = tmp_path / "run"
    run.mkdir()
    populate(run, config, {})
    again = load_experiment(run / CONFIG)
    assert again.space == load_experiment(config).space
    assert again.space.mode == "rtls" and "boostback_delay_s" in again.space.names
