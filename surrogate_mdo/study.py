"""A launcher MDO study on disk: start, resume, and the tables of a run folder.

The folder's contents are described in ``run_folder``. A run can be stopped at any moment (kill
-9, Ctrl-C, SIGTERM, a power loss) and ``resume`` finishes it with the archive, and so the
tables, that an uninterrupted run would have written. One process at a time works in a folder.
"""

from __future__ import annotations

import math
import os
import socket
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pandas as pd

from surrogate_mdo import run_folder as rf
from surrogate_mdo.environment import machine, package_versions
from surrogate_mdo.errors import InputError
from surrogate_mdo.experiment import Experiment, load_experiment
from surrogate_mdo.run_folder import ARCHIVE, CONFIG

KEY_OUTPUTS = ("glom_kg", "length_m", "diameter_m", "length_to_diameter", "perigee_km",
               "apogee_km", "eccentricity", "inclination_deg", "max_q_kpa", "max_axial_g",
               "touchdown_vertical_speed_mps", "touchdown_horizontal_speed_mps",
               "landing_downrange_km", "recovery_propellant_left_kg", "price_per_launch_musd",
               "stage1_inert_ratio", "stage2_inert_ratio")


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM stopped a run; the message says how to resume it."""


def _iso(t: float) -> str:
    return datetime.fromtimestamp(t, timezone.utc).isoformat(timespec="seconds")


def locked(run_dir: Path):
    """``with locked(run_dir):`` works in the folder alone, or raises ``Locked`` naming the holder."""
    from surrogate_mdo.optimizer.lock import FileLock
    return FileLock(run_dir, lock_path=run_dir / rf.LOCK)


# ------------------------------------------------------------------ start / resume

def reference_point(exp: Experiment) -> np.ndarray:
    """Fixed in advance from the bounds and limits, so that hypervolumes of runs compare:
    payload at its lower bound, a cost of twice the baseline's, the critical touchdown speed x 10."""
    from surrogate_mdo.true_model import evaluate
    base = evaluate(exp.space.baseline(), exp.mission, reusable=exp.reusable)
    cost = 2.0 * base.cost_per_launch_musd if base.ok else 100.0
    ref = [-exp.space["payload_mass_kg"].lower, cost]
    if exp.reusable:
        ref.append(10.0 * exp.mission.recovery.critical_touchdown_speed_mps)
    return np.array(ref)


def start(config_path: str | Path, run_dir: str | Path, *, seed: int | None = None,
          budget: int | None = None, executor: str | None = None, workers: int | None = None,
          force: bool = False, display=None):
    """Start a run in ``run_dir`` from an experiment file, with optional command-line overrides.
    A folder that holds anything is refused unless ``force`` (which the manifest records)."""
    config_path = Path(config_path)
    load_experiment(config_path)  # validates before anything is written
    run_dir = Path(run_dir)
    remove = rf.check_free(run_dir, force)
    run_dir.mkdir(parents=True, exist_ok=True)
    with locked(run_dir):
        remove = rf.check_free(run_dir, force)  # again, now that no one else can write here
        from surrogate_mdo.optimizer import Archive
        for name in remove:
            (run_dir / name).unlink(missing_ok=True)
        # the archive first and the experiment last: once experiment.toml is there, a missing
        # archive is a lost one
        Archive(run_dir / ARCHIVE).close()
        rf.populate(run_dir, config_path, _overrides(seed, budget, executor, workers))
        exp = load_experiment(run_dir / CONFIG)
        manifest = {"name": exp.name, "seed": exp.seed, "budget": exp.budget,
                    "configuration": "reusable" if exp.reusable else "expendable",
                    "started": _iso(time.time()), "finished": None, "wall_time_s": 0.0,
                    "origin": {"config": str(config_path.resolve()),
                               "mission": str(exp.mission_path) if exp.mission_path else "(shipped)",
                               "design_space": str(exp.design_space_path) if exp.design_space_path else "(shipped)"},
                    "identity": rf.identity(run_dir), "sessions": [], "forced": []}
        if force:
            manifest["forced"].append({"at": manifest["started"], "what": "started over the folder's files",
                                       "removed": remove})
        rf.write_manifest(run_dir, manifest)
        return _resume_locked(run_dir, display, force=False)


def _overrides(seed, budget, executor, workers) -> dict:
    out = {}
    if seed is not None:
        out["seed"] = seed
    if budget is not None:
        out["budget"] = budget
    if executor is not None:
        out["executor"] = {"kind": "dask" if executor.startswith("tcp://") else executor}
        if executor.startswith("tcp://"):
            out["executor"]["scheduler"] = executor
    if workers is not None:
        out.setdefault("executor", {"kind": "process"})["workers"] = workers
    return out


def resume(run_dir: str | Path, *, display=None, force: bool = False):
    """Run (or finish) the study in ``run_dir``; returns the optimizer's result. A run whose
    inputs or code changed since it started is refused unless ``force``."""
    run_dir = Path(run_dir)
    if not (run_dir / CONFIG).is_file():
        raise InputError(str(run_dir), CONFIG, "no run here (missing experiment.toml); a run stopped before "
                         "it was written never started: start it again with `surrogate-mdo run --force`")
    with locked(run_dir):
        return _resume_locked(run_dir, display, force)


def _check_identity(run_dir: Path, manifest: dict, force: bool) -> dict:
    from surrogate_mdo.optimizer import Archive
    current = rf.identity(run_dir)
    with Archive(run_dir / ARCHIVE, create=False) as arch:
        stored = arch.meta().get("identity")
        changed = [] if stored is None else rf.identity_changes(stored, current)
        if changed and not force:
            raise InputError(str(run_dir), ", ".join(changed),
                             "changed since the run started; restore it, or resume with --force to go on "
                             "with it (the manifest will say so)")
        if changed:
            arch.set_meta("identity", current)
            manifest.setdefault("forced", []).append({"at": _iso(time.time()), "what": "resumed with "
                                                      + ", ".join(changed) + " changed"})
    manifest["identity"] = current
    return current


def _counts(run_dir: Path) -> tuple[dict, float | None]:
    """Evaluations by status, and the time the last one completed."""
    import sqlite3
    from contextlib import closing
    with closing(sqlite3.connect(run_dir / ARCHIVE)) as db:
        counts = dict(db.execute("SELECT status, COUNT(*) FROM evaluations GROUP BY status").fetchall())
        last = db.execute("SELECT MAX(t_completed) FROM evaluations").fetchone()[0]
    return counts, last


def _close_sessions_of_the_dead(manifest: dict, last_completed: float | None) -> None:
    """A session without an end was killed: it ended no later than its last evaluation."""
    for s in manifest.get("sessions", []):
        if s.get("outcome") == "running":
            end = max(s["t_start"], last_completed or s["t_start"])
            s.update(outcome="killed", ended=_iso(end), t_end=end, wall_time_s=end - s["t_start"],
                     note="no end recorded; ended at its last evaluation or before")


def _resume_locked(run_dir: Path, display, force: bool):
    from surrogate_mdo.optimizer import optimize

    manifest = rf.read_manifest(run_dir)
    if not (run_dir / ARCHIVE).is_file():
        raise InputError(str(run_dir / ARCHIVE), "-", "missing: the run's evaluations are lost; restore the "
                         "archive from a copy, or start the run again (`surrogate-mdo run --out DIR --force`)")
    for name in (rf.MISSION, rf.SPACE):
        if not (run_dir / name).is_file():
            raise InputError(str(run_dir / name), "-", "missing: the run folder is incomplete, or was written "
                             "by an older version that kept no copy; start the run again with --force")
    exp = load_experiment(run_dir / CONFIG)
    ident = _check_identity(run_dir, manifest, force)
    counts, last = _counts(run_dir)
    _close_sessions_of_the_dead(manifest, last)
    t0 = time.time()
    # each session's own machine: a run resumed elsewhere continues another machine's study
    session = {"command": " ".join(sys.argv), "pid": os.getpid(), "host": socket.gethostname(), "machine": machine(),
               "started": _iso(t0), "t_start": t0, "outcome": "running",
               "evaluations_at_start": sum(v for k, v in counts.items() if k != "pending")}
    manifest.setdefault("sessions", []).append(session)
    manifest["versions"] = package_versions()
    rf.write_manifest(run_dir, manifest)
    outcome = "error"
    try:
        if display is not None:
            display.note("preparing the true model: its first call compiles the flight kernel "
                         "(some seconds, less when numba's cache holds it)")
        t_ref = time.perf_counter()
        ref = reference_point(exp)
        if display is not None:
            display.note(f"true model ready in {time.perf_counter() - t_ref:.1f} s")
        result = optimize(exp.problem(), exp.algorithm(), budget=exp.budget, seed=exp.seed, archive=run_dir / ARCHIVE,
                 executor=exp.executor_spec(), ref_point=ref, identity=ident, overwrite_identity=force,
                 callback=None if display is None else display.cycle,
                 progress=None if display is None else display.event)
        if display is not None:
            display.close()
        write_tables(run_dir, exp)
        outcome = "finished"
    except KeyboardInterrupt:
        outcome = "interrupted"
        raise RunInterrupted(f"stopped; every completed evaluation is in {run_dir / ARCHIVE}: resume with "
                             f"`surrogate-mdo resume {run_dir}`") from None
    finally:
        if display is not None:
            display.close()
        _end_session(run_dir, manifest, session, outcome)
    return result


def _end_session(run_dir: Path, manifest: dict, session: dict, outcome: str) -> None:
    t = time.time()
    counts, _ = _counts(run_dir)
    session.update(outcome=outcome, ended=_iso(t), t_end=t, wall_time_s=t - session["t_start"],
                   evaluations_at_end=sum(v for k, v in counts.items() if k != "pending"))
    manifest["evaluations"] = {k: int(counts.get(k, 0)) for k in ("ok", "failed", "error", "pending")}
    manifest["wall_time_s"] = sum(s.get("wall_time_s", 0.0) for s in manifest["sessions"])
    if outcome == "finished":
        manifest["finished"] = session["ended"]
    rf.write_manifest(run_dir, manifest)


# ------------------------------------------------------------------ tables, from the archive alone

def run_result(run_dir: str | Path, exp: Experiment | None = None):
    """The experiment of a run folder and its result as archived; nothing is evaluated."""
    from surrogate_mdo.optimizer import load_result
    run_dir = Path(run_dir)
    if not (run_dir / CONFIG).is_file():
        raise InputError(str(run_dir), CONFIG, "no run here (missing experiment.toml)")
    exp = exp or load_experiment(run_dir / CONFIG)
    return exp, load_result(run_dir / ARCHIVE, exp.problem())


def frame(exp: Experiment, result) -> pd.DataFrame:
    """One row per evaluation: design, natural objectives, constraints, status, key outputs
    (from the record archived with each evaluation)."""
    from surrogate_mdo.launcher_problem import natural_objectives
    problem = exp.problem()
    df = pd.DataFrame(np.asarray(result.X, float), columns=problem.variables)
    F = natural_objectives(result.F)
    for j, o in enumerate(problem.objectives):
        df[o.name] = F[:, j]
    for j, name in enumerate(problem.constraints):
        df[f"g_{name}"] = np.asarray(result.G, float)[:, j]
    df["status"] = result.status
    df["error"] = result.error
    df["cycle"] = result.cycle
    df["feasible"] = result.feasible
    df["pareto"] = False
    df.loc[np.asarray(result.pareto_index, int), "pareto"] = True
    records = [r if isinstance(r, dict) else {} for r in result.records]
    for key in KEY_OUTPUTS:
        df[key] = [float(r.get(key, math.nan)) if r.get(key) is not None else math.nan for r in records]
    df.index.name = "evaluation"
    return df


def write_tables(run_dir: str | Path, exp: Experiment | None = None) -> pd.DataFrame:
    run_dir = Path(run_dir)
    exp, result = run_result(run_dir, exp)
    df = frame(exp, result)
    rf.write_atomic(run_dir / "evaluations.csv", df.to_csv())
    rf.write_atomic(run_dir / "pareto.csv", df[df["pareto"]].to_csv())
    rf.write_atomic(run_dir / "history.csv", result.history.to_csv(index=False))
    return df


def load_tables(run_dir: str | Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The evaluations and the history of a run, from its archive."""
    exp, result = run_result(run_dir)
    return frame(exp, result), result.history
