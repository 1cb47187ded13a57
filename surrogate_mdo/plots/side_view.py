"""The side view of one sized launcher, drawn to scale, with its dimensions and call-outs.

    plot_side_view(launcher, path, title="", assumptions=None) -> Path
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Polygon, Rectangle  # noqa: E402

from surrogate_mdo.assumptions.sizing import SizingAssumptions  # noqa: E402
from surrogate_mdo.plots.side_view_geometry import EngineOutline, SideView, side_view_geometry  # noqa: E402
from surrogate_mdo.plots.vehicle import component_label, save_png  # noqa: E402
from surrogate_mdo.vehicle.launcher import Launcher  # noqa: E402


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
            items.append((mid, -0.6 * p.radius_m, f"{stage}{component_label(p.name)}, {p.z1_m - p.z0_m:.2f} m"))
        elif p.kind in ("legs", "fins"):
            items.append((mid, -p.radius_m, f"{component_label(p.name)} (stowed), {p.z1_m - p.z0_m:.2f} m"))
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
