"""Plots of a study: the Pareto front and the comparisons of fronts; ``choose_highlights`` picks
the designs to show. Parallel coordinates are in parallel.py, what the plots share in
front_style.py, and the hypervolume histories in hypervolume.py (importable from here).

Objective columns hold natural values: payload maximised, the others minimised (``senses``).
Highlights are ``{label: row position in the pareto frame}`` (``iloc`` positions, the same
as the index labels after ``reset_index(drop=True)``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from surrogate_mdo.optimizer.hv import non_dominated  # noqa: E402
from surrogate_mdo.plots.hypervolume import (hypervolume_bands, plot_hypervolume,  # noqa: E402
                                             plot_hypervolume_bands)
from surrogate_mdo.plots import front_style as style  # noqa: E402
from surrogate_mdo.plots.front_style import (OBJECTIVES, SENSES, constant_objectives_note,  # noqa: E402
                                             near_constant)
from surrogate_mdo.plots.vehicle import save_png  # noqa: E402

__all__ = ["choose_highlights", "constant_objectives_note", "front_2d", "hypervolume_bands",
           "near_constant", "plot_front_3d", "plot_front_comparison", "plot_front_projections",
           "plot_hypervolume", "plot_hypervolume_bands", "plot_reuse_comparison"]

# --------------------------------------------------------------------------- highlights

def choose_highlights(pareto: pd.DataFrame, objectives: Sequence[str] = OBJECTIVES,
                      senses: Sequence[str] = SENSES) -> dict[str, int]:
    """Row positions of the best design in the first objective ("max payload"), the best in
    the second ("min cost") and the knee.

    Knee: each objective is turned to minimisation and min-max normalised over the front
    (an objective constant over the front contributes 0); the knee is the design closest,
    in Euclidean distance, to the ideal point (0, ..., 0) of the normalised front. Ties in
    the extremes break on the remaining objectives in order, then on the lowest row; rows
    with a non-finite objective are never chosen. One design: all three labels point to
    it; two: the knee is the one nearer the ideal point (the first on an exact tie)."""
    objectives, senses = list(objectives), list(senses)
    if len(objectives) != len(senses) or any(s not in ("max", "min") for s in senses):
        raise ValueError(f"senses {senses} must be 'max'/'min', one per objective {objectives}")
    F = style.signed(pareto[objectives].to_numpy(float), senses)
    rows = np.flatnonzero(np.all(np.isfinite(F), axis=1))
    if rows.size == 0:
        raise ValueError("no design with finite objectives to highlight")
    F = F[rows]
    chosen = {}
    for k in range(min(2, len(objectives))):
        # np.lexsort sorts by the last key first.
        keys = [rows] + [F[:, j] for j in reversed(range(len(objectives))) if j != k] + [F[:, k]]
        name = style.SHORT_NAMES.get(objectives[k], objectives[k])
        chosen[f"{senses[k]} {name}"] = int(rows[np.lexsort(keys)[0]])
    span = F.max(axis=0) - F.min(axis=0)
    norm = np.where(span > 0, (F - F.min(axis=0)) / np.where(span > 0, span, 1.0), 0.0)
    chosen["knee"] = int(rows[np.argmin(np.linalg.norm(norm, axis=1))])
    return chosen


# --------------------------------------------------------------------------- fronts


def plot_front_3d(pareto: pd.DataFrame, path, objectives: Sequence[str] = OBJECTIVES,
                  all_feasible: pd.DataFrame | None = None,
                  highlight: Mapping[str, int] | None = None) -> Path:
    """3-D scatter of the Pareto designs coloured by the third objective, their shadows on
    the floor of the box, the other feasible designs in light grey, the highlighted designs
    marked and labelled. With two objectives it draws the 2-D front instead."""
    objectives = list(objectives)
    if len(objectives) < 3:
        return plot_front_projections(pareto, path, objectives, all_feasible, highlight)
    ox, oy, oz = objectives[:3]
    fig = plt.figure(figsize=(12.0, 9.5))
    ax = fig.add_subplot(projection="3d")
    ax.computed_zorder = False  # keep the highlights above the cloud
    x, y, z = (pareto[c].to_numpy(float) for c in (ox, oy, oz))
    frames = [pareto] + ([all_feasible] if all_feasible is not None and len(all_feasible) else [])
    z_floor = min(float(np.nanmin(f[oz].to_numpy(float))) for f in frames)
    if all_feasible is not None and len(all_feasible):
        ax.scatter(all_feasible[ox], all_feasible[oy], all_feasible[oz], label="other feasible designs",
                   **style.FEASIBLE_STYLE)
    ax.scatter(x, y, np.full_like(z, z_floor), color="0.35", s=9, alpha=0.5, linewidths=0,
               label="their shadows on the floor")
    vmin, vmax = style.colour_limits(z)
    sc = ax.scatter(x, y, z, c=z, cmap=style.CMAP, vmin=vmin, vmax=vmax, s=36, edgecolors="k",
                    linewidths=0.3, depthshade=False, label=f"Pareto designs ({len(pareto)})")
    for label, row, marker, colour in style.highlight_items(pareto, highlight):
        px, py, pz = (float(pareto.iloc[row][c]) for c in (ox, oy, oz))
        ax.scatter([px], [py], [pz], marker=marker, s=260, color=colour, edgecolors="k",
                   linewidths=0.8, depthshade=False, label=label, zorder=10)
        ax.text(px, py, pz, f"    {label}", fontsize=9, color=colour, fontweight="bold", zorder=11,
                bbox=dict(facecolor="white", edgecolor="none", alpha=0.7, pad=0.5))
    ax.set_xlabel(style.label(ox), labelpad=10)
    ax.set_ylabel(style.label(oy), labelpad=10)
    ax.set_zlabel(style.label(oz), labelpad=10)
    z_top = max(float(np.nanmax(f[oz].to_numpy(float))) for f in frames)
    lo, hi = style.colour_limits(np.array([z_floor, z_top]))
    ax.set_zlim(z_floor if z_top > z_floor and not style.near_constant([z_floor, z_top]) else lo,
                hi + 0.02 * (hi - lo))
    for o, axis in ((ox, ax.xaxis), (oy, ax.yaxis)):
        if style.near_constant(pareto[o].to_numpy(float)):
            getattr(ax, f"set_{axis.axis_name}lim")(*style.colour_limits(pareto[o].to_numpy(float)))
    ax.view_init(elev=24, azim=-55)
    cb = fig.colorbar(sc, ax=ax, shrink=0.6, pad=0.06)
    cb.set_label(style.label(oz))
    style.plain(ax.xaxis, ax.yaxis, ax.zaxis, cb)
    style.note(fig, style.constant_objectives_note(pareto, objectives))
    ax.legend(loc="upper left", fontsize=9)
    ax.set_title(f"Pareto front in 3-D\n({style.sense_note(objectives, style.senses_of(objectives))} "
                 "are better)", fontsize=11)
    fig.tight_layout()
    return save_png(fig, path)


def front_2d(px: np.ndarray, py: np.ndarray, senses: Sequence[str] = ("max", "min")) -> np.ndarray:
    """Positions of the non-dominated designs in the plane (px, py), ordered by px; rows
    with a non-finite value are left out."""
    px, py = np.asarray(px, float), np.asarray(py, float)
    F = style.signed(np.column_stack([px, py]), senses)
    ok = np.flatnonzero(np.all(np.isfinite(F), axis=1))
    idx = ok[non_dominated(F[ok])]
    return idx[np.argsort(px[idx], kind="stable")]


def _staircase(ax, px: np.ndarray, py: np.ndarray, sx: str, sy: str, **style) -> None:
    """The 2-D non-dominated subset of (px, py) as a step line: the boundary of the region
    the subset dominates."""
    order = front_2d(px, py, (sx, sy))
    if len(order) >= 2:
        ax.step(px[order], py[order], where="pre" if sx == "max" else "post", **style)


def _projection(ax, fig, pareto, all_feasible, highlight, ox, oy, oc, sx, sy) -> None:
    if all_feasible is not None and len(all_feasible):
        ax.scatter(all_feasible[ox], all_feasible[oy], label="other feasible designs",
                   zorder=1, **style.FEASIBLE_STYLE)
    px, py = pareto[ox].to_numpy(float), pareto[oy].to_numpy(float)
    if oc is None:
        _staircase(ax, px, py, sx, sy, color="0.3", lw=1.0, zorder=2)
        ax.scatter(px, py, s=34, color="#4c72b0", edgecolors="k", linewidths=0.3, zorder=3,
                   label=f"Pareto designs ({len(pareto)})")
    else:
        c = pareto[oc].to_numpy(float)
        vmin, vmax = style.colour_limits(c)
        sc = ax.scatter(px, py, c=c, cmap=style.CMAP, vmin=vmin, vmax=vmax, s=34, edgecolors="k",
                        linewidths=0.3, zorder=3, label=f"Pareto designs ({len(pareto)})")
        cb = fig.colorbar(sc, ax=ax)
        cb.set_label(style.label(oc))
        style.plain(cb)
    x_all = np.concatenate([px] + ([all_feasible[ox].to_numpy(float)]
                                   if all_feasible is not None and len(all_feasible) else []))
    x_lo, x_hi = style.colour_limits(x_all)
    for label, row, marker, colour in style.highlight_items(pareto, highlight):
        hx, hy = float(pareto.iloc[row][ox]), float(pareto.iloc[row][oy])
        ax.scatter([hx], [hy], marker=marker, s=200, color=colour, edgecolors="k",
                   linewidths=0.8, zorder=5, label=label)
        right = (hx - x_lo) > 0.75 * (x_hi - x_lo)  # near the right edge: label to the left
        ax.annotate(label, (hx, hy), xytext=(-9 if right else 9, 8), textcoords="offset points",
                    ha="right" if right else "left", fontsize=8.5, color=colour,
                    fontweight="bold", zorder=6,
                    bbox=dict(facecolor="white", edgecolor="none", alpha=0.75, pad=0.8))
    for o, values, setter in ((ox, px, ax.set_xlim), (oy, py, ax.set_ylim)):
        if style.near_constant(values):
            setter(*style.colour_limits(values))
    ax.set_xlabel(style.label(ox))
    ax.set_ylabel(style.label(oy))
    style.plain(ax.xaxis, ax.yaxis)
    ax.grid(alpha=0.3)


def _key_panel(ax, source, pareto: pd.DataFrame, objectives: Sequence[str],
               highlight: Mapping[str, int] | None) -> None:
    """The legend of ``source`` and the highlighted designs' objectives, in an empty panel."""
    ax.axis("off")
    handles, labels = source.get_legend_handles_labels()
    ax.legend(handles, labels, loc="upper left", fontsize=9.5, frameon=False)
    rows = [(label, pareto.iloc[row]) for label, row, _, _ in style.highlight_items(pareto, highlight)]
    if rows:
        lines = ["highlighted designs:"] + [
            f"  {label}: " + ", ".join(f"{style.SHORT_NAMES.get(o, o)} {r[o]:.4g}{style.unit(o)}"
                                      for o in objectives)
            for label, r in rows]
        ax.text(0.0, 0.45, "\n".join(lines), transform=ax.transAxes, va="top", fontsize=9.5,
                family="monospace")


def plot_front_projections(pareto: pd.DataFrame, path, objectives: Sequence[str] = OBJECTIVES,
                           all_feasible: pd.DataFrame | None = None,
                           highlight: Mapping[str, int] | None = None) -> Path:
    """The pairwise projections of the front side by side, each coloured by the third
    objective; with two objectives the single projection, the front joined by its staircase."""
    objectives = list(objectives)
    senses = style.senses_of(objectives)
    if len(objectives) == 2:
        fig, ax = plt.subplots(figsize=(9.5, 7.0))
        _projection(ax, fig, pareto, all_feasible, highlight, *objectives, None, *senses)
        ax.legend(fontsize=9)
        ax.set_title(f"Pareto front ({style.sense_note(objectives, senses)} are better)", fontsize=11)
    elif len(objectives) == 3:
        fig, grid = plt.subplots(2, 2, figsize=(13.5, 10.5))
        axes = grid.ravel()
        pairs = ((0, 1, 2), (0, 2, 1), (1, 2, 0))
        for ax, (i, j, k) in zip(axes, pairs):
            _projection(ax, fig, pareto, all_feasible, highlight, objectives[i], objectives[j],
                        objectives[k], senses[i], senses[j])
            ax.set_title(f"{style.SHORT_NAMES.get(objectives[j], objectives[j])} against "
                         f"{style.SHORT_NAMES.get(objectives[i], objectives[i])}, colour: "
                         f"{style.SHORT_NAMES.get(objectives[k], objectives[k])}", fontsize=10)
        _key_panel(axes[3], axes[0], pareto, objectives, highlight)
        fig.suptitle(f"Pareto front, pairwise projections ({style.sense_note(objectives, senses)} "
                     "are better)", fontsize=11.5)
    else:
        raise ValueError(f"front projections need 2 or 3 objectives, got {objectives}")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    style.note(fig, style.constant_objectives_note(pareto, objectives))
    return save_png(fig, path)


FRONT_STYLES = (("#4c72b0", "o"), ("#dd8452", "s"), ("#55a868", "^"), ("#c44e52", "D"))


def plot_front_comparison(fronts: Mapping[str, pd.DataFrame], path, title: str) -> Path:
    """Cost per launch against payload for several configurations: every Pareto design as a
    dot, and each configuration's payload-cost non-dominated subset as a staircase (for a
    reusable front, the 3-objective Pareto designs that stay non-dominated once touchdown
    speed is ignored)."""
    fig, ax = plt.subplots(figsize=(10.0, 7.0))
    ox, oy = "payload_kg", "cost_per_launch_musd"
    for (name, frame), (colour, marker) in zip(fronts.items(), FRONT_STYLES):
        if frame is None or len(frame) == 0:
            continue
        px, py = frame[ox].to_numpy(float), frame[oy].to_numpy(float)
        ax.scatter(px, py, s=30, color=colour, marker=marker, alpha=0.75, edgecolors="k",
                   linewidths=0.3, label=f"{name}: Pareto designs ({len(frame)})", zorder=3)
        _staircase(ax, px, py, "max", "min", color=colour, lw=1.8, zorder=2,
                   label=f"{name}: payload-cost front")
    ax.set_xlabel(style.label(ox))
    ax.set_ylabel(style.label(oy))
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:   # a tiny study may have no feasible front yet
        ax.legend(fontsize=9)
    ax.set_title(title, fontsize=11)
    fig.tight_layout()
    return save_png(fig, path)


def plot_reuse_comparison(reusable: pd.DataFrame, expendable: pd.DataFrame, path) -> Path:
    """Cost per launch against payload, reusable and expendable fronts (plot_front_comparison)."""
    return plot_front_comparison({"reusable first stage": reusable, "expendable": expendable}, path,
                                 "Reusable against expendable: cost per launch against payload "
                                 "(lower right is better)")
