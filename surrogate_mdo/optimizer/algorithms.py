"""The surrogate-assisted NSGA-II that ``optimize`` drives (its two baselines are in ``baselines``).

Each algorithm proposes the designs of one cycle. ``propose(cycle, q, seen, rng, warm)`` gets
everything evaluated in earlier cycles and the cycle's own generator; stateless algorithms (the
surrogate one, LHS) are asked only for cycles the archive does not yet hold, stateful ones (plain
NSGA-II) are replayed through every cycle so their internal state is rebuilt on resume.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from typing import ClassVar

import numpy as np
from scipy.spatial.distance import cdist
from scipy.stats import qmc
from threadpoolctl import threadpool_limits

from .archive import Proposal
from .evaluated import Evaluated
from .infill import explore_due, free_picks, select_infill, space_filling
from .progress import FIT, SEARCH, ProgressEvent, Reporter, silent
from .polish import polish
from .search import nsga2
from .model_choice import batch_scores, choose, worst_error
from .gp import GPSettings
from .settings import GP, Infill, TrustRegion
from .surrogate import SurrogateSet, output_keys


# the compass search's first step and the step below which it stops (unit cube)
POLISH_STEP, POLISH_MIN_STEP = 0.05, 1e-5


def latin_hypercube(n: int, d: int, rng: np.random.Generator) -> np.ndarray:
    """Optimised (random-cd) Latin hypercube in the unit cube."""
    return qmc.LatinHypercube(d=d, optimization="random-cd", rng=rng).random(n)


def default_n_initial(n_var: int) -> int:
    return 2 * (n_var + 1)


def surrogate_objective(surrogates: SurrogateSet, n_obj: int, n_constr: int, beta: float, max_relative_sd: float,
                        centres: np.ndarray | None = None, radius: float | None = None):
    """The surrogate predictions as the search's function of unit-cube designs: objectives
    mu - beta*sigma, and the total violation of the means of the first ``n_constr`` problem
    constraints, of the failure model, of a trust constraint relative_sd <= max_relative_sd,
    and, with centres, of the trust region (unit-cube L-infinity distance to the nearest centre
    <= radius).

    The trust constraints matter: far from the data each GP reverts to its mean, and independent
    GPs that all revert predict a design that is average in every objective at once, which on
    a front of conflicting objectives dominates nearly everything. A GP that has not yet seen an
    input matter also gives it a long length scale, so its predictions drift, with small sd, to the
    bounds of that input. Unbounded, the search chases such phantoms into unsampled corners of the
    box (seen on DTLZ2, where infill landed farther from the optimum than random designs)."""

    def evaluate(U):
        pred = surrogates.predict(surrogates.from_unit(U), constraint_sd=False)
        F = pred.mu[:, :n_obj] - beta * pred.sd[:, :n_obj]
        G = [pred.mu[:, n_obj: n_obj + n_constr], (pred.relative_sd - max_relative_sd)[:, None]]
        if pred.fail is not None:
            G.append(pred.fail[:, None])
        if centres is not None:
            G.append((trust_distance(U, centres) - radius)[:, None])
        return F, np.sum(np.maximum(np.hstack(G), 0.0), axis=1), np.hstack(G)

    return evaluate


def trust_distance(U: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """Unit-cube L-infinity distance of each row of U to the nearest centre."""
    return np.min(np.max(np.abs(U[:, None, :] - centres[None, :, :]), axis=2), axis=1)


@dataclass(frozen=True)
class SearchPlan:
    """One surrogate search of a cycle and the picks it supplies: NSGA-II from ``elite`` (in its
    initial population only with ``seed_with_elite``), on the first ``n_constr`` problem
    constraints, within ``radius`` of the elite (None: the whole box), on the bound
    mu - beta*sd of the objectives, where their sd is at most ``max_relative_sd`` of the prior;
    ``n_picks`` of its candidates chosen by ``criterion`` against ``front_F``. ``role``:
    "trust" (the feasibility-first search), "explore" or "free" (the unconstrained picks)."""

    role: str
    elite: np.ndarray
    seed_with_elite: bool
    n_constr: int
    front_F: np.ndarray
    n_picks: int
    criterion: str
    radius: float | None
    beta: float
    max_relative_sd: float


@dataclass
class SurrogateNSGA2:
    """GP surrogates + NSGA-II on their predictions, inside a trust region + batch infill to the
    true model.

    n_initial   size of the initial Latin hypercube (None: 2(d+1))
    batch_size  true evaluations per cycle after the initial design (q)
    pop_size, generations   NSGA-II on the surrogates, per cycle (and per search: a constrained
                problem has two, see ``Infill.unconstrained_picks``)
    polish_rounds  rounds of the compass search that polishes the search's candidates onto the
                predicted front (``polish``; 0: none). On a constrained problem it runs only in
                the cycles whose constraint models are accurate: each modelled constraint's
                median error over the recent batches at most ``POLISH_MAX_ERROR`` of its sd
                (``model_choice.worst_error``). The polish moves candidates until their predicted
                constraints turn active, so with an inaccurate constraint model it moves them
                onto the boundary of that model's errors: on the launcher (perigee error 0.6 sd)
                the feasible share of the late picks fell from 79-89 to 36-67 of 176 and the
                reference HV from 0.701 to 0.423 (median of seeds 1-5); on welded_beam
                (constraint errors 0.18-0.33) the median fell from 0.861 to 0.841. On DTLZ2
                (unconstrained; seeds 0-2, 200 evaluations) the
                non-dominated designs kept a distance g of 5-8e-3 from the front without it; with
                it and ``infill.credited`` 0.931 / 0.930 / 0.924 of HV* (0.913 / 0.917 / 0.911
                with the credit rule alone, 0.922 / 0.906 / 0.905 with the polish alone, 0.900
                with neither); 60 rounds from a step of 0.05 down to 1e-5 (30 rounds to 1e-3:
                ZDT1 0.9932 / 0.9928 against 0.9940 / 0.9933)
    gp, trust_region, infill   the settings of the surrogates, of where the search may go, and of
                how the batch is chosen (``settings``)
    """

    POLISH_MAX_ERROR: ClassVar[float] = 0.05

    n_initial: int | None = None
    batch_size: int = 10
    pop_size: int = 100
    generations: int = 50
    polish_rounds: int = 60
    gp: GP = field(default_factory=GP)
    trust_region: TrustRegion = field(default_factory=TrustRegion)
    infill: Infill = field(default_factory=Infill)
    stateful: bool = field(default=False, init=False, repr=False)

    def __post_init__(self):
        for name, kind in (("gp", GP), ("trust_region", TrustRegion), ("infill", Infill)):
            if not isinstance(getattr(self, name), kind):
                raise TypeError(f"SurrogateNSGA2 {name} must be a {kind.__name__}; got {getattr(self, name)!r}")

    def config(self) -> dict:
        return {"name": type(self).__name__, **{k: v for k, v in asdict(self).items() if k != "stateful"}}

    def start(self, problem, seed: int, report: Reporter = silent, ref_point=None) -> None:
        """``report`` receives the "fit" (output k of K) and "search" (generation) events;
        ``ref_point`` is the run's hypervolume reference point, if it has one (``Infill.hv_box``)."""
        self.problem = problem
        self.ref_point = None if ref_point is None else np.asarray(ref_point, float)
        self.n0 = self.n_initial or default_n_initial(problem.n_var)
        self.report = report

    def batch(self, cycle: int) -> int:
        return self.n0 if cycle == 0 else self.batch_size

    def propose(self, cycle: int, q: int, seen: Evaluated, rng: np.random.Generator, warm: dict | None) -> Proposal:
        # One BLAS thread: a multi-threaded BLAS sums in another order, and the chaotic search
        # then forks, so the same seed gave another study on a machine with another core count.
        # It is also faster: on 2 busy cores, OpenBLAS's threads made an 84-point Cholesky
        # solve 12x slower (10.8 ms against 0.85 ms). Parallelism comes from fitting the outputs
        # side by side instead (``SurrogateSet.fit``).
        with threadpool_limits(limits=1):
            return self._propose(cycle, q, seen, rng, warm)

    def _propose(self, cycle: int, q: int, seen: Evaluated, rng: np.random.Generator, warm: dict | None) -> Proposal:
        p, gp = self.problem, self.gp
        state = warm or {}
        theta_prev = state.get("theta")
        restarts = gp.restarts if theta_prev is None or cycle % GP.RESTART_EVERY == 0 else 0
        s = SurrogateSet(p, GPSettings(restarts=restarts, max_fit_points=gp.max_fit_points, max_iter=gp.max_iter,
                                       noise_bounds=(1e-9, GP.NOISE_MAX), kernel=gp.kernel, select=gp.select),
                         families=gp.models, constraint_warp=gp.constraint_warp)
        if cycle == 0 or seen.ok.sum() < 3:
            return Proposal(X=s.from_unit(latin_hypercube(q, p.n_var, rng)))
        t0 = time.perf_counter()
        window, accuracy = self._score_last_batch(state, seen)
        theta = s.fit(seen.X, np.hstack([seen.F, seen.G]), seen.ok, rng, theta_prev,
                      on_output=lambda k, n: self.report(ProgressEvent(FIT, k, n, cycle)))
        choice = choose(window, gp.models, len(s.keys))
        s.choice = dict(zip(s.keys, choice))
        polish_rounds = self.polish_rounds if self._constraints_accurate(s, window, choice) else 0
        t1 = time.perf_counter()
        radius = None if self.trust_region.radius is None else self._radius(s, seen, cycle)
        free_history = state.get("free", [])
        n_free = free_picks(min(self.infill.unconstrained_picks, q - 1), free_history, seen) if p.n_ieq_constr else 0
        explore_history = state.get("explore", [])
        searches = self._plan(seen, q, radius, n_free, explore_history)
        picks, search_s, select_s = [], 0.0, 0.0
        n_gen = self.generations * len(searches)
        for i, plan in enumerate(searches):
            t2 = time.perf_counter()
            X_cand, G_cand = self._search(s, plan, polish_rounds, rng,
                                          lambda g, i=i: self.report(ProgressEvent(SEARCH, i * self.generations + g,
                                                                                   n_gen, cycle)))
            t3 = time.perf_counter()
            pred = s.predict(X_cand)
            U_seen = np.vstack([s.to_unit(seen.X), *picks])
            chosen = select_infill(plan.criterion, s.to_unit(X_cand), pred.mu[:, : p.n_obj], pred.sd[:, : p.n_obj],
                                   G_cand, plan.front_F, U_seen, plan.n_picks, plan.beta, Infill.MIN_DISTANCE, rng,
                                   union_box=self.infill.hv_box != "front",
                                   ref_point=self.ref_point if self.infill.hv_box == "run" else None)
            if len(chosen) < plan.n_picks:
                U_seen = np.vstack([U_seen, chosen])
                chosen = np.vstack([chosen, self._fill(s, plan.elite, plan.n_constr, plan.radius, U_seen,
                                                       plan.n_picks - len(chosen), rng)])
            picks.append(chosen)
            search_s, select_s = search_s + t3 - t2, select_s + time.perf_counter() - t3
        X = s.from_unit(np.vstack(picks))
        predicted = {f: [[float(v) for v in row] for row in P] for f, P in s.predict_families(X).items()}
        state = {"theta": theta, "window": window, "choice": choice, "accuracy": accuracy,
                 "polished": bool(polish_rounds), "free": (free_history + [[cycle, n_free]])[-Infill.FREE_WINDOW:],
                 "explore": _explore_history(explore_history, searches, cycle),
                 "predicted": {"cycle": cycle, "families": predicted}}
        return Proposal(X=X, hyperparameters=state, fit_time_s=t1 - t0, search_time_s=search_s, select_time_s=select_s)

    def _plan(self, seen: Evaluated, q: int, radius: float | None, n_free: int,
              explore_history: list = ()) -> list["SearchPlan"]:
        """The searches of this cycle, in the order their picks fill the batch: the
        feasibility-first search in the trust region; ``Infill.explore_picks`` from a search of
        the whole box on the lower confidence bound, while the trust region sits at its floor
        (``TrustRegion.RADIUS_MIN``) or at its cap (``radius_max``) and they earn their place
        (``infill.explore_due``); the ``n_free`` picks that ignore the constraints last
        (``infill.free_picks`` judges them by the end of the batch).

        At the cap the radius no longer bounds the search, and the mean alone cannot show a
        region the GPs underrate. ZDT3 seed 2's radius sat at the cap, and the last patch of its
        front was never evaluated: a GP fitted on its final archive predicts f2 = -0.35 +- 0.25 at
        x1 = 0.86 (truth -0.75), above the front's smallest f2 (-0.46), while the bound mu - sd
        lies below it. Such a pick gains only with ``infill.credited``'s full credit beyond the
        front's ideal."""
        p, infill = self.problem, self.infill
        n_explore = 0
        pinned = radius is not None and not TrustRegion.RADIUS_MIN < radius < self.trust_region.radius_max
        if pinned:
            n_explore = explore_due(min(infill.explore_picks, q - n_free - 1), list(explore_history), seen)
        elite, feasible, front_F = self._elite(seen), seen.feasible.any(), seen.front_F()
        plans = [SearchPlan("trust", elite, feasible, p.n_ieq_constr, front_F, q - n_free - n_explore, infill.criterion,
                            radius, infill.beta, TrustRegion.MAX_RELATIVE_SD)]
        if n_explore:
            plans.append(SearchPlan("explore", elite, feasible, p.n_ieq_constr, front_F, n_explore, infill.criterion,
                                    None, Infill.EXPLORE_BETA, np.inf))
        if n_free:
            nd = seen.front(seen.ok)
            plans.append(SearchPlan("free", seen.X[nd], True, 0, seen.F[nd], n_free, infill.unconstrained_criterion,
                                    radius, infill.beta, TrustRegion.MAX_RELATIVE_SD))
        return plans

    def _constraints_accurate(self, s: SurrogateSet, window: list, choice: list[str]) -> bool:
        """Whether every modelled problem constraint predicted the recent batches to within
        ``POLISH_MAX_ERROR`` of its sd: always on a problem without such constraints, never
        before any batch is scored."""
        n_obj = self.problem.n_obj
        modelled = [j for j in range(n_obj, n_obj + self.problem.n_ieq_constr) if j not in s.exact]
        if not modelled:
            return True
        error = worst_error(window, choice, modelled)
        return error is not None and error <= self.POLISH_MAX_ERROR

    def _score_last_batch(self, state: dict, seen: Evaluated) -> tuple[list, dict]:
        """Score every model family on the batch the last proposal predicted, now evaluated; the
        window of the last ``model_window`` scored batches, and the accuracy of the models that
        made that proposal ({output: [Kendall tau, mean |error| / output sd]})."""
        window = list(state.get("window", []))
        predicted = state.get("predicted")
        if not predicted:
            return window, {}
        batch = np.flatnonzero((seen.cycle == predicted["cycle"]) & seen.ok)
        rows = np.flatnonzero(seen.cycle == predicted["cycle"])
        keep = np.isin(rows, batch)
        Y = np.hstack([seen.F, seen.G])
        scale = np.nanstd(Y[seen.ok], axis=0)
        P = {f: np.asarray(v, float).reshape(len(rows), Y.shape[1])[keep] for f, v in predicted["families"].items()}
        scores = batch_scores(P, Y[batch], scale)
        window = (window + [scores])[-GP.MODEL_WINDOW:]
        keys = output_keys(self.problem.n_obj, self.problem.n_ieq_constr)
        used = state.get("choice") or [self.gp.models[0]] * len(keys)
        accuracy = {k: scores[used[j]][j] for j, k in enumerate(keys) if scores.get(used[j]) and scores[used[j]][j]}
        return window, accuracy

    def _search(self, s: SurrogateSet, plan: "SearchPlan", polish_rounds: int, rng, on_generation):
        """NSGA-II on the surrogates as ``plan`` says, then ``polish_rounds`` of the polish;
        returns the final population's designs and constraints. ``on_generation(g)`` is called
        after each generation g = 1..generations."""
        centres = None if plan.radius is None else s.to_unit(plan.elite)
        f = surrogate_objective(s, self.problem.n_obj, plan.n_constr, plan.beta, plan.max_relative_sd, centres,
                                plan.radius)
        elite = plan.elite if plan.seed_with_elite else plan.elite[:0]
        start = s.to_unit(self._initial_population(s, elite, rng, centres, plan.radius))
        U, _, _ = nsga2(lambda V: f(V)[:2], start, self.pop_size, self.generations, rng, on_generation)
        if polish_rounds:
            U = polish(lambda V: f(V)[:2], U, POLISH_STEP, POLISH_MIN_STEP, polish_rounds)
        return s.from_unit(U), f(U)[2]

    def _fill(self, s: SurrogateSet, elite, n_constr: int, radius, U_seen, n: int, rng) -> np.ndarray:
        """Designs that complete a batch whose candidates ran out: space-filling (max-min distance
        to everything evaluated) among random designs of the trust region that the surrogates
        predict feasible, then uniform random designs if those run out too. (Completing with
        uniform random designs of the whole box, which ignore the trust region and the
        constraints, was a suspect of the seed stalls; in every benchmark run measured the
        candidates never ran out, so neither rule was the cause.)"""
        d = self.problem.n_var
        pool_size = max(500, 50 * d)
        centres = None if radius is None else s.to_unit(elite)
        if centres is None:
            U = rng.random((pool_size, d))
        else:
            around = centres[rng.integers(len(centres), size=pool_size)]
            U = np.clip(around + radius * rng.uniform(-1.0, 1.0, (pool_size, d)), 0.0, 1.0)
        f = surrogate_objective(s, self.problem.n_obj, n_constr, self.infill.beta, TrustRegion.MAX_RELATIVE_SD,
                                centres, radius)
        chosen = space_filling(U, f(U)[1], U_seen, n, Infill.MIN_DISTANCE)
        return chosen if len(chosen) == n else np.vstack([chosen, _random_fill(rng, d, np.vstack([U_seen, chosen]),
                                                                                n - len(chosen), Infill.MIN_DISTANCE)])

    def _radius(self, s: SurrogateSet, seen: Evaluated, cycle: int) -> float:
        """The trust radius of this cycle. A classical trust region grows where the model's
        predictions come true and shrinks where they do not; here each of the last
        ``TrustRegion.WINDOW`` batches is judged by the current hyperparameters conditioned on the
        data before that batch, so the radius is a function of the archive and replays on resume.
        Measured on the benchmark: 0.001-0.01 median error on ZDT (linear distance function, the
        radius opens up), 0.01-0.1 on DTLZ2 (quadratic, the radius stays small)."""
        tr = self.trust_region
        steps = 0
        for c in range(max(1, cycle - tr.WINDOW), cycle):
            train, test = seen.ok & (seen.cycle < c), seen.ok & (seen.cycle == c)
            if train.sum() < 3 or not test.any():
                continue
            e = float(np.median(s.objective_errors(seen.X[train], seen.F[train], seen.X[test], seen.F[test])))
            steps += int(e < tr.ACCURATE) - int(e > tr.INACCURATE)
        return float(np.clip(tr.radius * 2.0**steps, tr.RADIUS_MIN, tr.radius_max))

    def _elite(self, seen: Evaluated) -> np.ndarray:
        """The true feasible non-dominated designs; without any, the least-violating successful ones."""
        feas = seen.feasible
        if feas.any():
            return seen.X[seen.front(feas)]
        ok = seen.ok
        cv = np.sum(np.maximum(np.nan_to_num(seen.G[ok], nan=np.inf), 0.0), axis=1)
        return seen.X[ok][np.argsort(cv, kind="stable")[: max(1, self.batch_size // 2)]]

    def _initial_population(self, s: SurrogateSet, elite, rng, centres, radius) -> np.ndarray:
        """The true non-dominated designs (up to half the population), then random designs: in
        the trust region around random centres, or in the whole box without one."""
        elite = elite[: self.pop_size // 2]
        n_random, d = self.pop_size - len(elite), self.problem.n_var
        if centres is None:
            U = rng.random((n_random, d))
        else:
            around = centres[rng.integers(len(centres), size=n_random)]
            U = np.clip(around + radius * rng.uniform(-1.0, 1.0, (n_random, d)), 0.0, 1.0)
        return np.vstack([elite, s.from_unit(U)])


def _explore_history(history: list, plans: list[SearchPlan], cycle: int) -> list:
    """The exploring batches ``infill.explore_due`` judges, with this cycle's if it has any:
    [cycle, first row of its exploring picks in the batch, how many]."""
    first = 0
    for plan in plans:
        if plan.role == "explore":
            history = history + [[cycle, first, plan.n_picks]]
        first += plan.n_picks
    return history[-Infill.EXPLORE_WINDOW:]


def _random_fill(rng, d: int, U_seen: np.ndarray, n: int, min_distance: float) -> np.ndarray:
    radius = min_distance * np.sqrt(d)
    chosen = []
    seen = U_seen
    while len(chosen) < n:
        u = rng.random(d)
        if len(seen) == 0 or cdist(u[None, :], seen).min() >= radius:
            chosen.append(u)
            seen = np.vstack([seen, u]) if len(seen) else u[None, :]
    return np.array(chosen).reshape(n, d)
