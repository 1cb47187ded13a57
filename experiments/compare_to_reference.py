"""The surrogate-assisted optimizer on the launcher, judged by the reference front, against the
wall time plain NSGA-II needs to reach the same hypervolume.

    python experiments/compare_to_reference.py [--seeds 1 2 3 4 5] [--budget 300]
        [--nsga2-evaluations 20000] [--reference experiments/data/reference_front] [--out results/compare]

For each seed it runs (or resumes) the experiment's surrogate-assisted study through
``optimize`` with the experiment's process pool, then plain NSGA-II with pymoo's own ``minimize``
(population 100) on a process pool of the same size, outside this project's driver, so that the
bar does not move when the driver changes. NSGA-II runs until it reaches the hypervolume the
surrogate run reached, or ``--nsga2-evaluations``; it records, after each generation, its
evaluations, wall time and the hypervolume of the feasible set of everything it evaluated.
Both are measured side by side in one run of this script. Hypervolumes are fractions of the
reference front's (same reference point); each is also split into the reference front's share up
to the largest payload the run reached and the run's quality within it (``_payload_reach``).
Writes table.csv (with the per-phase times of the last cycle and of the whole run), table.md,
environment.json (``surrogate_mdo.environment``: the package versions and the machine),
hv_vs_evaluations.png and phases-seed<N>.csv (per cycle).
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
from pymoo.core.problem import Problem

from surrogate_mdo.environment import write_environment
from surrogate_mdo.experiment import load_experiment
from surrogate_mdo.optimizer import hypervolume, non_dominated, optimize
from surrogate_mdo.launcher_problem import natural_objectives
from surrogate_mdo.optimizer.hv import extent_share, feasible_mask

CHECKPOINTS = (100, 200, 300)


def hv_curve(res, ref: np.ndarray, step: int = 10) -> pd.DataFrame:
    rows = []
    feasible = feasible_mask(res.G, res.status)
    for n in range(step, len(res.F) + 1, step):
        F = res.F[:n][feasible[:n]]
        hv = hypervolume(F[non_dominated(F)], ref) if len(F) else 0.0
        rows.append({"n_evaluations": n, "hypervolume": hv})
    return pd.DataFrame(rows)


def _evaluate_row(problem, x):
    out = problem.evaluate(x[None, :], return_as_dictionary=True)
    return np.asarray(out["F"], float)[0], np.asarray(out["G"], float)[0]


class PooledProblem(Problem):
    """The launcher problem with its rows sent to a process pool. A failed evaluation (NaN) gets
    the worst objectives and an infinite violation, so NSGA-II ranks it last."""

    def __init__(self, problem, pool: ProcessPoolExecutor):
        self.inner, self.pool = problem, pool
        self.seen_F, self.seen_G = [], []
        super().__init__(n_var=problem.n_var, n_obj=problem.n_obj, n_ieq_constr=problem.n_ieq_constr,
                         xl=problem.xl, xu=problem.xu)

    def __getstate__(self):  # never pickled to the workers: only the inner problem travels
        raise TypeError("PooledProblem stays in the parent process")

    def _evaluate(self, X, out, *args, **kwargs):
        rows = list(self.pool.map(_evaluate_row, [self.inner] * len(X), list(X)))
        F, G = np.array([r[0] for r in rows]), np.array([r[1] for r in rows])
        self.seen_F.append(F)
        self.seen_G.append(G)
        bad = ~np.all(np.isfinite(np.hstack([F, G])), axis=1)
        F, G = F.copy(), G.copy()
        F[bad], G[bad] = 1e30, 1e30
        out["F"], out["G"] = F, G


def nsga2_until(problem, workers: int, seed: int, target_hv: float, ref: np.ndarray, hv_ref: float,
                max_evaluations: int, pop_size: int = 100) -> pd.DataFrame:
    """Plain pymoo NSGA-II on a pool of ``workers`` processes until the hypervolume of its feasible
    evaluations reaches ``target_hv`` (a fraction of hv_ref) or ``max_evaluations``."""
    from pymoo.algorithms.moo.nsga2 import NSGA2

    with ProcessPoolExecutor(workers) as pool:
        pooled = PooledProblem(problem, pool)
        algorithm = NSGA2(pop_size=pop_size)
        algorithm.setup(pooled, seed=seed, termination=("n_evals", max_evaluations), verbose=False)
        rows, front = [], np.zeros((0, problem.n_obj))
        t0 = time.perf_counter()
        while algorithm.has_next():
            algorithm.next()
            F, G = pooled.seen_F[-1], pooled.seen_G[-1]
            feasible = np.all(np.isfinite(np.hstack([F, G])), axis=1) & np.all(G <= 0, axis=1)
            front = np.vstack([front, F[feasible]])
            front = front[non_dominated(front)] if len(front) else front
            hv = hypervolume(front, ref) / hv_ref if len(front) else 0.0
            rows.append({"n_evaluations": algorithm.evaluator.n_eval, "wall_time_s": time.perf_counter() - t0,
                         "hypervolume": hv})
            if hv >= target_hv:
                break
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="experiments/microlauncher.toml")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--budget", type=int, default=300)
    ap.add_argument("--nsga2-evaluations", type=int, default=20000, help="NSGA-II's largest budget")
    ap.add_argument("--reference", default="results/reference_front")
    ap.add_argument("--out", default="results/compare")
    args = ap.parse_args()
    exp = load_experiment(args.config)
    problem = exp.problem()
    reference = json.loads((Path(args.reference) / "reference.json").read_text())
    ref, hv_ref = np.array(reference["ref_point"]), reference["hypervolume"]
    front = pd.read_csv(Path(args.reference) / "front.csv")
    F_ref = natural_objectives(front[[o.name for o in problem.objectives]].to_numpy())  # payload negated again
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_environment(out)
    curves, rows = [], []
    for seed in args.seeds:
        archive = out / f"surrogate-seed{seed}.sqlite"
        t0 = time.perf_counter()
        res = optimize(problem, exp.algorithm(), budget=args.budget, seed=seed, archive=archive,
                       executor=exp.executor_spec(), ref_point=ref)
        wall = time.perf_counter() - t0  # this run's own time (a resumed run's is only the rest)
        curve = hv_curve(res, ref)
        curve["hypervolume"] /= hv_ref
        curves.append(curve)
        reached = float(curve["hypervolume"].iloc[-1])
        nsga = nsga2_until(problem, exp.executor.workers, seed, reached, ref, hv_ref, args.nsga2_evaluations)
        hit = nsga[nsga.hypervolume >= reached]
        row = {"seed": seed, "surrogate_wall_time_s": wall, "surrogate_evaluation_wall_s": _evaluation_time(res),
               **{f"hv@{n}": float(curve.loc[curve.n_evaluations == n, "hypervolume"].iloc[0])
                  if (curve.n_evaluations == n).any() else float("nan") for n in CHECKPOINTS},
               "nsga2_evaluations_to_reach": int(hit.n_evaluations.iloc[0]) if len(hit) else None,
               "nsga2_wall_time_to_reach_s": float(hit.wall_time_s.iloc[0]) if len(hit) else None,
               "nsga2_hv_at_end": float(nsga.hypervolume.iloc[-1]), "nsga2_evaluations_run": int(nsga.n_evaluations.iloc[-1]),
               "nsga2_wall_time_run_s": float(nsga.wall_time_s.iloc[-1]), **_payload_reach(res, F_ref, ref, reached),
               **_phases(res)}
        rows.append(row)
        _phase_table(res).to_csv(out / f"phases-seed{seed}.csv", index=False)
        nsga.to_csv(out / f"nsga2-seed{seed}.csv", index=False)
        print(json.dumps(row), flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(out / "table.csv", index=False)
    hv_col = f"hv@{args.budget}" if f"hv@{args.budget}" in table else "hv@300"
    lines = ["| seed | surrogate HV (fraction of reference) | largest payload kg | reference HV share up to it |"
             " HV within it | surrogate wall s | NSGA-II evaluations to reach it | NSGA-II wall s to reach it |",
             "|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        lines.append(f"| {r.seed} | {table.loc[r.Index, hv_col]:.3f} | {r.largest_payload_kg:.0f} | "
                     f"{r.reference_share_to_largest_payload:.3f} | {r.hv_within_payload_reached:.3f} | "
                     f"{r.surrogate_wall_time_s:.0f} | {_or_blank(r.nsga2_evaluations_to_reach, 'not reached')} | "
                     f"{_or_blank(r.nsga2_wall_time_to_reach_s, '')} |")
    v = table[hv_col].to_numpy()
    lines.append(f"\nmedian {np.median(v):.3f}, worst {v.min():.3f} of the reference front's HV at {args.budget} evaluations; "
                 f"surrogate wall time median {table.surrogate_wall_time_s.median():.0f} s, max {table.surrogate_wall_time_s.max():.0f} s")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    from surrogate_mdo.plots.study import plot_hypervolume_bands
    plot_hypervolume_bands({"surrogate-assisted NSGA-II": curves}, out / "hv_vs_evaluations.png", reference_hv=1.0)
    print(f"wrote {out}")


def _or_blank(value, blank: str) -> str:
    """A count or a time in whole units; ``blank`` where NSGA-II did not reach the HV (None, or NaN
    once a column holds floats)."""
    return blank if value is None or pd.isna(value) else f"{float(value):.0f}"


def _payload_reach(res, F_ref: np.ndarray, ref: np.ndarray, reached: float) -> dict:
    """How far the feasible front reached along the payload, and the split of ``reached`` (its
    hypervolume over the reference front's) into the reference's share up to that payload and the
    quality within it (``extent_share``): on the launcher the first, not the second, is what most
    runs lack."""
    F = res.F[feasible_mask(res.G, res.status)]
    if not len(F):
        return {"largest_payload_kg": 0.0, "reference_share_to_largest_payload": 0.0, "hv_within_payload_reached": 0.0}
    share = extent_share(F, F_ref, ref, 0)
    return {"largest_payload_kg": float(-F[:, 0].min()), "reference_share_to_largest_payload": share,
            "hv_within_payload_reached": reached / share if share else 0.0}


def _phase_table(res) -> pd.DataFrame:
    """Per cycle: training-set size and the wall time of each phase (fit, search, select, the batch's
    true evaluations)."""
    h = res.history.copy()
    h["n_train"] = h.n_evaluations - h.n_proposed
    h["evaluate_s"] = h.t_completed - h.t_proposed
    return h[["cycle", "n_train", "fit_time_s", "search_time_s", "select_time_s", "evaluate_s"]]


def _phases(res) -> dict:
    """Each phase's time in the last cycle (the one at n = budget - batch) and summed over the run."""
    h = _phase_table(res)
    last = h.iloc[-1]
    out = {"last_cycle_n_train": int(last.n_train)}
    for phase in ("fit_time_s", "search_time_s", "select_time_s", "evaluate_s"):
        out[f"last_cycle_{phase}"] = float(last[phase])
        out[f"run_{phase}"] = float(h[phase].fillna(0.0).sum())
    return out


def _evaluation_time(res) -> float:
    """Wall time the true evaluations took: from each cycle's proposal to its last evaluation."""
    h = res.history
    return float((h.t_completed - h.t_proposed).sum()) if {"t_completed", "t_proposed"} <= set(h) else float("nan")


if __name__ == "__main__":
    main()
