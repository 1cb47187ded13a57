"""The numbers of the side view of one sized launcher, to scale: where each part, engine and
recovery system sits (``side_view_geometry``). No drawing here: ``side_view`` draws them, and the
tests check the geometry without matplotlib."""

from __future__ import annotations

import math
from dataclasses import dataclass

from surrogate_mdo.assumptions.sizing import SizingAssumptions
from surrogate_mdo.vehicle.components import ThrustChamber, size_thrust_chamber
from surrogate_mdo.vehicle.launcher import Launcher, Stage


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
