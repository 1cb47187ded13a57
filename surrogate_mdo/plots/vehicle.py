"""Plots of one sized launcher: its mass breakdown and a side view drawn to scale.

    plot_mass_breakdown(launcher, path, title="") -> Path
    plot_side_view(launcher, path, title="", assumptions=None) -> Path
    side_view_geometry(launcher, assumptions=None) -> SideView   (the drawing's numbers)
    lift_off_blocks(launcher) -> the lift-off mass by block, as drawn
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Polygon, Rectangle  # noqa: E402

from surrogate_mdo.assumptions.sizing import SizingAssumptions  # noqa: E402
from surrogate_mdo.vehicle.launcher import Component, Launcher, Stage  # noqa: E402
from surrogate_mdo.vehicle.components import ThrustChamber, size_thrust_chamber  # noqa: E402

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


def _label(name: str) -> str:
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
            labels.append(_label(c.name) + extra)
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


# --------------------------------------------------------------------------- side view geometry

@dataclass(frozen=True)
class Part:
    """One drawn item: z from the stage-1 nozzle exit plane upwards, r from the axis (m)."""
    name: str
    stage: str                   # "stage1", "stage2", "upper"
    kind: str                    # "section", "tank", "engine", "legs", "fins", "shield", "adapter"
    z0_m: float
    z1_m: float
    radius_m: float
    shape: str = ""              # tanks: "sphere" / "cylinder"


@dataclass(frozen=True)
class EngineOutline:
    """One thrust chamber, exit plane at z0_m, axis at x_m; depth_m orders the drawing."""
    stage: str
    x_m: float
    depth_m: float
    z0_m: float
    chamber: ThrustChamber
    head_length_m: float


@dataclass(frozen=True)
class SideView:
    diameter_m: float
    length_m: float
    stage_z_m: dict[str, tuple[float, float]]  # stage1 / stage2 / upper: (bottom, top)
    parts: tuple[Part, ...]
    engines: tuple[EngineOutline, ...]
    nose_profile: tuple[tuple[float, float], ...]  # (z, r) of the fairing from its cylinder top
    length_margin: dict[str, float]            # stage -> margin inferred from the lengths
    notes: tuple[str, ...]


def _chamber(stage: Stage, assumptions: SizingAssumptions) -> ThrustChamber:
    e = stage.engine
    return size_thrust_chamber(e.throat_area_m2, e.exit_area_m2 / e.throat_area_m2,
                               float(e.performance.chamber_pressure_pa), assumptions.engine)


def _lengths(components) -> dict[str, float]:
    return {c.name: c.length_m for c in components if c.length_m is not None}


def _stack(names_lengths, z0: float, available: float, stage: str, radius: float,
           tank_radius: float) -> tuple[list[Part], float]:
    """Sections bottom-up, each stretched by the same factor so they fill ``available``
    (the stage's length margin), the component drawn at its own length, centred in its
    section; returns the parts and the margin."""
    total = sum(length for _, length in names_lengths)
    margin = available / total - 1.0 if total > 0 else 0.0
    stretch = max(1.0 + margin, 0.0)
    parts, z = [], z0
    for name, length in names_lengths:
        section = length * stretch
        drawn = min(length, section)
        lo = z + (section - drawn) / 2.0 if name != "engines" else z
        if name.endswith("tank"):
            sphere = drawn <= 2.0 * tank_radius * (1.0 + 1e-9)
            parts.append(Part(name, stage, "tank", lo, lo + drawn,
                              drawn / 2.0 if sphere else tank_radius,
                              "sphere" if sphere else "cylinder"))
        parts.append(Part(name + "_section", stage, "section", z, z + section, radius))
        z += section
    return parts, margin


def _engine_positions(count: int, body_radius: float, exit_radius: float) -> list[tuple[float, float]]:
    """(x, depth) of each engine in the side view: one on the axis, 2-4 on a ring, 5 and more
    as one on the axis plus a ring; the ring as far out as the base allows. Illustrative: the
    sizing fixes the number and size of the engines, not their layout."""
    if count == 1:
        return [(0.0, 0.0)]
    centre = count >= 5
    ring = count - 1 if centre else count
    ring_radius = max(body_radius - 1.05 * exit_radius, 0.0)
    positions = [(0.0, 0.0)] if centre else []
    for k in range(ring):
        # Offset so that no two engines hide each other in the side view.
        theta = 2.0 * math.pi * k / ring + math.pi / (2.0 * ring)
        positions.append((ring_radius * math.cos(theta), ring_radius * math.sin(theta)))
    return positions


def _nose_profile(radius: float, nose_length: float, profile: str, bluntness: float,
                  n: int = 60) -> list[tuple[float, float]]:
    """(z, r) from the nose base to its tip: tangent ogive or cone down to a hemispherical tip
    of ``bluntness`` x radius, as in the fairing sizing."""
    tip = min(bluntness * radius, nose_length)
    truncated = nose_length - tip
    drop = radius - tip
    points = []
    for i in range(n + 1):
        z = truncated * i / n
        if profile == "cone" or drop <= 0.0:
            r = radius - drop * (z / truncated if truncated > 0 else 1.0)
        else:
            rho = (truncated ** 2 + drop ** 2) / (2.0 * drop)
            r = math.sqrt(max(rho ** 2 - z ** 2, 0.0)) - (rho - radius)
        points.append((z, r))
    for i in range(1, n // 3 + 1):
        a = 0.5 * math.pi * i / (n // 3)
        points.append((truncated + tip * math.sin(a), tip * math.cos(a)))
    return points


def side_view_geometry(launcher: Launcher, assumptions: SizingAssumptions | None = None) -> SideView:
    """The side view's numbers. Lengths of tanks, engines, interstage, legs, grid fins, heat
    shield, adapter and fairing are the sizing's component lengths; each stage's length margin
    is inferred from its length and spread evenly over its sections. What the Launcher does
    not carry comes from ``assumptions`` (default: the package defaults; pass
    ``mission.assumptions.sizing`` for a mission that overrides them): the thrust-chamber
    outline (re-sized from each engine's throat and exit areas), the stage-2 nozzle length
    that reaches into the interstage, the tank radius (launcher radius minus the radial
    clearance), the nose profile and bluntness."""
    a = assumptions if assumptions is not None else SizingAssumptions()
    s1, s2, up = launcher.stage1, launcher.stage2, launcher.upper
    radius = launcher.diameter_m / 2.0
    tank_radius = max(radius - a.tanks.radial_clearance_m, 1e-6)
    notes: list[str] = []
    ch1, ch2 = _chamber(s1, a), _chamber(s2, a)
    l1, l2 = _lengths(s1.components), _lengths(s2.components)
    for stage, ch, lengths in ((s1, ch1, l1), (s2, ch2, l2)):
        if "engines" in lengths and abs(ch.length_m - lengths["engines"]) > 1e-6 * ch.length_m:
            notes.append(f"{stage.name} engine outline re-sized with other assumptions than the "
                         "launcher's (length differs)")
    nozzle2 = ch2.nozzle_length_m
    interstage = l1.get("interstage", nozzle2)
    L1, L2 = s1.length_m, s2.length_m

    order1 = [(n, l1[n]) for n in ("engines", "fuel_tank", "oxidiser_tank") if n in l1]
    parts1, m1 = _stack(order1, 0.0, L1 - interstage, "stage1", radius, tank_radius)
    parts = parts1 + [Part("interstage", "stage1", "section", L1 - interstage, L1, radius)]
    # Stage 2's nozzle hangs below its own length into the interstage.
    core2 = [("engines", l2.get("engines", ch2.length_m) - nozzle2)] + \
        [(n, l2[n]) for n in ("fuel_tank", "oxidiser_tank") if n in l2]
    parts2, m2 = _stack(core2, L1, L2, "stage2", radius, tank_radius)
    parts += parts2
    margins = {"stage1": m1, "stage2": m2}
    for stage, m in margins.items():
        if m < -1e-9:
            notes.append(f"{stage}: components longer than the stage, drawn compressed")

    rec = _lengths(launcher.recovery_systems)
    leg_w, fin_w = 0.05 * launcher.diameter_m, 0.04 * launcher.diameter_m
    if "landing_legs" in rec:
        parts.append(Part("landing_legs", "stage1", "legs", 0.0, rec["landing_legs"], radius + leg_w))
    if "grid_fins" in rec:
        top = L1 - 0.05 * interstage
        parts.append(Part("grid_fins", "stage1", "fins", top - rec["grid_fins"], top,
                          radius + fin_w))
    if "heat_shield" in rec:
        parts.append(Part("heat_shield", "stage1", "shield", 0.0, rec["heat_shield"], radius))

    z_up = L1 + L2
    upper_lengths = _lengths(up.components)
    if "payload_adapter" in upper_lengths:
        parts.append(Part("payload_adapter", "upper", "adapter", z_up,
                          z_up + upper_lengths["payload_adapter"], 0.35 * radius))
    cylinder = up.fairing_length_m - up.fairing_nose_length_m
    parts.append(Part("fairing_cylinder", "upper", "section", z_up, z_up + cylinder, radius))
    nose = [(z_up + cylinder + z, r) for z, r in _nose_profile(
        radius, up.fairing_nose_length_m, a.upper.fairing_profile, a.upper.fairing_bluntness)]

    engines = []
    for stage, ch, z0, head_factor in ((s1, ch1, 0.0, a.engine.head_length_factor),
                                       (s2, ch2, L1 - nozzle2, a.engine.head_length_factor)):
        for x, depth in _engine_positions(stage.engine.count, radius, ch.exit_radius_m):
            engines.append(EngineOutline(stage.name, x, depth, z0, ch,
                                         head_factor * 2.0 * ch.chamber_radius_m))
    stage_z = {"stage1": (0.0, L1), "stage2": (L1, L1 + L2), "upper": (z_up, z_up + up.length_m)}
    return SideView(launcher.diameter_m, launcher.length_m, stage_z, tuple(parts), tuple(engines),
                    tuple(nose), margins, tuple(notes))


# --------------------------------------------------------------------------- side view drawing

def _engine_polygon(e: EngineOutline) -> list[tuple[float, float]]:
    c = e.chamber
    zt = e.z0_m + c.nozzle_length_m                    # throat
    zc = zt + c.convergent_length_m                    # chamber bottom
    zh = zc + c.chamber_length_m                       # chamber top
    ztop = zh + e.head_length_m
    rt, rc, re = c.throat_radius_m, c.chamber_radius_m, c.exit_radius_m
    half = [(re, e.z0_m), (rt, zt), (rc, zc), (rc, zh), (0.8 * rc, zh), (0.8 * rc, ztop)]
    right = [(e.x_m + r, z) for r, z in half]
    left = [(e.x_m - r, z) for r, z in reversed(half)]
    return right + left


def _draw_vehicle(ax, g: SideView) -> None:
    R = g.diameter_m / 2.0
    body_colour = {"stage1": "#dfe7f3", "stage2": "#e2efe5", "upper": "#eeeeee"}
    for p in g.parts:
        if p.kind == "section":
            ax.add_patch(Rectangle((-R, p.z0_m), 2 * R, p.z1_m - p.z0_m,
                                   facecolor=body_colour[p.stage], edgecolor="0.35", lw=0.8,
                                   zorder=1))
    for p in g.parts:
        if p.kind != "tank":
            continue
        colour = "#7fa7d6" if p.name == "oxidiser_tank" else "#b9a0d0"
        if p.shape == "sphere":
            ax.add_patch(Circle((0.0, (p.z0_m + p.z1_m) / 2), p.radius_m, facecolor=colour,
                                edgecolor="0.2", lw=0.8, zorder=2))
        else:
            ax.add_patch(FancyBboxPatch((-p.radius_m, p.z0_m), 2 * p.radius_m, p.z1_m - p.z0_m,
                                        boxstyle=f"round,pad=0,rounding_size={p.radius_m}",
                                        mutation_aspect=1.0, facecolor=colour, edgecolor="0.2",
                                        lw=0.8, zorder=2))
    for e in sorted(g.engines, key=lambda e: -e.depth_m):
        front = e.depth_m <= 1e-9
        ax.add_patch(Polygon(_engine_polygon(e), closed=True, facecolor="#9a9a9a" if front else "#c8c8c8",
                             edgecolor="0.15", lw=0.7, zorder=3 if front else 2.5))
    for p in g.parts:
        if p.kind == "shield":
            w = 0.05 * R
            for x0 in (-R, R - w):
                ax.add_patch(Rectangle((x0, p.z0_m), w, p.z1_m - p.z0_m, facecolor="#8b5a2b",
                                       edgecolor="none", zorder=4))
        elif p.kind == "legs":
            w = p.radius_m - R
            for x0 in (R, -R - w):
                ax.add_patch(Polygon([(x0, p.z0_m), (x0 + w, p.z0_m), (x0 + w * 0.6, p.z1_m),
                                      (x0 + w * 0.4, p.z1_m)],
                                     closed=True, facecolor="#5f5f5f", edgecolor="0.2", lw=0.5,
                                     zorder=5))
        elif p.kind == "fins":
            w = p.radius_m - R
            for x0 in (R, -R - w):
                ax.add_patch(Rectangle((x0, p.z0_m), w, p.z1_m - p.z0_m, facecolor="white",
                                       edgecolor="#444444", hatch="xxxx", lw=0.6, zorder=5))
        elif p.kind == "adapter":
            ax.add_patch(Polygon([(-R * 0.8, p.z0_m), (R * 0.8, p.z0_m), (p.radius_m, p.z1_m),
                                  (-p.radius_m, p.z1_m)], closed=True, facecolor="#b0b0b0",
                                 edgecolor="0.3", lw=0.7, zorder=2))
    nose = list(g.nose_profile)
    outline = [(r, z) for z, r in nose] + [(-r, z) for z, r in reversed(nose)]
    ax.add_patch(Polygon(outline, closed=True, facecolor=body_colour["upper"], edgecolor="0.35",
                         lw=0.8, zorder=1))


def _dimension(ax, x: float, z0: float, z1: float, text: str, tick: float,
               fontsize: float = 8.5) -> None:
    """A vertical dimension line with arrows at both ends and its text to the right."""
    ax.annotate("", xy=(x, z0), xytext=(x, z1),
                arrowprops=dict(arrowstyle="<|-|>", lw=0.8, color="0.15", shrinkA=0, shrinkB=0))
    for z in (z0, z1):
        ax.plot([x - tick, x + tick], [z, z], color="0.15", lw=0.8)
    ax.text(x + 1.3 * tick, (z0 + z1) / 2, text, rotation=90, ha="left", va="center",
            fontsize=fontsize)


def _hdimension(ax, x0: float, x1: float, z: float, text: str, tick: float) -> None:
    """A horizontal dimension line with its text below."""
    ax.annotate("", xy=(x0, z), xytext=(x1, z),
                arrowprops=dict(arrowstyle="<|-|>", lw=0.8, color="0.15", shrinkA=0, shrinkB=0),
                zorder=6)
    for x in (x0, x1):
        ax.plot([x, x], [z - tick, z + tick], color="0.15", lw=0.8, zorder=6)
    ax.text((x0 + x1) / 2, z - 1.5 * tick, text, ha="center", va="top", fontsize=8.5, zorder=6)


def _spread(desired: list[float], gap: float) -> list[float]:
    """Move label heights apart to at least ``gap``, each as little as it can."""
    z = list(desired)
    for _ in range(500):
        moved = False
        for i in range(len(z) - 1):
            deficit = gap - (z[i + 1] - z[i])
            if deficit > 1e-9:
                z[i] -= deficit / 2
                z[i + 1] += deficit / 2
                moved = True
        if not moved:
            break
    return z


def _callouts(ax, g: SideView, launcher: Launcher, x_text: float) -> None:
    """Names of the parts, at the left, with leader lines."""
    R = g.diameter_m / 2.0
    items = []
    for p in g.parts:
        mid = (p.z0_m + p.z1_m) / 2
        stage = {"stage1": "S1 ", "stage2": "S2 ", "upper": ""}[p.stage]
        if p.kind == "tank":
            items.append((mid, -0.6 * p.radius_m, f"{stage}{_label(p.name)}, {p.z1_m - p.z0_m:.2f} m"))
        elif p.kind in ("legs", "fins"):
            items.append((mid, -p.radius_m, f"{_label(p.name)} (stowed), {p.z1_m - p.z0_m:.2f} m"))
        elif p.kind == "shield":
            items.append((p.z1_m - 0.1, -R, f"heat shield, lower {p.z1_m - p.z0_m:.2f} m"))
        elif p.kind == "adapter":
            items.append((mid, -p.radius_m, f"payload adapter, {p.z1_m - p.z0_m:.2f} m"))
        elif p.name == "interstage":
            items.append((mid, -R, f"interstage, {p.z1_m - p.z0_m:.2f} m"))
    firsts: dict[str, EngineOutline] = {}
    for e in g.engines:
        firsts.setdefault(e.stage, e)
    for stage_name, e in firsts.items():
        stage = launcher.stage1 if stage_name == "stage1" else launcher.stage2
        n = stage.engine.count
        items.append((e.z0_m + 0.5 * e.chamber.nozzle_length_m, e.x_m - e.chamber.exit_radius_m,
                      f"{'S1' if stage_name == 'stage1' else 'S2'} "
                      f"{f'{n} engines' if n > 1 else 'engine'}, {e.chamber.length_m:.2f} m"))
    up = launcher.upper
    items.append((g.stage_z_m["upper"][0] + 0.5 * up.fairing_length_m, -0.3 * R,
                  f"payload {up.payload_mass_kg:.0f} kg"))
    items.sort()
    heights = _spread([z for z, _, _ in items], 0.035 * g.length_m)
    for (z, x, text), zt in zip(items, heights):
        ax.annotate(text, xy=(x, z), xytext=(x_text, zt), ha="right", va="center", fontsize=8,
                    arrowprops=dict(arrowstyle="-", lw=0.5, color="0.4"))


def _full_view(ax, g: SideView, launcher: Launcher) -> None:
    R, L = g.diameter_m / 2.0, g.length_m
    tick = 0.004 * L
    _draw_vehicle(ax, g)
    x_dim = R + 0.035 * L
    for stage, text in (("stage1", "stage 1"), ("stage2", "stage 2"), ("upper", "fairing")):
        z0, z1 = g.stage_z_m[stage]
        _dimension(ax, x_dim, z0, z1, f"{text} {z1 - z0:.2f} m", tick)
    up = launcher.upper
    z_top = g.stage_z_m["upper"][1]
    _dimension(ax, x_dim + 0.055 * L, z_top - up.fairing_nose_length_m, z_top,
               f"nose {up.fairing_nose_length_m:.2f} m", tick)
    _dimension(ax, x_dim + 0.11 * L, 0.0, L,
               f"total length {L:.2f} m   (L/D = {launcher.length_to_diameter:.1f})", tick)
    _hdimension(ax, -R, R, -0.02 * L, f"D = {g.diameter_m:.2f} m", tick)
    x_text = -R - 0.03 * L
    _callouts(ax, g, launcher, x_text)
    ax.set_xlim(x_text - 0.2 * L, x_dim + 0.15 * L)
    ax.set_ylim(-0.07 * L, 1.02 * L)
    ax.set_title("whole vehicle", fontsize=10)


def _aft_view(ax, g: SideView) -> None:
    """Stage-1 base: engines, legs, heat shield."""
    R = g.diameter_m / 2.0
    engines = [e for e in g.engines if e.stage == "stage1"]
    top_engine = engines[0].chamber.length_m
    legs = [p for p in g.parts if p.kind == "legs"]
    z_top = max([top_engine * 1.6] + [p.z1_m * 1.05 for p in legs])
    tick = 0.01 * z_top
    _draw_vehicle(ax, g)
    e = engines[0]
    x_dim = R + 0.1 * z_top
    _dimension(ax, x_dim, 0.0, e.chamber.nozzle_length_m, f"nozzle {e.chamber.nozzle_length_m:.2f} m",
               tick)
    _dimension(ax, x_dim + 0.12 * z_top, 0.0, e.chamber.length_m,
               f"engine {e.chamber.length_m:.2f} m", tick)
    for p in legs:
        _dimension(ax, x_dim + 0.24 * z_top, 0.0, p.z1_m, f"legs {p.z1_m:.2f} m", tick)
    r_e = e.chamber.exit_radius_m
    _hdimension(ax, e.x_m - r_e, e.x_m + r_e, -0.03 * z_top,
                f"exit dia. {2 * r_e:.2f} m (x{len(engines)})", tick)
    ax.set_xlim(-R - 0.3 * z_top, x_dim + 0.36 * z_top)
    ax.set_ylim(-0.13 * z_top, z_top)
    ax.set_title("detail: stage-1 base", fontsize=10)


def _upper_view(ax, g: SideView, launcher: Launcher) -> None:
    """Interstage, stage 2 and fairing."""
    R = g.diameter_m / 2.0
    inter = next(p for p in g.parts if p.name == "interstage")
    z0, z1 = inter.z0_m - 0.6, g.stage_z_m["upper"][1] + 0.2
    span = z1 - z0
    tick = 0.008 * span
    _draw_vehicle(ax, g)
    x_dim = R + 0.06 * span
    _dimension(ax, x_dim, inter.z0_m, inter.z1_m, f"interstage {inter.z1_m - inter.z0_m:.2f} m", tick)
    e = next(e for e in g.engines if e.stage == "stage2")
    _dimension(ax, x_dim + 0.08 * span, e.z0_m, e.z0_m + e.chamber.length_m,
               f"S2 engine {e.chamber.length_m:.2f} m", tick)
    for p in g.parts:
        if p.kind == "tank" and p.stage == "stage2":
            short = "LOX" if p.name == "oxidiser_tank" else "fuel"
            _dimension(ax, x_dim, p.z0_m, p.z1_m, f"{short} {p.z1_m - p.z0_m:.2f} m", tick)
    up = launcher.upper
    cyl = next(p for p in g.parts if p.name == "fairing_cylinder")
    _dimension(ax, x_dim, cyl.z0_m, cyl.z1_m + up.fairing_nose_length_m,
               f"fairing {up.fairing_length_m:.2f} m", tick)
    ax.set_xlim(-R - 0.15 * span, x_dim + 0.2 * span)
    ax.set_ylim(z0, z1)
    ax.set_title("detail: interstage, stage 2, fairing", fontsize=10)


def plot_side_view(launcher: Launcher, path, title: str = "",
                   assumptions: SizingAssumptions | None = None) -> Path:
    """The vehicle drawn to scale (equal aspect, z = 0 at the stage-1 nozzle exits) as a
    phantom view: the outer skin of each stage (light fill) with the tanks (LOX above the
    fuel: the sizing does not fix the order), thrust chambers and nozzles, interstage,
    payload adapter and the fairing with its nose inside; for a reusable first stage the
    landing legs and grid fins stowed along the skin and the heat shield over its lower
    part. Left the whole vehicle with each stage's length, the fairing and its nose, the
    total length and the diameter; right, at a larger scale, the stage-1 base (engine,
    nozzle, legs, exit diameter) and the upper part (interstage, stage-2 engine and tanks,
    fairing). Drawn from the sizing's component lengths; see ``side_view_geometry`` for what
    comes from ``assumptions`` and how the length margin is spread. Not drawn: the RCS, the
    VEB and the turbopumps (no geometry in the sizing), the payload envelope (not in the
    Launcher). The engine layout on the base is illustrative."""
    g = side_view_geometry(launcher, assumptions)
    fig = plt.figure(figsize=(13.5, 13.0))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.25, 1.0], height_ratios=[1.6, 1.0])
    axes = [fig.add_subplot(grid[:, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])]
    _full_view(axes[0], g, launcher)
    _upper_view(axes[1], g, launcher)
    _aft_view(axes[2], g)
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("height above the stage-1 nozzle exit [m]")
        ax.grid(alpha=0.2)
    config = "reusable first stage" if launcher.reusable else "expendable"
    head = f"{title}\n" if title else ""
    fig.suptitle(f"{head}Side view to scale ({config}): GLOM {launcher.glom_kg:,.0f} kg, "
                 f"length {g.length_m:.2f} m, diameter {g.diameter_m:.2f} m", fontsize=11.5)
    if g.notes:
        fig.text(0.01, 0.005, "note: " + "; ".join(g.notes), fontsize=8, color="firebrick")
    fig.tight_layout()
    return save_png(fig, path)
