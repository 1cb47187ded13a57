"""Benchmark of the surrogate-assisted optimizer on the peer protocol, against plain NSGA-II, a
small GP baseline and, with ``--peers``, the installed surrogate-assisted peers.

    python experiments/benchmark_optimizer.py                  # 10 seeds (0-9), 200 evaluations
    python experiments/benchmark_optimizer.py --jobs 2         # runs in 2 worker processes
    python experiments/benchmark_optimizer.py --peers          # + pysamoo, Optuna, BoTorch if installed
    python experiments/benchmark_optimizer.py --ablation       # + one-change variants of the default
    python experiments/benchmark_optimizer.py --quick          # 1 seed, 60 evaluations (smoke)
    python experiments/benchmark_optimizer.py --scaling-only   # cycle time at n = 100, 300, 1000

Protocol: an initial design of 2(d+1), batches of 10, 200 true evaluations, every method.
Metric: hypervolume of the feasible non-dominated set of all true evaluations so far, divided by
the hypervolume of the true front (HV*, shipped in surrogate_mdo/optimizer/data/), at the
problem's fixed reference point (``surrogate_mdo.optimizer.benchmarks``). This engine runs
through ``optimize`` with a SQLite archive per run (kept under archives/ for diagnosis); the peers
run their own loops (experiments/optimizer_peers.py). Raw curves are appended to runs.csv as each
run ends, and runs already there are skipped, so an interrupted benchmark continues where it
stopped. Writes runs.csv, table.md, table.csv, hv_vs_evaluations.png and environment.json (the package
versions and the machine of the latest runs, ``surrogate_mdo.environment``).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from optimizer_peers import PEERS, available, run_peer  # noqa: E402

from surrogate_mdo.environment import write_environment  # noqa: E402
from surrogate_mdo.optimizer import GP, Infill, SurrogateNSGA2, TrustRegion, hypervolume, optimize  # noqa: E402
from surrogate_mdo.optimizer.algorithms import latin_hypercube  # noqa: E402
from surrogate_mdo.optimizer.benchmarks import BENCHMARKS, reference_front  # noqa: E402
from surrogate_mdo.optimizer.hv import feasible_mask  # noqa: E402

BATCH, STEP = 10, 10
# this engine's variants: the default and one-change ablations against it
ENGINE = {
    "surrogate": lambda: SurrogateNSGA2(),
    # one change each against the default
    "surrogate_front_box": lambda: SurrogateNSGA2(infill=Infill(hv_box="front")),  # HV box from the true front only
    "surrogate_radius_half": lambda: SurrogateNSGA2(trust_region=TrustRegion(radius_max=0.5)),  # capped at half the box
    "surrogate_rbf": lambda: SurrogateNSGA2(gp=GP(models=("gp", "rbf"))),  # per-output choice of GP or RBF
    "surrogate_no_free_picks": lambda: SurrogateNSGA2(infill=Infill(unconstrained_picks=0)),  # feasibility-first only
    "surrogate_no_explore": lambda: SurrogateNSGA2(infill=Infill(explore_picks=0)),  # trust region only
    "surrogate_100_generations": lambda: SurrogateNSGA2(generations=100),  # twice the search per cycle
    "surrogate_no_polish": lambda: SurrogateNSGA2(polish_rounds=0),  # NSGA-II's candidates as they come
    "surrogate_likelihood_optimum": lambda: SurrogateNSGA2(gp=GP(select="likelihood")),  # no leave-one-out choice
}
ABLATIONS = tuple(m for m in ENGINE if m != "surrogate")
CHEAP_PEERS = ("nsga2", "gp_kmeans")
SLOW_PEERS = ("pysamoo", "optuna_gp", "botorch_qlognehvi")
# issue 19's acceptance: median, worst seed, and median at 100 evaluations
TARGET_MEDIAN = {"zdt1": 0.995, "zdt3": 0.955, "dtlz2": 0.925, "c2dtlz2": 0.975, "osy": 0.99,
                 "dtlz2_12var": 0.88, "c2dtlz2_3obj": 0.85}
TARGET_WORST = {"zdt1": 0.93, "zdt3": 0.93, "dtlz2": 0.93, "c2dtlz2": 0.93, "osy": 0.93}
TARGET_AT_100 = {"zdt1": 0.90, "zdt3": 0.90, "osy": 0.90}


def hv_curve(F, G, status, ref, hv_true, checkpoints) -> list[float]:
    feas = feasible_mask(G, status)
    return [hypervolume(F[:k][feas[:k]], ref) / hv_true for k in checkpoints]


def run_one(problem_name, method, seed, budget, archive_dir):
    problem = BENCHMARKS[problem_name].make()
    front = reference_front(problem_name)
    n0 = 2 * (problem.n_var + 1)
    t0 = time.perf_counter()
    if method in ENGINE:
        archive = archive_dir / f"{problem_name}_{method}_s{seed}.sqlite"
        archive.unlink(missing_ok=True)
        res = optimize(problem, ENGINE[method](), budget=budget, seed=seed, archive=archive,
                       ref_point=front.ref_point)
        F, G, status = res.F, res.G, res.status
    else:
        trace = run_peer(method, problem, budget, n0, BATCH, seed, front.ref_point)
        F, G = trace.F, trace.G
        status = np.where(np.all(np.isfinite(np.hstack([F, G])), axis=1), "ok", "failed").astype(object)
    wall = time.perf_counter() - t0
    checkpoints = list(range(STEP, budget + 1, STEP))
    curve = hv_curve(F, G, status, front.ref_point, front.hypervolume, checkpoints)
    return {"problem": problem_name, "method": method, "seed": seed, "budget": budget,
            "n_feasible": int(feasible_mask(G, status).sum()), "wall_time_s": wall,
            "checkpoints": json.dumps(checkpoints), "hv_norm": json.dumps(curve), "final_hv_norm": curve[-1]}


def _at(curves: pd.Series, checkpoints: pd.Series, k: int) -> np.ndarray:
    return np.array([json.loads(c)[json.loads(k_).index(k)] if k in json.loads(k_) else np.nan
                     for c, k_ in zip(curves, checkpoints)])


def summarise(runs: pd.DataFrame, out: Path) -> pd.DataFrame:
    rows = []
    for (p, m), g in runs.groupby(["problem", "method"], sort=False):
        v = g.final_hv_norm.to_numpy()
        rows.append({"problem": p, "method": m, "n_seeds": len(v), "median": np.median(v), "min": v.min(),
                     "max": v.max(), "median_at_50": np.nanmedian(_at(g.hv_norm, g.checkpoints, 50)),
                     "median_at_100": np.nanmedian(_at(g.hv_norm, g.checkpoints, 100)),
                     "median_wall_time_s": np.median(g.wall_time_s)})
    table = pd.DataFrame(rows)
    order = {n: i for i, n in enumerate(BENCHMARKS)}
    table = table.sort_values(["problem", "median"], key=lambda s: s.map(order) if s.name == "problem" else -s,
                              kind="stable")
    table.to_csv(out / "table.csv", index=False)
    lines = ["| problem | method | seeds | median [min-max] HV/HV* | at 50 | at 100 | median wall s | targets |",
             "|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        targets = []
        if r.method == "surrogate":
            for label, t, value in (("median", TARGET_MEDIAN, r.median), ("worst", TARGET_WORST, r.min),
                                    ("at 100", TARGET_AT_100, r.median_at_100)):
                if r.problem in t:
                    targets.append(f"{label} >= {t[r.problem]:.3f} {'ok' if value >= t[r.problem] else 'MISSED'}")
        lines.append(f"| {r.problem} | {r.method} | {r.n_seeds} | {r.median:.4f} [{r.min:.4f}-{r.max:.4f}] | "
                     f"{r.median_at_50:.3f} | {r.median_at_100:.3f} | {r.median_wall_time_s:.1f} | "
                     f"{'; '.join(targets)} |")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    return table


def plot(runs: pd.DataFrame, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    problems = [p for p in BENCHMARKS if p in set(runs.problem)]
    colour = {m: plt.cm.tab10(i % 10) for i, m in enumerate(sorted(set(runs.method)))}
    cols = min(4, len(problems))
    rows = -(-len(problems) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, p in zip(axes.flat, problems):
        for m, g in runs[runs.problem == p].groupby("method"):
            k = np.array(json.loads(g.checkpoints.iloc[0]))
            C = np.array([json.loads(c) for c in g.hv_norm])
            ax.plot(k, np.median(C, axis=0), label=m, color=colour[m])
            ax.fill_between(k, C.min(axis=0), C.max(axis=0), alpha=0.15, color=colour[m])
        ax.set_title(p)
        ax.set_xlabel("true evaluations")
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(problems):]:
        ax.axis("off")
    axes[0][0].set_ylabel("HV / HV*  (median, min-max)")
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "hv_vs_evaluations.png", dpi=110)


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
    from surrogate_mdo.optimizer.evaluated import Evaluated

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
        for label in ("cold", "warm start"):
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


def _plan(args, done: pd.DataFrame) -> list[tuple]:
    engine = ["surrogate"] + (list(ABLATIONS) if args.ablation else [])
    peers = list(CHEAP_PEERS) + ([p for p in SLOW_PEERS if available(p)] if args.peers else [])
    methods = args.methods or engine + peers
    plan = []
    for s in range(args.seeds):  # seeds outermost: an interrupted benchmark still covers everything
        for p in args.problems:
            for m in methods:
                if m in SLOW_PEERS and s >= args.peer_seeds:
                    continue
                if not ((done.problem == p) & (done.method == m) & (done.seed == s) & (done.budget == args.budget)).any():
                    plan.append((p, m, s))
    return plan


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 of this engine and the cheap peers")
    ap.add_argument("--peer-seeds", type=int, default=3, help="seeds of the slow peers (pysamoo, Optuna, BoTorch)")
    ap.add_argument("--budget", type=int, default=200)
    ap.add_argument("--problems", nargs="*", default=list(BENCHMARKS), choices=list(BENCHMARKS))
    ap.add_argument("--methods", nargs="*", help="run only these (engine variants or peers)",
                    choices=list(ENGINE) + list(PEERS))
    ap.add_argument("--peers", action="store_true", help="also run the installed slow peers")
    ap.add_argument("--ablation", action="store_true", help="also run the one-change ablations")
    ap.add_argument("--scaling-only", action="store_true")
    ap.add_argument("--scaling", action="store_true", help="also time one cycle at n = 100, 300, 1000")
    ap.add_argument("--summarise-only", action="store_true", help="table and plot from runs.csv, no new runs")
    ap.add_argument("--quick", action="store_true", help="1 seed, 60 evaluations")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes for the runs (one BLAS thread each)")
    ap.add_argument("--out", default="results/benchmark_optimizer")
    args = ap.parse_args(argv)
    if args.quick:
        args.seeds, args.budget, args.peer_seeds = 1, 60, 1
    out = Path(args.out)
    (out / "archives").mkdir(parents=True, exist_ok=True)
    for name in args.problems:
        f = reference_front(name)
        print(f"  {name:12s} ref = {np.array2string(f.ref_point, precision=4)}  HV* = {f.hypervolume:.6g}"
              f"  ({BENCHMARKS[name].source})")
    if not args.scaling_only:
        runs_csv = out / "runs.csv"
        done = pd.read_csv(runs_csv) if runs_csv.exists() else pd.DataFrame(columns=["problem", "method", "seed", "budget"])
        plan = [] if args.summarise_only else _plan(args, done)
        if plan:   # the environment of the latest runs (runs.csv may hold rows of earlier ones)
            write_environment(out)

        def record(row):
            print(f"{row['problem']:12s} {row['method']:18s} seed {row['seed']}: HV/HV* = {row['final_hv_norm']:.3f}"
                  f"  wall {row['wall_time_s']:.1f} s", flush=True)
            pd.DataFrame([row]).to_csv(runs_csv, mode="a", header=not runs_csv.exists(), index=False)

        if args.jobs > 1 and plan:
            # fresh interpreters with one BLAS thread each: a forked worker inherits the parent's
            # BLAS thread pool, whose idle threads spin on the cores the other runs need
            for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
                os.environ[var] = "1"
            with ProcessPoolExecutor(args.jobs, mp_context=multiprocessing.get_context("spawn")) as pool:
                futures = [pool.submit(run_one, p, m, s, args.budget, out / "archives") for p, m, s in plan]
                for f in as_completed(futures):
                    record(f.result())
        else:
            for p, m, s in plan:
                record(run_one(p, m, s, args.budget, out / "archives"))
        runs = pd.read_csv(runs_csv)
        runs = runs[(runs.budget == args.budget) & runs.problem.isin(args.problems)]
        summarise(runs, out)
        plot(runs, out)
        print((out / "table.md").read_text())
    if args.scaling or args.scaling_only:
        print(scaling(out).to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
