"""Plots of one sized launcher: its mass breakdown, and the labels, colours and file writing that
its side view (``side_view``) shares.

    plot_mass_breakdown(launcher, path, title="") -> Path
    lift_off_blocks(launcher) -> the lift-off mass by block, as drawn
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from surrogate_mdo.vehicle.launcher import Component, Launcher  # noqa: E402

DPI = 110

COMPONENT_LABELS = {
    "oxidiser_tank": "oxidiser (LOX) tank",
    "fuel_tank": "fuel (CH4) tank",
    "turbopumps": "turbopumps",
    "engines": "thrust chambers + nozzles",
    "additional_components": "additional components",
    "dry_mass_margin": "dry-mass margin",
    "grid_fins": "grid fins",
    "rcs": "RCS (N2 cold gas)",
    "interstage": "interstage",
    "landing_legs": "landing legs",
    "heat_shield": "heat shield",
    "payload_adapter": "payload adapter",
    "veb": "VEB (avionics, power)",
    "fairing": "fairing",
}

STAGE_COLOURS = {"stage1": "#4c72b0", "stage2": "#55a868", "upper": "#8c8c8c"}
RECOVERY_COLOUR = "#c44e52"
PROPELLANT_COLOURS = {"ascent": "#a6c8e8", "entry": "#f2b880", "landing": "#e58b6a"}
PAYLOAD_COLOUR = "#e6c229"


def component_label(name: str) -> str:
    return COMPONENT_LABELS.get(name, name.replace("_", " "))


def save_png(fig, path) -> Path:
    """Write ``fig`` at the plots' DPI (making the folder) and close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


# --------------------------------------------------------------------------- mass breakdown

def lift_off_blocks(launcher: Launcher) -> list[tuple[str, list[tuple[str, float, str]]]]:
    """The lift-off mass by block, as drawn: [(block, [(segment, mass_kg, colour)])]; the
    segments add up to the GLOM."""
    s1, s2, up = launcher.stage1, launcher.stage2, launcher.upper
    stage1 = [("stage 1 dry", s1.dry_mass_kg, STAGE_COLOURS["stage1"]),
              ("ascent propellant", s1.ascent_propellant_kg, PROPELLANT_COLOURS["ascent"])]
    if s1.entry_burn_propellant_kg > 0.0:
        stage1.append(("entry-burn propellant", s1.entry_burn_propellant_kg,
                       PROPELLANT_COLOURS["entry"]))
    if s1.landing_burn_propellant_kg > 0.0:
        stage1.append(("landing-burn propellant", s1.landing_burn_propellant_kg,
                       PROPELLANT_COLOURS["landing"]))
    # Any propellant not in the allotments (there should be none) stays visible.
    rest = s1.propellant_mass_kg - sum(m for _, m, _ in stage1[1:])
    if rest > 1e-6 * s1.propellant_mass_kg:
        stage1.append(("other propellant", rest, "#cccccc"))
    return [
        ("stage 1", stage1),
        ("stage 2", [("stage 2 dry", s2.dry_mass_kg, STAGE_COLOURS["stage2"]),
                     ("ascent propellant", s2.propellant_mass_kg, PROPELLANT_COLOURS["ascent"])]),
        ("upper structure\n+ payload", [("adapter, VEB, fairing", up.mass_kg, STAGE_COLOURS["upper"]),
                                        ("payload", up.payload_mass_kg, PAYLOAD_COLOUR)]),
    ]


def _draw_lift_off(ax, launcher: Launcher) -> None:
    rows = lift_off_blocks(launcher)
    total = launcher.glom_kg
    seen: set[str] = set()
    for i, (name, segments) in enumerate(rows):
        left = 0.0
        for seg, mass, colour in segments:
            label = seg if seg not in seen else None
            seen.add(seg)
            ax.barh(i, mass, left=left, color=colour, edgecolor="white", height=0.6, label=label)
            if mass > 0.07 * total:
                ax.text(left + mass / 2, i, f"{mass:,.0f}", ha="center", va="center", fontsize=8)
            left += mass
        ax.text(left + 0.01 * total, i, f"{left:,.0f} kg\n({left / total:.1%})", va="center",
                fontsize=9)
    s1 = launcher.stage1
    if s1.entry_burn_propellant_kg + s1.landing_burn_propellant_kg > 0.0:
        ax.text(0.0, 0.42, f"stage-1 propellant {s1.propellant_mass_kg:,.0f} kg: ascent "
                f"{s1.ascent_propellant_kg:,.0f}, entry burn {s1.entry_burn_propellant_kg:,.0f}, "
                f"landing burn {s1.landing_burn_propellant_kg:,.0f} kg", va="top", fontsize=8)
    ax.set_yticks(range(len(rows)), [r[0] for r in rows])
    ax.invert_yaxis()
    ax.set_xlim(0, 1.3 * max(sum(m for _, m, _ in segs) for _, segs in rows))
    ax.set_xlabel("mass [kg]")
    ax.set_title(f"lift-off mass (GLOM) {total:,.0f} kg")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(axis="x", alpha=0.3)


def _draw_dry_breakdown(ax, launcher: Launcher) -> None:
    recovery = {c.name for c in launcher.recovery_systems}
    groups: list[tuple[str, str, tuple[Component, ...], float]] = []
    for stage in launcher.stages:
        head = (f"{stage.name.replace('stage', 'stage ')}: dry {stage.dry_mass_kg:,.0f} kg, "
                f"propellant {stage.propellant_mass_kg:,.0f} kg, "
                f"inert ratio {stage.inert_ratio:.3f}")
        groups.append((head, stage.name, stage.components, stage.dry_mass_kg))
    up = launcher.upper
    groups.append((f"upper structure: {up.mass_kg:,.0f} kg (payload {up.payload_mass_kg:,.0f} kg "
                   "not shown)", "upper", up.components, up.mass_kg))
    y = 0.0
    ticks, labels = [], []
    largest = max(c.mass_kg for _, _, comps, _ in groups for c in comps)
    for head, key, comps, total in groups:
        ax.text(0, y - 0.1, head, fontsize=9.5, fontweight="bold", va="bottom")
        y += 0.9
        for c in comps:
            is_rec = key == "stage1" and c.name in recovery
            ax.barh(y, c.mass_kg, height=0.7, color=RECOVERY_COLOUR if is_rec else STAGE_COLOURS[key],
                    hatch="//" if is_rec else None, edgecolor="white")
            share = c.mass_kg / total if total > 0 else float("nan")
            ax.text(c.mass_kg + 0.01 * largest, y, f"{c.mass_kg:,.1f} kg ({share:.0%})", va="center",
                    fontsize=8)
            ticks.append(y)
            # The sizing books an expendable stage 1's plain interstage here.
            extra = " (incl. interstage)" if (key == "stage1" and not launcher.reusable
                                               and c.name == "additional_components") else ""
            labels.append(component_label(c.name) + extra)
            y += 1.0
        y += 0.6
    ax.set_yticks(ticks, labels, fontsize=8.5)
    ax.set_ylim(y - 0.4, -1.0)
    ax.set_xlim(0, 1.25 * largest)
    ax.set_xlabel("dry mass [kg]")
    ax.grid(axis="x", alpha=0.3)
    handles = [Rectangle((0, 0), 1, 1, color=STAGE_COLOURS[k]) for k in ("stage1", "stage2", "upper")]
    names = ["stage 1", "stage 2", "upper structure"]
    if recovery:
        handles.append(Rectangle((0, 0), 1, 1, facecolor=RECOVERY_COLOUR, hatch="//",
                                 edgecolor="white"))
        rec_kg = sum(c.mass_kg for c in launcher.recovery_systems)
        names.append(f"stage-1 recovery systems ({rec_kg:,.0f} kg, "
                     f"{rec_kg / launcher.stage1.dry_mass_kg:.0%} of its dry mass)")
    ax.legend(handles, names, loc="lower right", fontsize=8)
    ax.set_title("dry-mass breakdown (share of the block's dry mass)")


def plot_mass_breakdown(launcher: Launcher, path, title: str = "") -> Path:
    """Two panels: the lift-off mass by block (stage dry mass, propellant allotments, upper
    structure, payload) and the dry-mass breakdown component by component, the stage-1
    recovery systems (grid fins, RCS, interstage, legs, heat shield) hatched in red.
    Totals annotated: GLOM, each stage's dry and propellant mass and inert ratio."""
    fig, axes = plt.subplots(1, 2, figsize=(14.5, 8.0), width_ratios=[1.0, 1.35])
    _draw_lift_off(axes[0], launcher)
    _draw_dry_breakdown(axes[1], launcher)
    config = "reusable first stage" if launcher.reusable else "expendable"
    dry = launcher.stage1.dry_mass_kg + launcher.stage2.dry_mass_kg + launcher.upper.mass_kg
    head = f"{title}\n" if title else ""
    fig.suptitle(f"{head}Mass breakdown ({config}): GLOM {launcher.glom_kg:,.0f} kg, "
                 f"dry mass {dry:,.0f} kg (stages + upper structure), "
                 f"payload {launcher.upper.payload_mass_kg:,.0f} kg", fontsize=11.5)
    fig.tight_layout()
    return save_png(fig, path)
