"""What the study plots share: the objectives' names, units and senses, the colours and
markers of highlighted designs, and the rules for a nearly constant objective (drawn at its value
and named in a note, not stretched over an axis)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from matplotlib.ticker import ScalarFormatter

OBJECTIVES = ("payload_kg", "cost_per_launch_musd", "touchdown_speed_mps")
SENSES = ("max", "min", "min")
OBJECTIVE_LABELS = {"payload_kg": "payload to orbit [kg]",
                    "cost_per_launch_musd": "cost per launch [M$]",
                    "touchdown_speed_mps": "touchdown speed [m/s]"}
SHORT_NAMES = {"payload_kg": "payload", "cost_per_launch_musd": "cost",
               "touchdown_speed_mps": "touchdown speed"}
CMAP = "viridis"
HIGHLIGHT_MARKERS = ("*", "P", "D", "X", "s", "^")
HIGHLIGHT_COLOURS = ("#d62728", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")
FEASIBLE_STYLE = dict(color="0.6", s=10, alpha=0.5, linewidths=0)
# an objective that varies by less than this share of its value over a front is "nearly
# constant": drawn at its value, not stretched over the axis, and said so on the plot
NEAR_CONSTANT_SHARE = 1e-3


def label(name: str) -> str:
    return OBJECTIVE_LABELS.get(name, name)


def unit(name: str) -> str:
    text = label(name)
    return " " + text[text.index("[") + 1:text.rindex("]")] if "[" in text else ""


def signed(F: np.ndarray, senses: Sequence[str]) -> np.ndarray:
    """Objectives turned to minimisation."""
    sign = np.array([-1.0 if s == "max" else 1.0 for s in senses])
    return F * sign


def highlight_items(pareto: pd.DataFrame, highlight: Mapping[str, int] | None):
    """(label, row, marker, colour) per highlighted design; labels that point to the same
    row are joined ("max payload = knee") so that their texts do not overlap."""
    rows: dict[int, list[str]] = {}
    for name, row in (highlight or {}).items():
        rows.setdefault(int(row), []).append(name)
    return [(" = ".join(labels), row, HIGHLIGHT_MARKERS[i % len(HIGHLIGHT_MARKERS)],
             HIGHLIGHT_COLOURS[i % len(HIGHLIGHT_COLOURS)])
            for i, (row, labels) in enumerate(rows.items())]


def near_constant(values) -> bool:
    """True when the finite values vary by at most NEAR_CONSTANT_SHARE of their size."""
    values = np.asarray(values, float)
    finite = values[np.isfinite(values)]
    if finite.size < 2:
        return False
    scale = max(abs(float(np.median(finite))), 1e-12)
    return float(finite.max() - finite.min()) <= NEAR_CONSTANT_SHARE * scale


def colour_limits(values: np.ndarray) -> tuple[float, float]:
    """The range to draw ``values`` over; a nearly constant set is drawn at its value with
    5 % of it either side, so that numerical noise is not stretched over the axis."""
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return 0.0, 1.0
    lo, hi = float(finite.min()), float(finite.max())
    if hi <= lo or near_constant(finite):
        mid = 0.5 * (lo + hi)
        pad = max(abs(mid) * 0.05, 1e-9)
        return mid - pad, mid + pad
    return lo, hi


def plain(*axes) -> None:
    """No offset on these axes or colour bars: a tick reads its own value (an offset such as
    '1e-9 + 5e-1' makes noise look like a spread)."""
    for axis in axes:
        target = axis.ax.yaxis if hasattr(axis, "ax") else axis   # a colour bar: its long axis
        target.set_major_formatter(ScalarFormatter(useOffset=False))


def constant_objectives_note(frame: pd.DataFrame, objectives: Sequence[str]) -> str:
    """A line naming each objective that is nearly constant on ``frame``, with its value and
    spread; empty when none is."""
    parts = []
    for o in objectives:
        if o not in frame:
            continue
        v = frame[o].to_numpy(float)
        if near_constant(v):
            v = v[np.isfinite(v)]
            parts.append(f"{SHORT_NAMES.get(o, o)} is nearly constant on the front: "
                         f"{np.median(v):.4g}{unit(o)} (spread {np.ptp(v):.2g}{unit(o)})")
    return "; ".join(parts)


def note(fig, text: str) -> None:
    if text:
        fig.text(0.5, 0.005, text, ha="center", va="bottom", fontsize=9.5, color="#b22222")


def senses_of(objectives: Sequence[str]) -> tuple[str, ...]:
    """The known objectives' senses; an unknown one: the first maximised, the rest minimised."""
    return tuple(SENSES[OBJECTIVES.index(o)] if o in OBJECTIVES else ("max" if i == 0 else "min")
                 for i, o in enumerate(objectives))


def sense_note(objectives: Sequence[str], senses: Sequence[str]) -> str:
    return ", ".join(f"{SHORT_NAMES.get(o, o)} {'↑' if s == 'max' else '↓'}"
                     for o, s in zip(objectives, senses))
