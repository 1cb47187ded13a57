"""All the plots of one run directory.

    front_3d.png, front_projections.png, hypervolume.png, surrogate_accuracy.png, parallel_coordinates.png
    designs/<max_payload|min_cost|knee>/{ascent,recovery,mass_breakdown,side_view}.png
"""

from __future__ import annotations

from pathlib import Path

from surrogate_mdo.plots import study as sp
from surrogate_mdo.plots.parallel import plot_parallel_coordinates
from surrogate_mdo.plots import vehicle as vp
from surrogate_mdo.plots.flight import mission_limits, plot_flight
from surrogate_mdo.plots.side_view import plot_side_view
from surrogate_mdo.plots.surrogates import plot_surrogate_accuracy

HIGHLIGHT_DIRS = {"max payload": "max_payload", "min cost": "min_cost", "knee": "knee"}


def _same_record(new: dict, archived) -> bool:
    import json
    return json.dumps(new, sort_keys=True) == json.dumps(archived, sort_keys=True)


def write_plots(run_dir: str | Path, note=None) -> list[Path]:
    """Every plot of a run, drawn from its archive. The flight and vehicle plots of the highlighted
    designs need their trajectories, which are not archived: those designs are evaluated again, and
    drawn only if the new evaluation gives exactly the archived record (``note`` says which not)."""
    from surrogate_mdo.study import frame, run_result

    run_dir = Path(run_dir)
    exp, result = run_result(run_dir)
    problem = exp.problem()
    evaluations, history = frame(exp, result), result.history
    objectives = tuple(o.name for o in problem.objectives)
    feasible = evaluations[evaluations["feasible"]]
    pareto = evaluations[evaluations["pareto"]].reset_index(drop=True)
    paths = [sp.plot_hypervolume(history, run_dir / "hypervolume.png")]
    if "hyperparameters" in history:
        labels = list(objectives) + list(problem.constraints)
        paths.append(plot_surrogate_accuracy(history, run_dir / "surrogate_accuracy.png", labels, len(objectives)))
    if pareto.empty:
        return paths
    senses = ("max",) + ("min",) * (len(objectives) - 1)
    highlight = sp.choose_highlights(pareto, objectives=objectives, senses=senses)
    if len(objectives) == 3:
        paths.append(sp.plot_front_3d(pareto, run_dir / "front_3d.png", objectives=objectives,
                                      all_feasible=feasible, highlight=highlight))
    paths.append(sp.plot_front_projections(pareto, run_dir / "front_projections.png",
                                           objectives=objectives, all_feasible=feasible,
                                           highlight=highlight))
    bounds = {n: (float(problem.xl[i]), float(problem.xu[i])) for i, n in enumerate(problem.variables)}
    units = {v.name: v.unit for v in exp.space.variables}
    paths.append(plot_parallel_coordinates(pareto, list(problem.variables),
                                           run_dir / "parallel_coordinates.png",
                                           bounds=bounds, units=units, highlight=highlight))
    archived = evaluations[evaluations["pareto"]].index
    for label, row in highlight.items():
        x = pareto.loc[row, list(problem.variables)].to_numpy(float)
        e = problem.evaluate_design(x, histories=True)
        if not e.ok or not _same_record(e.record(), result.records[archived[row]]):
            if note is not None:
                note(f"{label}: not drawn, its evaluation now differs from the archived one "
                     "(the model's code changed since the run)")
            continue
        out = run_dir / "designs" / HIGHLIGHT_DIRS.get(label, label.replace(" ", "_"))
        title = f"{label}: payload {e.payload_kg:.0f} kg, cost {e.cost_per_launch_musd:.2f} M$"
        paths += plot_flight(e.flight, out, f"[{label}] ", *mission_limits(exp.mission))
        paths.append(vp.plot_mass_breakdown(e.launcher, out / "mass_breakdown.png", title=title))
        paths.append(plot_side_view(e.launcher, out / "side_view.png", title=title,
                                    assumptions=exp.mission.assumptions.sizing))
    return paths
