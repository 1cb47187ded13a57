"""Surrogate-assisted multi-objective optimization of expensive pymoo problems.

This package knows nothing of rockets: it optimizes any pymoo ``Problem`` with objectives
(minimised) and inequality constraints (``G <= 0`` feasible); equality constraints are refused.

    from surrogate_mdo.optimizer import SurrogateNSGA2, optimize
    res = optimize(problem, SurrogateNSGA2(batch_size=10), budget=200, seed=1,
                   archive="results/run/archive.sqlite", executor="process")
    res.pareto_F, res.history

Algorithm (``SurrogateNSGA2``): an optimised Latin hypercube of n0 = 2(d+1) true evaluations; then
per cycle one GP per objective and constraint (``surrogate``), whose kernel is the sum of two
anisotropic Matérns so that what a GP learns about some inputs carries over to regions of the
others it has not seen (``GP.kernel``), each using its most likely hyperparameters unless another
optimum predicts the training outputs left out one at a time clearly better (``GP.select``), all
fitted side by side with BLAS pinned to one thread (the same archive on any machine); NSGA-II on
their predictions (``search``, on arrays) inside a trust region around the true non-dominated
designs, its candidates then polished onto the predicted front by a compass search (``polish``),
and q = ``batch_size`` infill points chosen by greedy hypervolume improvement of the predicted
mean, in a box that spans the non-dominated set of the true front and the predicted candidates, a
prediction beyond the front's ideal credited as that ideal where the front presses against a floor
and in full elsewhere (``infill.credited``), with a duplicate-distance rule (``infill``), until
``budget`` true evaluations are spent. The trust region's radius doubles for each recent batch the
GPs predicted accurately and halves for each they did not, up to the whole box
(``SurrogateNSGA2._radius``): model uncertainty is measured on the true model's answers rather than
trusted from the GPs' own standard deviations. On a constrained problem 5 picks of each batch
(``Infill.unconstrained_picks``) come from a second search that ignores the constraints; they are
chosen by the ``spread`` rule (``Infill.unconstrained_criterion``) against the front of all
successful designs, so that a region the constraint GPs wrongly predict infeasible still gets
evaluated. While the trust region has collapsed to its floor or spans the whole box, one pick of
each batch (``Infill.explore_picks``) comes from a search of the whole box on the lower confidence
bound, so that a run can leave the basin of the front it found first; it stops once three batches
of such picks have added nothing to the front (``infill.explore_due``). Each cycle also records how
well the models predicted the batch just evaluated (Kendall's tau, error over the output's sd;
``model_choice``), and can choose per output between the GP and an RBF with a polynomial tail by
that score (``GP.models``).
Settings come in three groups, ``GP``, ``TrustRegion`` and ``Infill`` (``settings``).
Baselines on the same evaluation and archive path (``baselines``): ``NSGA2Baseline`` (plain
NSGA-II on the true model) and ``LHSBaseline`` (one Latin hypercube of the whole budget).

Conventions a problem follows
-----------------------------
Failure and error. An evaluation is "failed" when the problem rejects the design: it sets
``out["status"]`` (one string per row) to ``"failed"``, or sets non-finite values in
``out["F"]``/``out["G"]``; ``out["error"]`` (one string per row) gives the reason that is
archived. It is an "error" when ``_evaluate`` raises, sets status ``"error"`` (or any status
but these three), or its worker dies twice: a fault of the code or the machine, counted apart
(``OptimizeResult.n_error``, the history's ``n_error``) so that a bug never hides among the
designs that do not work. Set the rows of F and G that are not ok to NaN. Either kind counts
against the budget, is archived with its reason, is never feasible, and never enters a
regression target; both steer the search through the failure model, fitted when any evaluation
is not ok: a GP regression on labels (+1 not ok, -1 ok) whose predicted mean is an extra
constraint of the surrogate search. Evaluations are sent one design (one row) at a time.

Records. A problem may also set ``out["record"]``, one JSON-able value per row (a dict of its
own outputs, say): the archive keeps it with the evaluation, whatever its status, and
``OptimizeResult.records`` returns it, so that reports are drawn from the archive alone.

Cheap exact outputs. A problem may define ``exact_outputs(X) -> dict[int, ndarray]``: for the
outputs that are cheap, exact functions of the design (e.g. a payload that is itself a design
variable), a map from their index in [F | G] (objectives 0..n_obj-1, then constraints) to their
values at the rows of X. Those outputs are computed with it during the search instead of being
modelled; the true evaluation still returns them and they are archived as returned.

Reproducibility and resume
--------------------------
One integer seed drives everything. Cycle c draws all its randomness (LHS, GP restarts and
subsets, NSGA-II, infill) from one ``numpy.random.Generator`` that is a fixed function of
(seed, c) (``cycle_rng``), handed to pymoo as its ``seed`` so pymoo draws no entropy of its own.
Every evaluation is committed to the SQLite archive (WAL) as soon as it completes; a cycle's
proposal is committed before any of it runs; the GP hyperparameters that seed the next cycle's
warm start are archived with it. Restarting ``optimize`` on an existing archive therefore
evaluates only what is pending and ends with the archive an uninterrupted run would have written
(timestamps, timings and retry counts aside).

Locking and progress. A file archive is locked while ``optimize`` works in it: a second process
gets ``lock.Locked``, whose message names the holder (pid, host). ``optimize(progress=report)``
calls ``report(ProgressEvent(phase, done, total, cycle))`` during the initial design, each
surrogate fit (output k of K), the search (generation) and the infill (evaluation n of N); see
``progress``. An algorithm's ``start(problem, seed, report)`` receives the same reporter.

Executors: serial (default), ``ProcessPoolEvaluator`` (local process pool), ``DaskEvaluator``
(a ``LocalCluster`` of n workers, or an existing scheduler address). A worker that dies
mid-evaluation has it retried once; a second death records it as an error and the run continues.
"""

from .algorithms import SurrogateNSGA2
from .baselines import LHSBaseline, NSGA2Baseline
from .archive import Archive, ArchiveError
from .driver import OptimizeResult, cycle_rng, load_result, optimize
from .executors import DaskEvaluator, ProcessPoolEvaluator, SerialExecutor
from .hv import hypervolume, non_dominated
from .lock import Locked
from .progress import ProgressEvent
from .settings import GP, Infill, TrustRegion

__all__ = [
    "Archive", "ArchiveError", "DaskEvaluator", "GP", "Infill", "LHSBaseline", "Locked", "NSGA2Baseline", "OptimizeResult",
    "ProcessPoolEvaluator", "ProgressEvent", "SerialExecutor", "SurrogateNSGA2", "TrustRegion", "cycle_rng", "hypervolume",
    "load_result", "non_dominated", "optimize",
]
