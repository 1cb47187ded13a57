"""Parallel coordinates of a study's Pareto designs: one axis per design variable, scaled to
its bounds."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from surrogate_mdo.plots import front_style as style  # noqa: E402
from surrogate_mdo.plots.vehicle import save_png  # noqa: E402

UNIT_SUFFIXES = {"m": "_m", "kg": "_kg", "pa": "_pa", "s": "_s", "deg": "_deg", "m/s": "_mps"}


def _axis_label(name: str, unit: str | None) -> str:
    if unit is None:
        return name.replace("_", " ")
    suffix = UNIT_SUFFIXES.get(unit.lower())
    base = name[:-len(suffix)] if suffix and name.endswith(suffix) else name
    return f"{base.replace('_', ' ')} [{unit}]"


def _fmt(v: float) -> str:
    return f"{v:.3g}".replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


def plot_parallel_coordinates(pareto: pd.DataFrame, variables: Sequence[str], path,
                              bounds: Mapping[str, tuple[float, float]] | None = None,
                              colour_by: str = "cost_per_launch_musd",
                              units: Mapping[str, str] | None = None,
                              highlight: Mapping[str, int] | None = None) -> Path:
    """One line per Pareto design across one vertical axis per variable, each axis scaled
    from its lower bound (bottom) to its upper bound (top), both written at the axis ends;
    without bounds, the range of the data. Lines coloured by ``colour_by`` (colour bar),
    highlighted designs drawn thick and labelled."""
    variables = list(variables)
    bounds = dict(bounds or {})
    units = dict(units or {})
    X = pareto[variables].to_numpy(float) if len(variables) else np.zeros((len(pareto), 0))
    lo, hi = np.empty(len(variables)), np.empty(len(variables))
    for j, v in enumerate(variables):
        if v in bounds:
            lo[j], hi[j] = bounds[v]
        else:
            lo[j], hi[j] = style.colour_limits(X[:, j])
    span = np.where(hi > lo, hi - lo, 1.0)
    Y = (X - lo) / span
    fig, ax = plt.subplots(figsize=(max(10.0, min(0.8 * len(variables) + 2.5, 14.5)), 7.5))
    xs = np.arange(len(variables))
    coloured = colour_by in pareto.columns
    if coloured:
        c = pareto[colour_by].to_numpy(float)
        vmin, vmax = style.colour_limits(c)
        norm = plt.Normalize(vmin, vmax)
        cmap = plt.get_cmap(style.CMAP)
        order = np.argsort(-np.nan_to_num(c, nan=vmax))  # best (lowest) drawn last, on top
    else:
        order = np.arange(len(pareto))
    for i in order:
        colour = cmap(norm(c[i])) if coloured and np.isfinite(c[i]) else "#4c72b0"
        ax.plot(xs, Y[i], color=colour, lw=1.1, alpha=0.8)
    handles = []
    for label, row, marker, colour in style.highlight_items(pareto, highlight):
        ax.plot(xs, Y[row], color=colour, lw=3.0, marker=marker, ms=9, mec="k", zorder=5)
        handles.append(Line2D([], [], color=colour, lw=3.0, marker=marker, ms=9, mec="k",
                              label=label))
    for j in xs:
        ax.axvline(j, color="0.25", lw=0.8, zorder=0)
        box = dict(facecolor="white", edgecolor="none", alpha=0.85, pad=0.6)
        ax.text(j, -0.045, _fmt(lo[j]), ha="center", va="top", fontsize=7.5, bbox=box)
        ax.text(j, 1.045, _fmt(hi[j]), ha="center", va="bottom", fontsize=7.5, bbox=box)
    ax.set_xticks(xs, [_axis_label(v, units.get(v)) for v in variables], rotation=35,
                  ha="right", fontsize=8.5)
    ax.set_xlim(-0.4, max(len(variables) - 0.6, 0.4))
    ax.set_ylim(-0.12, 1.12)
    ax.set_yticks([0, 0.5, 1], ["lower\nbound", "mid", "upper\nbound"])
    ax.set_ylabel("position within the variable's bounds [-]")
    if coloured:
        sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
        cb = fig.colorbar(sm, ax=ax, pad=0.02)
        cb.set_label(style.label(colour_by))
        style.plain(cb)
    if handles:
        ax.legend(handles=handles, fontsize=8.5, loc="lower center", bbox_to_anchor=(0.5, 1.0),
                  ncol=len(handles), frameon=False)
    span_note = "the given bounds" if bounds else "the range of the designs"
    ax.set_title(f"Parallel coordinates of the Pareto designs ({len(pareto)}); each axis spans "
                 f"{span_note}, written at its ends", fontsize=11,
                 pad=28 if handles else 6)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    style.note(fig, style.constant_objectives_note(pareto, [colour_by]))
    return save_png(fig, path)
