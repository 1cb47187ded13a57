"""The two baselines ``optimize`` can drive on the true model, beside ``SurrogateNSGA2``: the
whole budget as one Latin hypercube, and plain NSGA-II (pymoo's, through ask and tell).

Each proposes the designs of one cycle, as ``algorithms`` describes; LHS is stateless, NSGA-II is
stateful and replayed through every cycle on resume.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.population import Population
from pymoo.operators.sampling.lhs import LHS

from .algorithms import latin_hypercube
from .archive import Proposal
from .evaluated import cycle_rng
from .progress import Reporter, silent


@dataclass
class LHSBaseline:
    """The whole budget as one optimised Latin hypercube, evaluated in one cycle."""

    stateful: bool = field(default=False, init=False, repr=False)

    def config(self) -> dict:
        return {"name": type(self).__name__}

    def start(self, problem, seed: int, report: Reporter = silent, ref_point=None) -> None:
        self.problem = problem

    def batch(self, cycle: int) -> int:
        return 10**12  # capped by the budget

    def propose(self, cycle, q, seen, rng, warm) -> Proposal:
        p = self.problem
        xl, xu = np.asarray(p.xl, float), np.asarray(p.xu, float)
        return Proposal(X=xl + latin_hypercube(q, p.n_var, rng) * (xu - xl))


@dataclass
class NSGA2Baseline:
    """Plain NSGA-II on the true model (pymoo ask/tell), LHS initial population of ``pop_size``,
    then ``n_offsprings`` true evaluations per generation. Failed evaluations are given infinite
    constraint violation, so survival ranks them last."""

    pop_size: int = 20
    n_offsprings: int = 10
    stateful: bool = field(default=True, init=False, repr=False)

    def config(self) -> dict:
        return {"name": type(self).__name__, "pop_size": self.pop_size, "n_offsprings": self.n_offsprings}

    def start(self, problem, seed: int, report: Reporter = silent, ref_point=None) -> None:
        self.problem = problem
        self._algo = NSGA2(pop_size=self.pop_size, n_offsprings=self.n_offsprings, sampling=LHS())
        self._algo.setup(problem, seed=cycle_rng(seed, -1), termination=("n_gen", 10**9))
        self._pending: Population | None = None

    def batch(self, cycle: int) -> int:
        return self.pop_size if cycle == 0 else self.n_offsprings

    def propose(self, cycle, q, seen, rng, warm) -> Proposal:
        if self._pending is not None:
            last = seen.cycle == cycle - 1
            F, G = seen.F[last].copy(), seen.G[last].copy()
            bad = ~seen.ok[last]
            # Survival ranks a failed design last through its infinite violation; its objectives
            # only need to be finite, so they take the worst values seen.
            worst = np.nanmax(seen.F[seen.ok], axis=0) if seen.ok.any() else np.zeros(F.shape[1])
            F[bad] = worst
            G[bad] = np.inf
            pop = self._pending
            pop.set("F", F)
            if G.shape[1]:
                pop.set("G", G)
            for ind, failed in zip(pop, bad):
                if failed:
                    ind.CV = np.array([np.inf])
                ind.evaluated.update(("F", "G", "H"))
            self._algo.tell(infills=pop)
        pop = self._algo.ask()
        pop = pop[:q]
        self._pending = pop
        return Proposal(X=pop.get("X"))
