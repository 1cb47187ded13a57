"""Peers of the surrogate optimizer on the launcher: the benchmark's peers (``optimizer_peers``:
the small scikit-learn GP + k-means baseline, and pysamoo, Optuna or BoTorch where installed) on
the launcher problem, with the same budget, initial design and batch as the study, judged by the
reference front like ``compare_to_reference.py``.

    python experiments/launcher_peers.py [--peers gp_kmeans] [--seeds 1 2 3] [--budget 300]
        [--reference results/reference_front] [--out results/optimizer/launcher_peers]

The peers' loops take no failed evaluation (NaN outputs): each failure is given, per output, the
worst finite value evaluated so far (the largest), and its constraints at least +1, so that it is
infeasible; it counts as infeasible in the hypervolume whatever was imputed. Evaluations run in
this process, one at a time (29 ms each on the launcher). Writes runs.csv (one row per peer and
seed: the hypervolume fraction at 100/200/300 evaluations, wall time, failures) and table.md.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
from pymoo.core.problem import Problem

from surrogate_mdo.experiment import load_experiment
from surrogate_mdo.optimizer import hypervolume
from surrogate_mdo.optimizer.algorithms import default_n_initial
from surrogate_mdo.optimizer.hv import feasible_mask

sys.path.insert(0, str(Path(__file__).resolve().parent))
from optimizer_peers import PEERS, available, run_peer  # noqa: E402

CHECKPOINTS = (100, 200, 300)


class ImputedProblem(Problem):
    """The launcher problem with each failed row replaced by the worst values seen so far."""

    def __init__(self, problem):
        self.inner = problem
        self.status: list[str] = []   # "ok" or "failed", in evaluation order
        self.worst = None
        super().__init__(n_var=problem.n_var, n_obj=problem.n_obj, n_ieq_constr=problem.n_ieq_constr,
                         xl=problem.xl, xu=problem.xu)

    def _evaluate(self, X, out, *args, **kwargs):
        res = self.inner.evaluate(np.atleast_2d(X), return_as_dictionary=True)
        Y = np.hstack([np.asarray(res["F"], float), np.asarray(res["G"], float)])
        bad = ~np.all(np.isfinite(Y), axis=1)
        good = Y[~bad]
        if len(good):
            top = good.max(axis=0)
            self.worst = top if self.worst is None else np.maximum(self.worst, top)
        fill = np.zeros(Y.shape[1]) if self.worst is None else self.worst.copy()
        fill[self.n_obj:] = np.maximum(fill[self.n_obj:], 1.0)
        Y[bad] = fill
        self.status.extend("failed" if b else "ok" for b in bad)
        out["F"], out["G"] = Y[:, : self.n_obj], Y[:, self.n_obj:]


def hv_at(F, G, status, n, ref, hv_ref) -> float:
    return hypervolume(F[:n][feasible_mask(G[:n], np.asarray(status[:n]))], ref) / hv_ref


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="experiments/microlauncher.toml")
    ap.add_argument("--peers", nargs="+", default=["gp_kmeans"], choices=list(PEERS))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--budget", type=int, default=300)
    ap.add_argument("--reference", default="results/reference_front")
    ap.add_argument("--out", default="results/optimizer/launcher_peers")
    args = ap.parse_args()
    exp = load_experiment(args.config)
    reference = json.loads((Path(args.reference) / "reference.json").read_text())
    ref, hv_ref = np.array(reference["ref_point"]), reference["hypervolume"]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs_path = out / "runs.csv"
    rows = pd.read_csv(runs_path).to_dict("records") if runs_path.exists() else []
    done = {(r["peer"], r["seed"]) for r in rows}
    for peer in args.peers:
        if not available(peer):
            print(f"{peer}: not installed, skipped")
            continue
        for seed in args.seeds:
            if (peer, seed) in done:
                continue
            problem = ImputedProblem(exp.problem())
            n0 = default_n_initial(problem.n_var)
            t0 = time.perf_counter()
            trace = run_peer(peer, problem, args.budget, n0, exp.algorithm().batch_size, seed, ref)
            wall = time.perf_counter() - t0
            row = {"peer": peer, "seed": seed, "wall_time_s": wall, "n_failed": problem.status[: args.budget].count("failed"),
                   **{f"hv@{n}": hv_at(trace.F, trace.G, problem.status, n, ref, hv_ref) for n in CHECKPOINTS}}
            rows.append(row)
            pd.DataFrame(rows).to_csv(runs_path, index=False)
            print(json.dumps(row), flush=True)
    table = pd.DataFrame(rows)
    lines = ["| peer | seed | HV at 100 / 200 / 300 (fraction of the reference front's) | wall s | failed |",
             "|---|---|---|---|---|"]
    lines += [f"| {r.peer} | {r.seed} | {r['hv@100']:.3f} / {r['hv@200']:.3f} / {r['hv@300']:.3f} | "
              f"{r.wall_time_s:.0f} | {r.n_failed} |" for _, r in table.iterrows()]
    (out / "table.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
