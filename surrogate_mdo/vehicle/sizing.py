"""Preliminary design: size and weigh every major component bottom-up (docs/sizing.md).

    size_launcher(design, mission, reusable=True) -> Launcher

Upper structure (payload adapter, VEB, fairing), the expendable stage (tanks, turbopumps,
thrust chamber, conical nozzle, engine correction factor, additional components, margins) and,
when ``reusable``, the five recovery systems of the first stage (grid fins, N2 cold-gas RCS,
enlarged interstage, landing legs, heat shield). Every constant lives in
``mission.assumptions.sizing`` with its source.

Thrust sets the engines' size, the engines' mass feeds back into the lift-off mass that sets
the thrust, and the VEB and the RCS depend on masses being computed; ``size_launcher`` solves
that fixed point to ~1e-12 relative, so its outputs are smooth functions of the design.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from surrogate_mdo.assumptions.propulsion import PaperEngines
from surrogate_mdo.assumptions.sizing import SizingAssumptions
from surrogate_mdo.errors import DesignError
from surrogate_mdo.inputs.design import Design
from surrogate_mdo.inputs.mission import Mission
from surrogate_mdo.vehicle.components import (G0, Fairing, Pump, Rcs, Tank, ThrustChamber, Wall,
                                             adapter_mass_kg, cylindrical_shell_volume, heat_shield_area_m2,
                                             size_fairing, size_pump, size_rcs, size_tank, size_thrust_chamber,
                                             veb_mass_kg)
from surrogate_mdo.vehicle.launcher import Component, Launcher, Stage, UpperStructure
from surrogate_mdo.vehicle.propulsion import Engine, Performance, performance, size_engine

ATM = 101_325.0

FIXED_POINT_TOLERANCE = 1e-12
FIXED_POINT_MAX_ITERATIONS = 100
ANDERSON_DEPTH = 5
DIVERGENCE_FACTOR = 1e3  # an iterate this many times the first guess has run away

RECOVERY_SYSTEM_NAMES = ("grid_fins", "rcs", "interstage", "landing_legs", "heat_shield")
STAGE_COMPONENT_NAMES = ("oxidiser_tank", "fuel_tank", "turbopumps", "engines",
                         "additional_components", "dry_mass_margin")
UPPER_COMPONENT_NAMES = ("payload_adapter", "veb", "fairing")


# --------------------------------------------------------------------------- stages

@dataclass(frozen=True)
class _StageTanks:
    oxidiser: Tank
    fuel: Tank
    oxidiser_mass_kg: float
    fuel_mass_kg: float


def _size_stage_tanks(propellant_kg: float, mixture_ratio: float, diameter_m: float,
                      s: SizingAssumptions) -> _StageTanks:
    t = s.tanks
    m_ox = propellant_kg * mixture_ratio / (1.0 + mixture_ratio)
    m_f = propellant_kg / (1.0 + mixture_ratio)
    radius = diameter_m / 2.0 - t.radial_clearance_m
    wall = Wall(t.wall_density_kgpm3, t.wall_strength_pa, t.safety_factor, t.min_gauge_m,
                t.fittings_factor)
    head = t.head_acceleration_g * G0

    def one(mass, density):
        return size_tank(mass / density * (1.0 + t.ullage_fraction), radius, wall,
                         t.ullage_pressure_pa, density * head)

    return _StageTanks(one(m_ox, t.lox_density_kgpm3), one(m_f, t.fuel_density_kgpm3), m_ox, m_f)


@dataclass(frozen=True)
class _Propulsion:
    engine: Engine
    chamber: ThrustChamber
    oxidiser_pump: Pump
    fuel_pump: Pump
    turbopumps_mass_kg: float    # all engines
    engines_mass_kg: float       # all engines, k_e included


def _size_propulsion(perf: Performance, mass_flow_kgps: float, count: int, tanks: _StageTanks,
                     mixture_ratio: float, s: SizingAssumptions, engines: PaperEngines) -> _Propulsion:
    e = s.engine
    engine = size_engine(perf, mass_flow_kgps, count)
    pc = float(perf.chamber_pressure_pa)
    eps = engine.exit_area_m2 / engine.throat_area_m2
    chamber = size_thrust_chamber(engine.throat_area_m2, eps, pc, e)
    per_engine = mass_flow_kgps / count
    feed = pc * (1.0 + e.feed_pressure_loss)
    ox = size_pump(per_engine * mixture_ratio / (1.0 + mixture_ratio), s.tanks.lox_density_kgpm3,
                   feed - tanks.oxidiser.pressure_pa, e)
    fu = size_pump(per_engine / (1.0 + mixture_ratio), s.tanks.fuel_density_kgpm3,
                   feed - tanks.fuel.pressure_pa, e)
    if engines.engine_mass_model == "thrust_to_weight":
        # flown engines' thrust-to-weight (turbopumps included) with a nozzle of the reference
        # area ratio; the cone beyond it (or short of it) adds (or saves) its wall
        cone_per_eps = engine.throat_area_m2 / math.sin(math.radians(e.nozzle_half_angle_deg))
        extension = engines.nozzle_extension_areal_density_kgpm2 * cone_per_eps \
            * (eps - engines.reference_expansion_ratio)
        per_engine_mass = engine.thrust_vac_n / count / (G0 * engines.engine_thrust_to_weight) \
            + extension
        return _Propulsion(engine, chamber, ox, fu, 0.0, count * per_engine_mass)
    return _Propulsion(engine, chamber, ox, fu, count * (ox.mass_kg + fu.mass_kg),
                       count * chamber.mass_kg)


def _stage_core_components(tanks: _StageTanks, prop: _Propulsion, extra_additional_kg: float,
                           s: SizingAssumptions) -> list[Component]:
    base = tanks.oxidiser.mass_kg + tanks.fuel.mass_kg + prop.turbopumps_mass_kg \
        + prop.engines_mass_kg
    return [
        Component("oxidiser_tank", tanks.oxidiser.mass_kg, tanks.oxidiser.length_m),
        Component("fuel_tank", tanks.fuel.mass_kg, tanks.fuel.length_m),
        Component("turbopumps", prop.turbopumps_mass_kg),
        Component("engines", prop.engines_mass_kg, prop.chamber.length_m),
        Component("additional_components",
                  s.stage.additional_components_factor * base + extra_additional_kg),
    ]


def _with_margin(components: list[Component], margin: float) -> tuple[tuple[Component, ...], float]:
    subtotal = sum(c.mass_kg for c in components)
    components = (*components, Component("dry_mass_margin", margin * subtotal))
    return components, subtotal * (1.0 + margin)


# --------------------------------------------------------------------------- the launcher

@dataclass(frozen=True)
class _Fixed:
    """Everything that does not depend on the masses being solved for."""
    design: Design
    mission: Mission
    reusable: bool
    perf1: Performance
    perf2: Performance
    mr1: float
    mr2: float
    tanks1: _StageTanks
    tanks2: _StageTanks
    thrust_sl_per_flow1: float   # N per kg/s at sea level, stage 1
    thrust_vac_per_flow2: float  # N per kg/s in vacuum, stage 2
    adapter_mass_kg: float
    adapter_height_m: float
    fairing: Fairing
    f_rec: float


@dataclass(frozen=True)
class _Guess:
    glom_kg: float
    upper_composite_kg: float    # stage 2 wet + upper structure + payload, fairing on
    dry_mass_kg: float           # launcher dry mass without the VEB
    separation_mass_kg: float    # stage 1 at separation (reusable)

    def as_tuple(self) -> tuple[float, float, float, float]:
        return (self.glom_kg, self.upper_composite_kg, self.dry_mass_kg, self.separation_mass_kg)


def _check_inputs(design: Design) -> None:
    for name in design.__dataclass_fields__:
        value = getattr(design, name)
        if not math.isfinite(value):
            raise DesignError(f"design variable {name} is not finite ({value})")
    positive = ("diameter_m", "payload_mass_kg", "propellant_mass_s1_kg", "propellant_mass_s2_kg",
                "chamber_pressure_s1_pa", "exit_pressure_s1_pa", "chamber_pressure_s2_pa",
                "exit_pressure_s2_pa", "thrust_to_weight_s1", "thrust_to_weight_s2")
    for name in positive:
        if getattr(design, name) <= 0.0:
            raise DesignError(f"design variable {name} must be positive, got {getattr(design, name)}")
    for pc, pe, stage in ((design.chamber_pressure_s1_pa, design.exit_pressure_s1_pa, 1),
                          (design.chamber_pressure_s2_pa, design.exit_pressure_s2_pa, 2)):
        if pe >= pc:
            raise DesignError(f"stage {stage}: exit pressure {pe:.4g} Pa not below chamber "
                              f"pressure {pc:.4g} Pa")
    if not 0.0 <= design.recovery_propellant_fraction < 1.0:
        raise DesignError("recovery_propellant_fraction must lie in [0, 1)")
    if not 0.0 <= design.entry_burn_share <= 1.0:
        raise DesignError("entry_burn_share must lie in [0, 1]")


def _performance(pc: float, pe: float, mission: Mission) -> tuple[Performance, float]:
    perf = performance(pc, pe, mission.assumptions.propulsion)
    mr = float(perf.mixture_ratio)
    if not (math.isfinite(mr) and mr > 0.0):
        raise DesignError(f"propulsion gives mixture ratio {mr} at pc={pc:.4g} Pa, pe={pe:.4g} Pa")
    return perf, mr


def _fixed(design: Design, mission: Mission, reusable: bool) -> _Fixed:
    _check_inputs(design)
    s = mission.assumptions.sizing
    v = mission.vehicle
    perf1, mr1 = _performance(design.chamber_pressure_s1_pa, design.exit_pressure_s1_pa, mission)
    perf2, mr2 = _performance(design.chamber_pressure_s2_pa, design.exit_pressure_s2_pa, mission)
    # Thrust is linear in the mass flow; a unit-flow engine gives the slope.
    thrust_sl1 = size_engine(perf1, 1.0, v.engines_stage1).thrust_sl_n
    thrust_vac2 = size_engine(perf2, 1.0, v.engines_stage2).thrust_vac_n
    if not (thrust_sl1 > 0.0 and math.isfinite(thrust_sl1)):
        raise DesignError("stage-1 nozzle gives no sea-level thrust (over-expanded); "
                          "raise exit_pressure_s1_pa")
    if not (thrust_vac2 > 0.0 and math.isfinite(thrust_vac2)):
        raise DesignError("stage-2 engine gives no vacuum thrust")
    adapter_height = s.upper.adapter_height_factor * mission.payload.envelope_diameter_m
    return _Fixed(
        design, mission, reusable, perf1, perf2, mr1, mr2,
        _size_stage_tanks(design.propellant_mass_s1_kg, mr1, design.diameter_m, s),
        _size_stage_tanks(design.propellant_mass_s2_kg, mr2, design.diameter_m, s),
        thrust_sl1, thrust_vac2,
        adapter_mass_kg(design.payload_mass_kg, s.upper), adapter_height,
        size_fairing(design.diameter_m, mission.payload, adapter_height, s.upper),
        design.recovery_propellant_fraction if reusable else 0.0)


def _interstage_mass_kg(height_m: float, radius_m: float, s: SizingAssumptions) -> float:
    st = s.stage
    return st.interstage_factor * st.interstage_density_kgpm3 * cylindrical_shell_volume(
        height_m, radius_m, st.interstage_thickness_m)


def _recovery_systems(fx: _Fixed, guess: _Guess, interstage_height_m: float, stage_length_m: float,
                      s: SizingAssumptions) -> tuple[list[Component], Rcs]:
    r = s.recovery
    d = fx.design.diameter_m
    radius = d / 2.0
    h_acs = r.grid_fin_height_factor * d
    rcs = size_rcs(guess.separation_mass_kg, radius, stage_length_m,
                   radius - s.tanks.radial_clearance_m, r, s.tanks.fittings_factor)
    h_hs = r.heat_shield_height_fraction * stage_length_m
    systems = [
        Component("grid_fins", r.grid_fin_mass_coefficient * d ** r.grid_fin_mass_exponent, h_acs),
        Component("rcs", rcs.mass_kg),
        Component("interstage", _interstage_mass_kg(interstage_height_m, radius, s),
                  interstage_height_m),
        Component("landing_legs", r.landing_leg_mass_coefficient * d ** r.landing_leg_mass_exponent,
                  r.landing_leg_height_factor * d),
        Component("heat_shield", r.heat_shield_density_kgpm3 * r.heat_shield_thickness_m
                  * heat_shield_area_m2(radius, h_hs, r), h_hs),
    ]
    return systems, rcs


@dataclass(frozen=True)
class _Result:
    launcher: Launcher
    guess: _Guess


def _assemble(fx: _Fixed, guess: _Guess) -> _Result:
    d, m = fx.design, fx.mission
    s = m.assumptions.sizing
    radius = d.diameter_m / 2.0
    margins1 = not fx.reusable or s.stage.margins_on_reusable_stage

    # Upper structure; the VEB scales with the launcher dry mass.
    veb = veb_mass_kg(guess.dry_mass_kg, s.upper)
    upper = UpperStructure(
        (Component("payload_adapter", fx.adapter_mass_kg, fx.adapter_height_m),
         Component("veb", veb),
         Component("fairing", fx.fairing.mass_kg, fx.fairing.length_m)),
        d.payload_mass_kg, fx.fairing.mass_kg, fx.fairing.length_m, fx.fairing.nose_length_m,
        fx.fairing.length_m)

    # Stage 2: vacuum thrust from the upper composite at ignition, fairing still on.
    flow2 = d.thrust_to_weight_s2 * guess.upper_composite_kg * G0 / fx.thrust_vac_per_flow2
    prop2 = _size_propulsion(fx.perf2, flow2, m.vehicle.engines_stage2, fx.tanks2, fx.mr2, s,
                             m.assumptions.propulsion.engines)
    comps2, dry2 = _with_margin(_stage_core_components(fx.tanks2, prop2, 0.0, s),
                                s.stage.dry_mass_margin)
    nozzle2 = prop2.chamber.nozzle_length_m
    # The stage-2 nozzle sits in the interstage, which belongs to stage 1.
    core2 = fx.tanks2.oxidiser.length_m + fx.tanks2.fuel.length_m + prop2.chamber.length_m - nozzle2
    stage2 = Stage("stage2", comps2, dry2, d.propellant_mass_s2_kg,
                   core2 * (1.0 + s.stage.length_margin), prop2.engine,
                   ascent_propellant_kg=d.propellant_mass_s2_kg)

    # Stage 1: sea-level lift-off thrust from GLOM.
    flow1 = d.thrust_to_weight_s1 * guess.glom_kg * G0 / fx.thrust_sl_per_flow1
    prop1 = _size_propulsion(fx.perf1, flow1, m.vehicle.engines_stage1, fx.tanks1, fx.mr1, s,
                             m.assumptions.propulsion.engines)
    core1 = (fx.tanks1.oxidiser.length_m + fx.tanks1.fuel.length_m + prop1.chamber.length_m) \
        * (1.0 + (s.stage.length_margin if margins1 else 0.0))
    rcs = None
    if fx.reusable:
        interstage_h = nozzle2 + s.recovery.clearance_factor * s.recovery.grid_fin_height_factor \
            * d.diameter_m
        length1 = core1 + interstage_h
        recovery, rcs = _recovery_systems(fx, guess, interstage_h, length1, s)
        core_comps = _stage_core_components(fx.tanks1, prop1, 0.0, s)
    else:
        interstage_h = nozzle2
        length1 = core1 + interstage_h
        recovery = []
        core_comps = _stage_core_components(fx.tanks1, prop1,
                                            _interstage_mass_kg(interstage_h, radius, s), s)
    comps1, dry1 = _with_margin(core_comps + recovery,
                                s.stage.dry_mass_margin if margins1 else 0.0)
    m_p1 = d.propellant_mass_s1_kg
    recovery_kg = m_p1 * fx.f_rec
    entry = recovery_kg * d.entry_burn_share
    stage1 = Stage("stage1", comps1, dry1, m_p1, length1, prop1.engine, reusable=fx.reusable,
                   ascent_propellant_kg=m_p1 - recovery_kg, entry_burn_propellant_kg=entry,
                   landing_burn_propellant_kg=recovery_kg - entry,
                   rcs_gas_mass_kg=rcs.gas_mass_kg if rcs else 0.0,
                   rcs_impulse_ns=rcs.impulse_ns if rcs else 0.0)

    launcher = Launcher(d.diameter_m, stage1, stage2, upper, fx.reusable, tuple(recovery))
    upper_composite = stage2.wet_mass_kg + upper.mass_kg + upper.payload_mass_kg
    new = _Guess(launcher.glom_kg, upper_composite,
                 dry1 + dry2 + fx.adapter_mass_kg + fx.fairing.mass_kg, dry1 + recovery_kg)
    return _Result(launcher, new)


def _initial_guess(fx: _Fixed) -> _Guess:
    d = fx.design
    upper = 1.2 * (d.propellant_mass_s2_kg + d.payload_mass_kg)
    glom = 1.1 * (d.propellant_mass_s1_kg + upper)
    dry = 0.1 * (d.propellant_mass_s1_kg + d.propellant_mass_s2_kg)
    return _Guess(glom, upper, dry, 0.1 * d.propellant_mass_s1_kg * (1 + fx.f_rec))


def _anderson_step(xs: list, gs: list) -> np.ndarray:
    """Anderson acceleration: the combination of the last map values whose residuals best
    cancel. The mass closure is nearly linear, so a few steps reach round-off."""
    g = np.array(gs[-1])
    f = g - np.array(xs[-1])
    if len(xs) < 2:
        return g
    dg = np.array(gs[1:]) - np.array(gs[:-1])
    df = dg - (np.array(xs[1:]) - np.array(xs[:-1]))
    gamma, *_ = np.linalg.lstsq(df.T, f, rcond=None)
    return g - gamma @ dg


def size_launcher(design: Design, mission: Mission, reusable: bool = True) -> Launcher:
    """Size the two-stage launcher for ``design``; ``reusable`` adds the recovery systems and
    the recovery propellant reserve to stage 1. Raises DesignError for unrealisable designs."""
    try:
        fx = _fixed(design, mission, reusable)
        x = start = _initial_guess(fx).as_tuple()
        xs, gs = [], []
        for _ in range(FIXED_POINT_MAX_ITERATIONS):
            result = _assemble(fx, _Guess(*x))
            g = result.guess.as_tuple()
            if not all(math.isfinite(v) and 0.0 < v < DIVERGENCE_FACTOR * v0 for v, v0 in zip(g, start)):
                raise DesignError("mass closure diverged (engines too heavy for the thrust asked)")
            if all(abs(a - b) <= FIXED_POINT_TOLERANCE * abs(b) for a, b in zip(x, g)):
                break
            xs, gs = (xs + [x])[-ANDERSON_DEPTH:], (gs + [g])[-ANDERSON_DEPTH:]
            step = _anderson_step(xs, gs)
            x = tuple(float(v) for v in step) if np.all(step > 0.0) else g
        else:
            raise DesignError(f"mass closure did not converge in {FIXED_POINT_MAX_ITERATIONS} "
                              "iterations (engines too heavy for the thrust asked)")
    except (ZeroDivisionError, OverflowError, ValueError, np.linalg.LinAlgError) as exc:
        if isinstance(exc, DesignError):
            raise
        raise DesignError(f"design cannot be sized: {exc}") from None
    _check_geometry(result.launcher)
    return result.launcher


def _check_geometry(launcher: Launcher) -> None:
    """Checks on the converged vehicle (intermediate iterates may be far off)."""
    base_area = launcher.reference_area_m2
    for stage in launcher.stages:
        e = stage.engine
        if e.exit_area_total_m2 > base_area:
            exit_d = 2.0 * math.sqrt(e.exit_area_m2 / math.pi)
            raise DesignError(f"{stage.name}: {e.count} nozzle(s) of {exit_d:.3g} m exit diameter "
                              f"do not fit in the {launcher.diameter_m:.3g} m stage base")
        for c in stage.components:
            if not (math.isfinite(c.mass_kg) and c.mass_kg >= 0.0):
                raise DesignError(f"{stage.name} {c.name}: mass {c.mass_kg} kg is not realisable")
        if not (math.isfinite(stage.length_m) and stage.length_m > 0.0):
            raise DesignError(f"{stage.name}: length {stage.length_m} m is not positive")


# --------------------------------------------------------------------------- reporting

def _components_map(components) -> dict[str, float]:
    return {c.name: c.mass_kg for c in components}


def _lengths_map(components) -> dict[str, float]:
    return {c.name: c.length_m for c in components if c.length_m is not None}


def _engine_thrust_to_weight(stage: Stage) -> float:
    """Vacuum thrust over the weight of the engines and their turbopumps (no margin)."""
    mass = stage.component("engines").mass_kg + stage.component("turbopumps").mass_kg
    return stage.engine.thrust_vac_n / (G0 * mass)


def breakdown(launcher: Launcher) -> dict:
    """The sized launcher as plain data (the JSON of ``surrogate-mdo size``)."""
    stages, engines = [], []
    for stage in launcher.stages:
        stages.append({
            "name": stage.name,
            "dry_mass_kg": stage.dry_mass_kg,
            "propellant_mass_kg": stage.propellant_mass_kg,
            "wet_mass_kg": stage.wet_mass_kg,
            "inert_ratio": stage.inert_ratio,
            "length_m": stage.length_m,
            "reusable": stage.reusable,
            "components": _components_map(stage.components),
            "component_lengths_m": _lengths_map(stage.components),
            "ascent_propellant_kg": stage.ascent_propellant_kg,
            "entry_burn_propellant_kg": stage.entry_burn_propellant_kg,
            "landing_burn_propellant_kg": stage.landing_burn_propellant_kg,
            "rcs_gas_mass_kg": stage.rcs_gas_mass_kg,
            "rcs_impulse_ns": stage.rcs_impulse_ns,
        })
        e = stage.engine
        engines.append({
            "stage": stage.name,
            "count": e.count,
            "isp_vac_s": float(e.isp_s(0.0)),
            "isp_sl_s": float(e.isp_s(ATM)),
            "thrust_vac_n": e.thrust_vac_n,
            "thrust_sl_n": float(e.thrust_sl_n),
            "mass_flow_kgps": e.mass_flow_kgps,
            "expansion_ratio": e.exit_area_m2 / e.throat_area_m2,
            "mixture_ratio": float(e.performance.mixture_ratio),
            "chamber_pressure_pa": float(e.performance.chamber_pressure_pa),
            "exit_pressure_pa": float(e.performance.exit_pressure_pa),
            "throat_area_m2": e.throat_area_m2,
            "exit_area_m2": e.exit_area_m2,
            "engine_thrust_to_weight": _engine_thrust_to_weight(stage),
        })
    up = launcher.upper
    return {
        "configuration": "reusable" if launcher.reusable else "expendable",
        "glom_kg": launcher.glom_kg,
        "length_m": launcher.length_m,
        "diameter_m": launcher.diameter_m,
        "length_to_diameter": launcher.length_to_diameter,
        "stages": stages,
        "upper_structure": {
            "mass_kg": up.mass_kg,
            "payload_mass_kg": up.payload_mass_kg,
            "length_m": up.length_m,
            "fairing_nose_length_m": up.fairing_nose_length_m,
            "components": _components_map(up.components),
            "component_lengths_m": _lengths_map(up.components),
        },
        "recovery_systems": _components_map(launcher.recovery_systems),
        "engines": engines,
    }
