"""The settings of ``SurrogateNSGA2``, grouped by the part of a cycle they steer: the Gaussian
processes (``GP``), the trust region of the search (``TrustRegion``) and the choice of the batch
(``Infill``). Each default is the one the benchmark (experiments/benchmark_optimizer.py) ran;
the reason for each is given where it is defined. The rules' constants that no benchmark run has
varied are named constants here, not settings.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from .gp import GP_KERNELS, GP_SELECTIONS
from .infill import INFILL_CRITERIA
from .surrogate import CONSTRAINT_WARPS, MODEL_FAMILIES

HV_BOXES = ("run", "union", "front")


@dataclass(frozen=True)
class GP:
    """The surrogate of each objective and constraint.

    kernel        "matern+matern" (default), "matern" or "matern+quadratic"; see ``gp``. The sum
                  of two Matérns lets a GP learn that some inputs act on an output apart from the
                  others, and carry what it learned about them to regions of the others not yet
                  sampled. On C2-DTLZ2 it is the difference between finding the four feasible
                  patches of the front by 200 evaluations or not
    restarts      random restarts of the likelihood search, on the first surrogate cycle and
                  every ``RESTART_EVERY`` cycles; the cycles between start only from the previous
                  cycle's optimum (warm start). A cycle with restarts costs 3.8x one without
                  (67.7 s against 17.7 s of fit at n = 300 on the launcher), but they are needed:
                  with restarts on the first cycle only, C2-DTLZ2 seed 0 ended at 0.49 of HV*
                  (0.98 with them); searching the hyperparameters only every third cycle, and
                  conditioning the old ones on the new data between, ended at 0.76 (and DTLZ2 at
                  0.874 against 0.900)
    max_fit_points  above this many training points the hyperparameters are fitted on a random
                  subset of that size, and the GP is then conditioned on all points. 120 would cut
                  the launcher's fit 3-7x (39.6 against 130.4 s in a cycle at n = 284 with
                  restarts) but costs C2-DTLZ2: 0.953/0.972/0.974 against 0.976/0.986/0.986 on
                  seeds 0-2 (OSY 0.991/0.995/0.996, ZDT3 unchanged), below its 0.975 target
    max_iter      L-BFGS-B iterations of each likelihood search
    models        model families each output may use, chosen per output by Kendall's tau on the
                  last ``MODEL_WINDOW`` batches before they were evaluated (``model_choice``):
                  "gp" alone, or ("gp", "rbf") to add a cubic RBF with a polynomial tail
    select        which of the likelihood optima (warm start, restarts) each GP uses.
                  "leave_one_out" (default): the most likely, unless another predicts the training
                  outputs left out one at a time clearly better (``gp.LOO_MARGIN``,
                  ``gp.LOO_FLOOR``; the margin alone when the most likely has a length scale at its
                  lower bound); a warm optimum with such a length scale gets the kernel's default
                  start as one more candidate. "likelihood": the most likely. On a launcher run
                  (seed 3) the likelihood kept a spiky warm-started optimum of the perigee that
                  predicted missed orbits as met, cycle after cycle (docs/optimizer.md, "Which
                  optimum a GP uses"). Over launcher seeds 1-10 the median rose from 0.643 to 0.696
                  of the reference front's HV and the worst seed from 0.0 (no feasible design in 300
                  evaluations) to 0.415; the protocol's medians moved by 0.0002-0.057 both ways (OSY
                  and bnh unchanged). The margin alone for a spiky most likely optimum lifted ZDT1's
                  median from 0.9935 to 0.9946 and changed one launcher seed of 20
                  (docs/optimizer.md, "A spiky optimum at the top of the likelihood")
    constraint_warp  "bilog" (default): each constraint's GP models sign(g) log(1 + |g|), and its
                  predictions are mapped back (``surrogate``); "none": g as it is. The sign, and so
                  the feasible boundary, is kept; designs far out are compressed. On welded_beam
                  (10 seeds) the median rose from 0.837 to 0.909 of HV*, the worst seed from 0.496
                  to 0.670; OSY's seed 3, stalled at 0.420, reached 0.994; C2-DTLZ2's seed 0 rose
                  from 0.848 to 0.983 (results/optimizer/benchmark_validation.md, "Session 17")
    """

    MODEL_WINDOW: ClassVar[int] = 5
    RESTART_EVERY: ClassVar[int] = 2
    # upper bound of the white-noise variance, in standardised output units: the true models are
    # deterministic, and a looser bound let the GPs explain a weak but real input effect as noise
    # (DTLZ2's distance variables)
    NOISE_MAX: ClassVar[float] = 1e-4

    kernel: str = "matern+matern"
    restarts: int = 2
    max_fit_points: int = 200
    max_iter: int = 100
    models: tuple[str, ...] = ("gp",)
    select: str = "leave_one_out"
    constraint_warp: str = "bilog"

    def __post_init__(self):
        if self.constraint_warp not in CONSTRAINT_WARPS:
            raise ValueError(f"unknown GP constraint_warp {self.constraint_warp!r}; choose from {CONSTRAINT_WARPS}")
        if self.kernel not in GP_KERNELS:
            raise ValueError(f"unknown GP kernel {self.kernel!r}; choose from {GP_KERNELS}")
        if self.select not in GP_SELECTIONS:
            raise ValueError(f"unknown GP select {self.select!r}; choose from {GP_SELECTIONS}")
        object.__setattr__(self, "models", tuple(self.models))
        unknown = [m for m in self.models if m not in MODEL_FAMILIES]
        if unknown or not self.models or self.models[0] != "gp":
            raise ValueError(f"models must start with 'gp' and name only {MODEL_FAMILIES}; got {self.models}")
        for name in ("restarts", "max_fit_points", "max_iter"):
            if getattr(self, name) < (0 if name == "restarts" else 1):
                raise ValueError(f"GP {name} must be >= {0 if name == 'restarts' else 1}; got {getattr(self, name)}")


@dataclass(frozen=True)
class TrustRegion:
    """Where the search may go: within ``radius`` (unit cube, L-infinity) of the true
    non-dominated designs, and where the GPs' objective sd is at most ``MAX_RELATIVE_SD`` of their
    prior sd.

    radius        half-width at the start; None searches the whole box. The radius is then
                  doubled for each of the last ``WINDOW`` batches the surrogates predicted to
                  within ``ACCURATE`` (median objective error in output standard deviations) and
                  halved for each they missed by more than ``INACCURATE`` (``SurrogateNSGA2._radius``)
    radius_max    the cap, the whole box (1.0): with 0.5 the region could never cover it, and on
                  OSY, where the radius sat at that cap every cycle because the models were
                  accurate, it kept the search out of the basin x5 = 1 that holds most of the
                  front (seeds 0 and 2 stopped at 0.64 of HV*; with the cap at 1 they reach 0.993
                  and 0.994)
    """

    WINDOW: ClassVar[int] = 4
    ACCURATE: ClassVar[float] = 0.005
    INACCURATE: ClassVar[float] = 0.05
    RADIUS_MIN: ClassVar[float] = 0.05
    MAX_RELATIVE_SD: ClassVar[float] = 0.5

    radius: float | None = 0.15
    radius_max: float = 1.0

    def __post_init__(self):
        if self.radius is not None and not 0.0 < self.radius <= 1.0:
            raise ValueError(f"trust-region radius must be in (0, 1] or None; got {self.radius}")
        if not self.RADIUS_MIN <= self.radius_max <= 1.0:
            raise ValueError(f"trust-region radius_max must be in [{self.RADIUS_MIN}, 1]; got {self.radius_max}")


@dataclass(frozen=True)
class Infill:
    """How the batch of true evaluations is chosen among the search's candidates (``infill``).

    criterion     "hvi_lcb" (default): greedy hypervolume improvement of mu - beta*sigma; or "spread"
    beta          weight of the GP standard deviation in that bound (0: the predicted mean; the
                  trust region bounds the risk instead)
    unconstrained_picks  of each batch on a constrained problem, this many (at most q - 1) come
                  from a second search that ignores the problem's constraints (not the failure
                  model), inside the trust region around the front of all successful designs,
                  feasible or not, chosen by ``unconstrained_criterion`` against that front.
                  Feasibility-first search and infill never evaluate a design the constraint GPs
                  predict infeasible, so a wrong "infeasible" is never corrected: on C2-DTLZ2 the
                  GP predicted the centre patch infeasible with confidence (G = 0.20 +- 0.05,
                  truth -0.16) and every run stayed on the one patch it found first. They earn
                  their share (``infill.free_picks``): none while no evaluated design is feasible,
                  and ``FREE_PROBE`` once none of those of the last ``FREE_WINDOW`` batches that had
                  any came out feasible. On the launcher they never did: 0 feasible of 345 over
                  seeds 1-3 (median total violation 13.6-14.9, the feasibility-first picks'
                  0.22-1.59), so half of every batch was lost; with the rule seed 1 reached 0.757
                  of the reference front's HV (was 0.704) and seed 3 0.452 (was no feasible design
                  at 184 evaluations). On the benchmark (seeds 0-2, 200 evaluations): OSY
                  0.991/0.995/0.995 (was 0.993/0.993/0.993), C2-DTLZ2 0.976/0.986/0.986 (was
                  0.984/0.983/0.981), ZDT3 bit-identical (unconstrained)
    unconstrained_criterion  "spread" by default: the max-min distance rule goes where the front
                  has no designs yet; the hypervolume gain against the unconverged unconstrained
                  front never took a design toward the centre of C2-DTLZ2's concave front, whose
                  centre patch alone holds 0.68 of the true front's hypervolume
    hv_box        "run" (default): with the run's own reference point (``optimize(ref_point=...)``)
                  the hypervolume gain is taken there once the whole true front lies inside it
                  (the "union" box before, and without one), and the spread of the unconstrained
                  picks is measured in its scale (``infill.select_infill``). The launcher's point
                  weighs the front's payload end (twice the baseline's cost, 30 x its touchdown
                  speed): seeds 1-5 ended at 0.856 / 0.720 / 0.438 / 0.846 / 0.967 of the
                  reference front's HV at 300 evaluations (the box: 0.682 / 0.619 / 0.698 / 0.688
                  / 0.674); OSY 0.995 and ZDT1 0.995 over 10 seeds (0.988 and 0.994)
                  "union": the box is 1.1 x the extent of the non-dominated set of the true front
                  and the predicted candidates, so that a candidate restoring a lost part of the
                  front is credited; "front": 1.1 x the true front's extent, under which ZDT3 lost
                  its first patch for good (seeds 1 and 2 at 0.817 of HV* after 100 evaluations;
                  with "union" 0.995)

    explore_picks  of each batch whose trust radius is at its floor (``TrustRegion.RADIUS_MIN``) or
                  at its cap (``TrustRegion.radius_max``; ZDT3's worst seed 0.817 -> 0.997, together
                  with ``infill.credited``'s floor rule), this many (at most q - 1, before the
                  unconstrained picks) come from a search of the whole box, without the trust region
                  and its limit on the GPs' sd, on the lower confidence bound mu - ``EXPLORE_BETA``
                  sd of the objectives, chosen by ``criterion`` as the other picks are; none while
                  nothing is feasible, and none for the rest of the run once ``EXPLORE_WINDOW``
                  batches of them in a row added nothing to the feasible front
                  (``infill.explore_due``). A trust region around the front found first cannot leave
                  that front's basin: on Kursawe, seeds 5 and 9 ended at 0.042 and 0.000 of HV* with
                  every non-dominated design at x1 = -4.1 and 4.5, while the true front lies at x1 =
                  0, 0.41-0.45 of the box away, and the radius sat at its floor of 0.05. With the
                  pick, Kursawe's median over 10 seeds rose from 0.661 to 0.854 (worst 0.000 to
                  0.617), welded_beam's from 0.892 to 0.905; six protocol problems never make one at
                  the floor; the launcher makes one or two in half its seeds (docs/optimizer.md,
                  "The exploring pick")

    A duplicate rule keeps every pick at least ``MIN_DISTANCE`` x sqrt(d) (unit cube) from
    everything evaluated; a batch whose candidates run out is completed by the space-filling rule
    among random designs of the trust region predicted feasible (``SurrogateNSGA2._fill``).
    """

    MIN_DISTANCE: ClassVar[float] = 1e-3
    # weight of the sd in the lower confidence bound of the exploring picks' search, and the
    # batches in a row whose exploring picks added nothing to the front before they stop
    EXPLORE_BETA: ClassVar[float] = 1.0
    EXPLORE_WINDOW: ClassVar[int] = 3
    # the unconstrained picks are judged on the last FREE_WINDOW batches that had any; when none
    # of them landed feasible, FREE_PROBE picks (not 0) keep checking whether that has changed
    FREE_WINDOW: ClassVar[int] = 3
    FREE_PROBE: ClassVar[int] = 1

    criterion: str = "hvi_lcb"
    beta: float = 0.0
    unconstrained_picks: int = 5
    unconstrained_criterion: str = "spread"
    hv_box: str = "run"
    explore_picks: int = 1

    def __post_init__(self):
        for name in ("criterion", "unconstrained_criterion"):
            if getattr(self, name) not in INFILL_CRITERIA:
                raise ValueError(f"unknown infill {name} {getattr(self, name)!r}; choose from {INFILL_CRITERIA}")
        if self.hv_box not in HV_BOXES:
            raise ValueError(f"unknown hv_box {self.hv_box!r}; choose from {HV_BOXES}")
        if self.beta < 0 or self.unconstrained_picks < 0 or self.explore_picks < 0:
            raise ValueError("infill beta, unconstrained_picks and explore_picks must be >= 0")

