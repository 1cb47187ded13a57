"""Benchmark of the surrogate-assisted optimizer against plain NSGA-II and LHS-only sampling.

    python experiments/benchmark_optimizer.py                 # full: 5 problems x 5 seeds, 200 evaluations
    python experiments/benchmark_optimizer.py --quick         # 1 seed, 60 evaluations (smoke)
    python experiments/benchmark_optimizer.py --scaling-only  # cycle time at n = 100, 300, 1000
    python experiments/benchmark_optimizer.py --jobs 2        # runs in 2 worker processes

Metric: hypervolume of the feasible non-dominated set of all true evaluations so far, divided by
the hypervolume of the true front (shipped in surrogate_mdo/optimizer/data/), at the problem's
reference point (true nadir + 10 % of the front's range, fixed before any run). Every method
runs through the same ``optimize`` evaluation and archive path in this process. Raw curves are
appended to results/benchmark_optimizer/runs.csv as each run ends, and runs already there are
skipped, so an interrupted benchmark continues where it stopped.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

from surrogate_mdo.optimizer import LHSBaseline, NSGA2Baseline, SurrogateNSGA2, hypervolume, optimize
from surrogate_mdo.optimizer.algorithms import latin_hypercube
from surrogate_mdo.optimizer.benchmarks import BENCHMARKS, reference_front
from surrogate_mdo.optimizer.hv import feasible_mask

METHODS = {
    "surrogate": lambda: SurrogateNSGA2(),
    "nsga2": lambda: NSGA2Baseline(pop_size=20, n_offsprings=10),
    "lhs": lambda: LHSBaseline(),
    # ablations, one change each against the default
    "surrogate_spread": lambda: SurrogateNSGA2(infill="spread"),  # diversity only, no hypervolume gain
    "surrogate_fixed_radius": lambda: SurrogateNSGA2(adaptive_radius=False),  # trust region of fixed size
    "surrogate_no_trust_region": lambda: SurrogateNSGA2(trust_radius=None),  # search the whole box
    "surrogate_feasibility_first": lambda: SurrogateNSGA2(unconstrained_picks=0),  # no pick ignores the constraints
    "surrogate_unconstrained_hvi": lambda: SurrogateNSGA2(unconstrained_infill="hvi_lcb"),  # those picks by HV gain
    "surrogate_single_matern": lambda: SurrogateNSGA2(gp_kernel="matern"),  # one Matern per GP, not two
    "surrogate_quadratic_trend": lambda: SurrogateNSGA2(gp_kernel="matern+quadratic"),  # Matern + quadratic
}
ABLATIONS = ("surrogate_spread", "surrogate_fixed_radius", "surrogate_no_trust_region", "surrogate_feasibility_first",
             "surrogate_unconstrained_hvi", "surrogate_single_matern", "surrogate_quadratic_trend")
# the same algorithm as the default on a problem without constraints, so run only where there are some
CONSTRAINED_ONLY = {"surrogate_feasibility_first", "surrogate_unconstrained_hvi"}
TARGETS = {"zdt1": 0.95, "zdt3": 0.90, "dtlz2": 0.85, "c2dtlz2": 0.80}


def _one_thread():
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)


def hv_curve(res, ref, hv_true, checkpoints) -> list[float]:
    feas = feasible_mask(res.G, res.status)
    return [hypervolume(res.F[:k][feas[:k]], ref) / hv_true for k in checkpoints]


def run_one(problem_name, method, seed, budget, step, archive_dir):
    bench = BENCHMARKS[problem_name]
    problem = bench.make()
    front = reference_front(problem_name)
    archive = archive_dir / f"{problem_name}_{method}_s{seed}.sqlite"
    archive.unlink(missing_ok=True)
    t0 = time.perf_counter()
    res = optimize(problem, METHODS[method](), budget=budget, seed=seed, archive=archive, ref_point=front.ref_point)
    wall = time.perf_counter() - t0
    checkpoints = list(range(step, budget + 1, step))
    curve = hv_curve(res, front.ref_point, front.hypervolume, checkpoints)
    h = res.history
    return {
        "problem": problem_name, "method": method, "seed": seed, "budget": budget,
        "n_feasible": int(res.feasible.sum()), "n_failed": int((res.status == "failed").sum()),
        "wall_time_s": wall, "fit_time_s": float(h.fit_time_s.fillna(0).sum()),
        "search_time_s": float(h.search_time_s.fillna(0).sum()),
        "checkpoints": json.dumps(checkpoints), "hv_norm": json.dumps(curve), "final_hv_norm": curve[-1],
    }


def summarise(runs: pd.DataFrame, out: Path) -> pd.DataFrame:
    rows = []
    for (p, m), g in runs.groupby(["problem", "method"]):
        v = g.final_hv_norm.to_numpy()
        rows.append({"problem": p, "method": m, "n_seeds": len(v), "median": np.median(v),
                     "q25": np.quantile(v, 0.25), "q75": np.quantile(v, 0.75), "min": v.min(), "max": v.max(),
                     "median_wall_time_s": np.median(g.wall_time_s), "target": TARGETS.get(p, np.nan)})
    table = pd.DataFrame(rows)
    table.to_csv(out / "table.csv", index=False)
    lines = ["| problem | method | seeds | median HV/HV* | IQR | min-max | median wall s | target |",
             "|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        lines.append(f"| {r.problem} | {r.method} | {r.n_seeds} | {r.median:.3f} | {r.q25:.3f}-{r.q75:.3f} | "
                     f"{r.min:.3f}-{r.max:.3f} | {r.median_wall_time_s:.1f} | "
                     f"{'' if np.isnan(r.target) else f'>= {r.target:.2f}'} |")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    return table


def plot(runs: pd.DataFrame, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    problems = list(dict.fromkeys(runs.problem))
    # one colour per method across all panels: some methods run only on constrained problems
    colour = {m: plt.cm.tab10(i % 10) for i, m in enumerate(sorted(set(runs.method)))}
    fig, axes = plt.subplots(1, len(problems), figsize=(4.2 * len(problems), 3.6), squeeze=False)
    for ax, p in zip(axes[0], problems):
        for m, g in runs[runs.problem == p].groupby("method"):
            k = np.array(json.loads(g.checkpoints.iloc[0]))
            C = np.array([json.loads(c) for c in g.hv_norm])
            med = np.median(C, axis=0)
            ax.plot(k, med, label=m, color=colour[m])
            ax.fill_between(k, np.quantile(C, 0.25, axis=0), np.quantile(C, 0.75, axis=0), alpha=0.2, color=colour[m])
        ax.set_title(p)
        ax.set_xlabel("true evaluations")
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("HV / HV(true front)  (median, IQR)")
    axes[0][-1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "hv_vs_evaluations.png", dpi=120)


class _ScalingProblem:
    """15 variables, 3 objectives and 5 constraints of smooth closed forms: only the training
    data of the timing comes from it, its values are irrelevant."""

    n_var, n_obj, n_ieq_constr, n_eq_constr = 15, 3, 5, 0
    xl, xu = np.zeros(15), np.ones(15)

    def outputs(self, X):
        g = np.sum((X[:, 2:] - 0.5) ** 2, axis=1)
        c1, s1 = np.cos(X[:, 0] * np.pi / 2), np.sin(X[:, 0] * np.pi / 2)
        c2, s2 = np.cos(X[:, 1] * np.pi / 2), np.sin(X[:, 1] * np.pi / 2)
        F = (1 + g)[:, None] * np.column_stack([c1 * c2, c1 * s2, s1])
        W = np.random.default_rng(0).normal(size=(15, 5))
        G = np.sin(3 * X @ W) + 0.2 * (X ** 2) @ np.abs(W) - 0.8
        return F, G


def scaling(out: Path, sizes=(100, 300, 1000), seed=0) -> pd.DataFrame:
    from surrogate_mdo.optimizer.algorithms import Evaluated

    p = _ScalingProblem()
    rows = []
    for n in sizes:
        rng = np.random.default_rng(seed)
        X = latin_hypercube(n, p.n_var, rng)
        F, G = p.outputs(X)
        seen = Evaluated(X=X, F=F, G=G, status=np.full(n, "ok", dtype=object), cycle=np.ones(n, dtype=int))
        alg = SurrogateNSGA2()
        alg.start(p, seed)
        warm = None  # cold first; the warm start then begins from the cold fit's hyperparameters
        for label in ("cold (2 restarts)", "warm start"):
            t0 = time.perf_counter()
            prop = alg.propose(cycle=1, q=10, seen=seen, rng=np.random.default_rng(seed + 1), warm=warm)
            total = time.perf_counter() - t0
            warm = prop.hyperparameters
            rows.append({"n_train": n, "start": label, "fit_s": prop.fit_time_s, "search_s": prop.search_time_s,
                         "select_s": prop.select_time_s, "cycle_s": total})
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    table.to_csv(out / "scaling.csv", index=False)
    return table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--budget", type=int, default=200)
    ap.add_argument("--problems", nargs="*", default=list(BENCHMARKS))
    ap.add_argument("--methods", nargs="*", default=["surrogate", "nsga2", "lhs"])
    ap.add_argument("--no-ablation", action="store_true")
    ap.add_argument("--no-scaling", action="store_true")
    ap.add_argument("--scaling-only", action="store_true")
    ap.add_argument("--summarise-only", action="store_true", help="table and plot from runs.csv, no new runs")
    ap.add_argument("--quick", action="store_true", help="1 seed, 60 evaluations, no scaling")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes for the runs (one BLAS thread each)")
    ap.add_argument("--out", default="results/benchmark_optimizer")
    args = ap.parse_args(argv)
    if args.quick:
        args.seeds, args.budget, args.no_scaling = 1, 60, True
    out = Path(args.out)
    (out / "archives").mkdir(parents=True, exist_ok=True)

    print("reference points (true nadir + 10 % range) and true-front hypervolumes:")
    for name in args.problems:
        f = reference_front(name)
        print(f"  {name:8s} ref = {np.array2string(f.ref_point, precision=4)}  HV* = {f.hypervolume:.6g}"
              f"  ({BENCHMARKS[name].source})")
    if not args.scaling_only:
        runs_csv = out / "runs.csv"
        done = pd.read_csv(runs_csv) if runs_csv.exists() else pd.DataFrame(columns=["problem", "method", "seed", "budget"])
        # seeds outermost: an interrupted benchmark still covers every problem and method
        plan = []
        for s in range(args.seeds):
            plan += [(p, m, s) for p in args.problems for m in args.methods]
            if not args.no_ablation:
                plan += [(p, m, s) for p in args.problems for m in ABLATIONS
                         if m not in CONSTRAINED_ONLY or BENCHMARKS[p].make().n_ieq_constr]
        plan = [(p, m, s) for p, m, s in plan if not args.summarise_only and not (
            (done.problem == p) & (done.method == m) & (done.seed == s) & (done.budget == args.budget)).any()]

        def record(row):
            print(f"{row['problem']:8s} {row['method']:26s} seed {row['seed']}: HV/HV* = {row['final_hv_norm']:.3f}"
                  f"  wall {row['wall_time_s']:.1f} s", flush=True)
            pd.DataFrame([row]).to_csv(runs_csv, mode="a", header=not runs_csv.exists(), index=False)

        if args.jobs > 1:
            with ProcessPoolExecutor(args.jobs, initializer=_one_thread) as pool:
                futures = [pool.submit(run_one, p, m, s, args.budget, 10, out / "archives") for p, m, s in plan]
                for f in as_completed(futures):
                    record(f.result())
        else:
            for p, m, s in plan:
                record(run_one(p, m, s, args.budget, 10, out / "archives"))
        runs = pd.read_csv(runs_csv)
        runs = runs[runs.budget == args.budget]
        table = summarise(runs, out)
        plot(runs, out)
        print(table.to_string(index=False))
    if (not args.no_scaling and not args.summarise_only) or args.scaling_only:
        print(scaling(out).to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
