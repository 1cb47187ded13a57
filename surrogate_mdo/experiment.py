"""An experiment as configuration: mission, design-space bounds, optimizer settings, budget,
seed and executor, in one TOML file.

    name = "microlauncher"
    seed = 1
    budget = 300
    configuration = "reusable"          # or "expendable"
    mission_file = "mission.toml"       # optional, relative to this file; else the shipped one
    design_space_file = "space.toml"    # optional, relative to this file; else the shipped one
    [mission]                           # optional overrides of the mission, same keys
    [design_space.variables.diameter_m] # optional bound overrides
    [optimizer]                         # SurrogateNSGA2 settings, or algorithm = "nsga2" | "lhs"
    [optimizer.gp]                      # kernel, restarts, max_fit_points
    [optimizer.trust_region]            # radius, radius_max
    [optimizer.infill]                  # criterion, beta, unconstrained_picks, explore_picks
    [executor]                          # kind = "serial" | "process" | "dask"
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from surrogate_mdo.errors import InputError
from surrogate_mdo.inputs import DesignSpace, Mission, load_design_space, mission_from_mapping
from surrogate_mdo.inputs.design import design_space_from_mapping
from surrogate_mdo.inputs.mission import check_mission
from surrogate_mdo.params import build, param, read_toml, section


# Every default below is SurrogateNSGA2's own (tested equal), so the launcher runs on the one set
# of defaults the benchmark validated. The names of gp.GP_KERNELS, gp.GP_SELECTIONS and
# surrogate.CONSTRAINT_WARPS are spelt out (tested) because importing the optimizer here would
# cost every experiment load some 3 s.
@dataclass(frozen=True)
class GPSection:
    kernel: str = param("matern+matern", choices=("matern", "matern+matern", "matern+quadratic"),
                        doc="GP kernel (see surrogate_mdo.optimizer.gp)")
    restarts: int = param(2, lo=0, hi=100, doc="random restarts of the hyperparameter fit, on the "
                          "first surrogate cycle and every 2nd (the others start from the previous optimum)")
    max_fit_points: int = param(200, lo=10, hi=100_000, doc="largest training set of the GP "
                                "hyperparameter fit (the GPs are conditioned on all points)")
    select: str = param("leave_one_out", choices=("likelihood", "leave_one_out"),
                        doc="which optimum of the hyperparameter fit each GP uses: the best "
                        "leave-one-out predictions, or the highest likelihood")
    constraint_warp: str = param("bilog", choices=("bilog", "none"),
                                 doc="each constraint's GP models sign(g) log(1 + |g|) (bilog), or g itself (none)")


@dataclass(frozen=True)
class TrustRegionSection:
    radius: float = param(0.15, lo=0.0, hi=1.0, doc="initial half-width of the trust region around "
                          "the true non-dominated designs, unit cube; 0 searches the whole box")
    radius_max: float = param(1.0, lo=0.05, hi=1.0, doc="largest half-width the radius may grow to")


@dataclass(frozen=True)
class InfillSection:
    criterion: str = param("hvi_lcb", choices=("hvi_lcb", "spread"),
                           doc="infill criterion (see surrogate_mdo.optimizer.infill)")
    beta: float = param(0.0, lo=0.0, hi=10.0, doc="weight of the GP standard deviation in the "
                        "bound mu - beta*sigma (0: predicted mean)")
    unconstrained_picks: int = param(5, lo=0, hi=10_000, doc="picks per batch from a search that ignores "
                                     "the constraints (see optimizer.Infill); 0: every pick feasibility-first")
    explore_picks: int = param(1, lo=0, hi=10_000, doc="picks per batch from a search of the whole box on "
                               "the lower confidence bound (see optimizer.Infill); 0: none")


@dataclass(frozen=True)
class OptimizerSettings:
    algorithm: str = param("surrogate", choices=("surrogate", "nsga2", "lhs"),
                           doc="surrogate-assisted NSGA-II, or a baseline on the true model")
    n_initial: int = param(0, lo=0, hi=100_000, doc="initial Latin hypercube; 0 gives 2(d+1)")
    batch_size: int = param(10, lo=1, hi=10_000, doc="true evaluations per infill cycle (q)")
    pop_size: int = param(100, lo=4, hi=100_000, doc="NSGA-II population (on the surrogates, or "
                                                       "on the true model for algorithm = nsga2)")
    generations: int = param(50, lo=1, hi=100_000, doc="NSGA-II generations per cycle on the surrogates")
    polish_rounds: int = param(60, lo=0, hi=100_000, doc="rounds of the compass search that polishes the "
                               "search's candidates onto the predicted front (0: none)")
    gp: GPSection = section(GPSection)
    trust_region: TrustRegionSection = section(TrustRegionSection)
    infill: InfillSection = section(InfillSection)


# keys of the flat [optimizer] table before the settings were grouped: where each went
MOVED_OPTIMIZER_KEYS = {"gp_restarts": "gp.restarts", "gp_kernel": "gp.kernel", "max_fit_points": "gp.max_fit_points",
                        "trust_radius": "trust_region.radius", "beta": "infill.beta",
                        "unconstrained_picks": "infill.unconstrained_picks"}


def surrogate_algorithm(o: OptimizerSettings):
    """The SurrogateNSGA2 of these settings."""
    from surrogate_mdo.optimizer import GP, Infill, SurrogateNSGA2, TrustRegion
    return SurrogateNSGA2(n_initial=o.n_initial or None, batch_size=o.batch_size, pop_size=o.pop_size,
                          generations=o.generations, polish_rounds=o.polish_rounds,
                          gp=GP(kernel=o.gp.kernel, restarts=o.gp.restarts,
                                max_fit_points=o.gp.max_fit_points, select=o.gp.select,
                                constraint_warp=o.gp.constraint_warp),
                          trust_region=TrustRegion(radius=o.trust_region.radius or None,
                                                   radius_max=o.trust_region.radius_max),
                          infill=Infill(criterion=o.infill.criterion, beta=o.infill.beta,
                                        unconstrained_picks=o.infill.unconstrained_picks,
                                        explore_picks=o.infill.explore_picks))


@dataclass(frozen=True)
class ExecutorSettings:
    kind: str = param("serial", choices=("serial", "process", "dask"))
    workers: int = param(2, lo=1, hi=1024, doc="process-pool or LocalCluster workers")
    scheduler: str = param("", doc="address of an existing Dask scheduler (kind = dask)")


@dataclass(frozen=True)
class _Header:
    name: str = param("study")
    seed: int = param(1, lo=0, hi=2**63 - 1)
    budget: int = param(300, lo=2, hi=10_000_000, doc="true evaluations")
    configuration: str = param("reusable", choices=("reusable", "expendable"))
    mission_file: str = param("", doc="mission TOML, relative to the experiment file")
    design_space_file: str = param("", doc="design-space TOML, relative to the experiment file")
    optimizer: OptimizerSettings = section(OptimizerSettings)
    executor: ExecutorSettings = section(ExecutorSettings)


@dataclass(frozen=True)
class Experiment:
    name: str
    seed: int
    budget: int
    reusable: bool
    mission: Mission
    space: DesignSpace
    optimizer: OptimizerSettings
    executor: ExecutorSettings
    source: str
    mission_path: Path | None = None       # the mission TOML read (None: the shipped one)
    design_space_path: Path | None = None  # the design-space TOML read (None: the shipped one)

    def algorithm(self):
        from surrogate_mdo.optimizer import LHSBaseline, NSGA2Baseline
        o = self.optimizer
        if o.algorithm == "nsga2":
            return NSGA2Baseline(pop_size=o.pop_size, n_offsprings=o.batch_size)
        if o.algorithm == "lhs":
            return LHSBaseline()
        return surrogate_algorithm(o)

    def problem(self):
        from surrogate_mdo.launcher_problem import LauncherProblem
        return LauncherProblem(self.mission, self.space, reusable=self.reusable)

    def executor_spec(self):
        e = self.executor
        if e.kind == "serial":
            return "serial"
        if e.kind == "process":
            from surrogate_mdo.optimizer import ProcessPoolEvaluator
            return ProcessPoolEvaluator(e.workers)
        from surrogate_mdo.optimizer import DaskEvaluator
        return DaskEvaluator(address=e.scheduler) if e.scheduler else DaskEvaluator(n_workers=e.workers)


def experiment_from_mapping(data: Mapping[str, Any], source: str, base_dir: Path) -> Experiment:
    data = dict(data)
    mission_overrides = data.pop("mission", {})
    space_overrides = data.pop("design_space", None)
    optimizer = data.get("optimizer")
    if isinstance(optimizer, Mapping):
        for key, value in optimizer.items():
            if key == "infill" and isinstance(value, str):
                raise InputError(source, "optimizer.infill", "has moved: write criterion = ... under [optimizer.infill]")
            if key in MOVED_OPTIMIZER_KEYS:
                group, name = MOVED_OPTIMIZER_KEYS[key].split(".")
                raise InputError(source, f"optimizer.{key}", f"has moved: write {name} = ... under [optimizer.{group}]")
    header = build(_Header, data, source=source)
    mission_data: dict = {}
    mission_source = source
    mission_path = space_path = None
    if header.mission_file:
        mission_path = (base_dir / header.mission_file).resolve()
        mission_data = read_toml(mission_path)
        mission_source = str(mission_path)
    mission = mission_from_mapping(mission_data, source=mission_source)
    if mission_overrides:
        if not isinstance(mission_overrides, Mapping):
            raise InputError(source, "mission", "expected a table of mission overrides")
        mission = check_mission(build(Mission, mission_overrides, source=source,
                                      prefix="mission.", base=mission), source)
    if header.design_space_file:
        space_path = (base_dir / header.design_space_file).resolve()
    space = load_design_space(space_path, mode=mission.recovery.mode)
    if space_overrides is not None:
        if not isinstance(space_overrides, Mapping):
            raise InputError(source, "design_space", "expected [design_space.variables.NAME] tables")
        space = design_space_from_mapping(space_overrides, source=source, base=space)
    return Experiment(header.name, header.seed, header.budget, header.configuration == "reusable",
                      mission, space, header.optimizer, header.executor, source, mission_path, space_path)


def load_experiment(path: str | Path) -> Experiment:
    path = Path(path)
    return experiment_from_mapping(read_toml(path), str(path), path.resolve().parent)


DEMO_FILE = Path(__file__).resolve().parent / "data" / "demo.toml"
