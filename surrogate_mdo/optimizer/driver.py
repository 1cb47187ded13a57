"""``optimize``: the loop that proposes, evaluates, persists and resumes."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from .archive import ERROR, FAILED, Archive, Proposal
from .evaluated import Evaluated, cycle_rng
from .executors import make_executor
from .hv import hypervolume, non_dominated
from .progress import ProgressEvent, Reporter, evaluation_phase, silent


@dataclass(frozen=True)
class OptimizeResult:
    """Every true evaluation in (cycle, slot) order, the feasible front, and the per-cycle history.
    Evaluations that are not "ok" have NaN in F and G, status "failed" (the problem rejected the
    design) or "error" (an exception or a dead worker), and their reason in ``error``.
    ``records`` holds what the problem returned as ``out["record"]`` for each (None without)."""

    X: np.ndarray
    F: np.ndarray
    G: np.ndarray
    status: np.ndarray
    error: np.ndarray
    cycle: np.ndarray
    records: list
    feasible: np.ndarray
    pareto_index: np.ndarray
    history: pd.DataFrame
    seed: int
    ref_point: np.ndarray | None
    archive: Path | None
    wall_time_s: float

    @property
    def n_failed(self) -> int:
        return int(np.sum(self.status == FAILED))

    @property
    def n_error(self) -> int:
        return int(np.sum(self.status == ERROR))

    @property
    def pareto_X(self) -> np.ndarray:
        return self.X[self.pareto_index]

    @property
    def pareto_F(self) -> np.ndarray:
        return self.F[self.pareto_index]

    @property
    def pareto_G(self) -> np.ndarray:
        return self.G[self.pareto_index]


def _evaluated(arch: Archive, problem, first: int, last: int) -> Evaluated:
    """The evaluations of cycles first..last, X shaped (n, n_var) even when there are none."""
    e = arch.evaluations(problem.n_obj, problem.n_ieq_constr, cycles=(first, last))
    X = e["X"].reshape(len(e["cycle"]), problem.n_var)
    return Evaluated(X=X, F=e["F"], G=e["G"], status=e["status"], cycle=e["cycle"])


def _joined(a: Evaluated, b: Evaluated) -> Evaluated:
    return Evaluated(X=np.vstack([a.X, b.X]), F=np.vstack([a.F, b.F]), G=np.vstack([a.G, b.G]),
                     status=np.concatenate([a.status, b.status]), cycle=np.concatenate([a.cycle, b.cycle]))


def _default_ref_point(initial: Evaluated) -> np.ndarray | None:
    """Worst initial-design objectives (feasible ones if any) plus 10 % of their range."""
    F = initial.F[initial.feasible] if initial.feasible.any() else initial.F[initial.ok]
    if len(F) == 0:
        return None
    lo, hi = F.min(axis=0), F.max(axis=0)
    return hi + 0.1 * np.where(hi > lo, hi - lo, 1.0)


def _problem_identity(problem) -> dict:
    return {"class": f"{type(problem).__module__}.{type(problem).__qualname__}", "n_var": int(problem.n_var),
            "n_obj": int(problem.n_obj), "n_ieq_constr": int(problem.n_ieq_constr),
            "xl": [float(v) for v in np.broadcast_to(problem.xl, problem.n_var)],
            "xu": [float(v) for v in np.broadcast_to(problem.xu, problem.n_var)]}


def optimize(
    problem,
    algorithm,
    budget: int,
    seed: int = 0,
    archive: str | Path | None = None,
    executor=None,
    callback: Callable[[dict], None] | None = None,
    ref_point=None,
    progress: Reporter | None = None,
    identity: dict | None = None,
    overwrite_identity: bool = False,
) -> OptimizeResult:
    """Run ``algorithm`` on ``problem`` until ``budget`` true evaluations are spent.

    archive   SQLite file; if it exists the run resumes from it (same problem, algorithm
              configuration, budget, seed and identity are required). None keeps it in memory.
              The file is locked while the run works in it (``lock.Locked`` names the holder).
    executor  None/"serial", "process", "dask", a scheduler address, or an executor object.
    callback  called with each cycle's complete history row, in cycle order, once the cycle's
              evaluations are all in (on resume also for the cycles completed before the stop).
    ref_point reference point of the hypervolume in the history; None: worst initial objectives + 10 %.
              A given one is also the algorithm's (``SurrogateNSGA2`` ranks its picks by the
              hypervolume gain there) and part of the run's identity.
    progress  called with a ``ProgressEvent`` during each phase (see ``progress``).
    identity  JSON-able description of what else the run depends on (input files, code version):
              archived with the run, and a resume with a different one is refused.
    overwrite_identity  resume although seed, budget, problem, algorithm or identity differ from
              the archive's, which then takes the new ones (the caller says so to its user).
    """
    if problem.n_eq_constr:
        raise ValueError("equality constraints are not supported; write them as two inequalities")
    t_start = time.perf_counter()
    report = silent if progress is None else progress
    meta = {"seed": int(seed), "budget": int(budget), "problem": _problem_identity(problem),
            "algorithm": algorithm.config()}
    if identity is not None:
        meta["identity"] = identity
    ref = None if ref_point is None else np.asarray(ref_point, dtype=float)
    if ref is not None:  # the surrogate infill ranks its picks by the hypervolume at this point
        meta["ref_point"] = ref.tolist()
    arch = Archive(archive)
    owns_executor = not hasattr(executor, "run")
    ex = None
    try:
        arch.check_or_set_meta(meta, overwrite=overwrite_identity)
        ex = make_executor(executor)
        algorithm.start(problem, seed, report=report, ref_point=ref)
        # The bookkeeping of a cycle reads only that cycle's evaluations and keeps the feasible
        # non-dominated set, so it costs in proportion to the batch and the front, not the archive.
        cycle, warm, front = 0, None, np.zeros((0, problem.n_obj))
        seen = _evaluated(arch, problem, 0, -1)
        while True:
            stored = arch.proposal(cycle)
            if stored is None and len(seen.X) >= budget:
                break
            q = min(algorithm.batch(cycle), budget - len(seen.X))
            if stored is None or algorithm.stateful:
                proposal = algorithm.propose(cycle, q, seen, cycle_rng(seed, cycle), warm)
                if stored is None:
                    arch.store_proposal(cycle, seed, proposal)
                elif not np.array_equal(stored.X, proposal.X):
                    raise RuntimeError(f"replay of cycle {cycle} diverged from the archive {archive}")
            else:
                proposal = stored
            warm = proposal.hyperparameters or warm
            _evaluate_pending(arch, ex, problem, cycle, arch.proposal(cycle), report)
            done = _joined(seen, _evaluated(arch, problem, cycle, cycle))
            if cycle == 0 and ref is None:
                ref = _default_ref_point(done)
            batch = done.cycle == cycle
            feas = done.feasible
            front = np.vstack([front, done.F[feas & batch]])
            front = front[non_dominated(front)] if len(front) else front
            hv = hypervolume(front, ref) if ref is not None and feas.any() else float("nan")
            arch.complete_cycle(cycle, len(done.X), int(feas.sum()), hv, n_failed=int(np.sum(done.status == FAILED)),
                                n_error=int(np.sum(done.status == ERROR)))
            if callback is not None:
                callback(arch.cycle(cycle))  # this cycle's row: later ones may still be pending
            seen, cycle = done, cycle + 1
        result = _result(arch, problem, seed, ref, archive, time.perf_counter() - t_start)
    finally:
        if owns_executor and ex is not None:
            ex.close()
        arch.close()
    return result


def _evaluate_pending(arch: Archive, ex, problem, cycle: int, proposal: Proposal, report: Reporter) -> None:
    tasks = [(slot, proposal.X[slot]) for slot in arch.pending(cycle)]
    phase, total = evaluation_phase(cycle), len(proposal.X)
    n_done = total - len(tasks)
    report(ProgressEvent(phase, n_done, total, cycle))

    def on_done(slot, o, attempts):
        nonlocal n_done
        arch.record(cycle, slot, o.f, o.g, o.status, o.error, attempts, o.record)
        n_done += 1
        report(ProgressEvent(phase, n_done, total, cycle))

    if tasks:
        ex.run(problem, tasks, on_done)


def load_result(archive: str | Path, problem) -> OptimizeResult:
    """The result of the run in ``archive`` as it stands, read without evaluating anything
    (pending evaluations included, with NaN outputs). ArchiveError if there is no archive."""
    with Archive(archive, create=False) as arch:
        meta = arch.meta()
        return _result(arch, problem, meta.get("seed", 0), None, archive, float("nan"))


def _result(arch: Archive, problem, seed, ref, path, wall) -> OptimizeResult:
    e = arch.evaluations(problem.n_obj, problem.n_ieq_constr)
    seen = Evaluated(X=e["X"], F=e["F"], G=e["G"], status=e["status"], cycle=e["cycle"])
    feas = seen.feasible
    pareto = seen.front(feas)
    history = pd.DataFrame(arch.cycles())
    return OptimizeResult(X=e["X"], F=e["F"], G=e["G"], status=e["status"], error=e["error"], cycle=e["cycle"],
                          records=e["record"], feasible=feas, pareto_index=np.sort(pareto), history=history, seed=int(seed),
                          ref_point=ref, archive=None if path is None else Path(path), wall_time_s=wall)
