"""Preliminary design: each component against a hand calculation from the reference formulas,
the mass closure, reusable vs expendable, plausibility against real small launchers,
smoothness, and DesignError for designs that cannot be built."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from surrogate_mdo.assumptions.sizing import RecoveryAssumptions
from surrogate_mdo.errors import DesignError
from surrogate_mdo.inputs import VARIABLE_NAMES, VARIABLES, load_design, load_mission
from surrogate_mdo.inputs.mission import mission_from_mapping
from surrogate_mdo.vehicle import components
from surrogate_mdo.vehicle.sizing import (RECOVERY_SYSTEM_NAMES, STAGE_COMPONENT_NAMES,
                                          UPPER_COMPONENT_NAMES, size_launcher)

G0 = 9.80665
ATM = 101_325.0


@pytest.fixture(scope="module")
def mission():
    return load_mission()


def _with_engine_set(mission, name):
    props = dataclasses.replace(mission.assumptions.propulsion, engine_set=name)
    return dataclasses.replace(mission, assumptions=dataclasses.replace(mission.assumptions,
                                                                        propulsion=props))


# A fixed reference design of the 100 kg class, so that these checks do not move when the shipped
# baseline is re-tuned on the true model.
REFERENCE = dict(diameter_m=1.2, payload_mass_kg=100.0, propellant_mass_s1_kg=12000.0,
                 propellant_mass_s2_kg=2200.0, chamber_pressure_s1_pa=8.106e6,
                 exit_pressure_s1_pa=60795.0, chamber_pressure_s2_pa=6.0795e6,
                 exit_pressure_s2_pa=12159.0, thrust_to_weight_s1=1.4, thrust_to_weight_s2=0.9,
                 recovery_propellant_fraction=0.15, entry_burn_share=0.5)


@pytest.fixture(scope="module")
def paper_mission(mission):
    """The paper's engine set: the bottom-up engine mass these checks were written for."""
    return _with_engine_set(mission, "paper")


@pytest.fixture(scope="module")
def design():
    return load_design().replace(**REFERENCE)


@pytest.fixture(scope="module")
def reusable(design, mission):
    return size_launcher(design, mission, reusable=True)


@pytest.fixture(scope="module")
def expendable(design, mission):
    return size_launcher(design, mission, reusable=False)


def mass(components, name):
    return next(c.mass_kg for c in components if c.name == name)


def nozzle_length(engine, half_angle_deg=15.0):
    r_t = math.sqrt(engine.throat_area_m2 / math.pi)
    eps = engine.exit_area_m2 / engine.throat_area_m2
    return r_t * (math.sqrt(eps) - 1.0) / math.tan(math.radians(half_angle_deg))


# ------------------------------------------------------------------ tanks

def test_propellant_split_and_tank_volumes(reusable, design, mission):
    t = mission.assumptions.sizing.tanks
    mr = float(reusable.stage1.engine.performance.mixture_ratio)
    r = design.diameter_m / 2 - t.radial_clearance_m
    for name, share, rho in (("oxidiser_tank", mr / (1 + mr), t.lox_density_kgpm3),
                             ("fuel_tank", 1 / (1 + mr), t.fuel_density_kgpm3)):
        volume = design.propellant_mass_s1_kg * share / rho * (1 + t.ullage_fraction)
        length = 2 * r + (volume - 4 / 3 * math.pi * r ** 3) / (math.pi * r ** 2)
        assert reusable.stage1.component(name).length_m == pytest.approx(length, rel=1e-12)


# ------------------------------------------------------------------ engine

def test_stage_engines_are_the_sum_of_identical_engines(design, paper_mission):
    mission = paper_mission
    reusable = size_launcher(design, mission)
    s1 = reusable.stage1
    assert s1.engine.count == mission.vehicle.engines_stage1
    assert reusable.stage2.engine.count == mission.vehicle.engines_stage2
    one = components.size_thrust_chamber(s1.engine.throat_area_m2,
                                         s1.engine.exit_area_m2 / s1.engine.throat_area_m2,
                                         float(s1.engine.performance.chamber_pressure_pa),
                                         mission.assumptions.sizing.engine)
    assert mass(s1.components, "engines") == pytest.approx(s1.engine.count * one.mass_kg, rel=1e-12)
    assert s1.component("engines").length_m == pytest.approx(one.length_m, rel=1e-12)


@pytest.mark.parametrize("pe2_atm", [0.12, 0.03, 0.012])
def test_flown_engine_mass_from_thrust_to_weight_and_nozzle_cone(design, mission, pe2_atm):
    """As flown: per engine, thrust_vac / (g0 T/W) with a nozzle of the reference area ratio,
    plus the areal density times the cone wall beyond it, A_t (eps - eps_ref) / sin(15 deg)
    (negative for a shorter nozzle); the turbopumps are inside the flown T/W."""
    flown = _with_engine_set(mission, "as_flown")
    e = flown.assumptions.propulsion.engines
    launcher = size_launcher(design.replace(chamber_pressure_s2_pa=120 * ATM,
                                            exit_pressure_s2_pa=pe2_atm * ATM), flown)
    for stage in launcher.stages:
        eng = stage.engine
        eps = eng.exit_area_m2 / eng.throat_area_m2
        cone = eng.throat_area_m2 * (eps - e.reference_expansion_ratio) / math.sin(math.radians(15.0))
        per_engine = eng.thrust_vac_n / eng.count / (G0 * e.engine_thrust_to_weight) \
            + e.nozzle_extension_areal_density_kgpm2 * cone
        assert mass(stage.components, "engines") == pytest.approx(eng.count * per_engine, rel=1e-12)
        assert mass(stage.components, "turbopumps") == 0.0


def test_vacuum_nozzle_trades_isp_for_mass_and_length(design, mission):
    """A lower stage-2 exit pressure: more vacuum Isp, a heavier and longer engine."""
    flown = _with_engine_set(mission, "as_flown")
    stages = [size_launcher(design.replace(chamber_pressure_s2_pa=120 * ATM,
                                           exit_pressure_s2_pa=pe * ATM), flown).stage2
              for pe in (0.1, 0.03, 0.012)]
    isp = [s.engine.isp_s(0.0) for s in stages]
    per_thrust = [s.component("engines").mass_kg / s.engine.thrust_vac_n for s in stages]
    length = [s.component("engines").length_m for s in stages]
    assert isp[0] < isp[1] < isp[2]
    assert per_thrust[0] < per_thrust[1] < per_thrust[2]
    assert length[0] < length[1] < length[2]


# ------------------------------------------------------------------ upper structure

def test_payload_adapter_and_veb(reusable, design, mission):
    u = mission.assumptions.sizing.upper
    adapter = reusable.upper.components[0]
    assert adapter.name == "payload_adapter"
    assert adapter.mass_kg == pytest.approx(0.5 * design.payload_mass_kg ** 0.65, rel=1e-12)
    assert adapter.length_m == pytest.approx(0.4 * mission.payload.envelope_diameter_m, rel=1e-12)
    dry = reusable.stage1.dry_mass_kg + reusable.stage2.dry_mass_kg + adapter.mass_kg \
        + reusable.upper.fairing_mass_kg
    assert mass(reusable.upper.components, "veb") == pytest.approx(
        u.veb_mass_coefficient * dry ** u.veb_mass_exponent, rel=1e-10)


def test_upper_structure_length_is_the_fairing(reusable):
    fairing = reusable.upper.components[2]
    assert fairing.name == "fairing"
    assert reusable.upper.length_m == fairing.length_m == reusable.upper.fairing_length_m


# ------------------------------------------------------------------ recovery systems

def test_grid_fins_and_landing_legs(reusable, design):
    d = design.diameter_m
    fins = reusable.stage1.component("grid_fins")
    legs = reusable.stage1.component("landing_legs")
    assert fins.length_m == pytest.approx(0.65 * d)
    assert fins.mass_kg == pytest.approx(77.1 * d ** 2.0)
    assert legs.length_m == pytest.approx(2.5 * d)
    assert legs.mass_kg == pytest.approx(60.0 * d ** 2.5)


def test_enlarged_interstage_volume(reusable, design):
    height = nozzle_length(reusable.stage2.engine) + 1.1 * 0.65 * design.diameter_m
    ro = design.diameter_m / 2
    volume = math.pi * height * (ro ** 2 - (ro - 0.010) ** 2)
    interstage = reusable.stage1.component("interstage")
    assert interstage.length_m == pytest.approx(height, rel=1e-10)
    assert interstage.mass_kg == pytest.approx(1.1 * 1750 * volume, rel=1e-10)
    # Hand figure: h = 1.5 m, R_o = 0.6 m, t = 10 mm -> pi 1.5 (0.36 - 0.3481) = 0.056077 m^3.
    assert components.cylindrical_shell_volume(1.5, 0.6, 0.01) == pytest.approx(0.0560774, rel=1e-5)


def test_heat_shield_area(reusable, design):
    r = design.diameter_m / 2
    h = 0.325 * reusable.stage1.length_m
    area = 1.1 * (2 * math.pi * r * h + 0.5 * math.pi * r ** 2)
    shield = reusable.stage1.component("heat_shield")
    assert shield.length_m == pytest.approx(h, rel=1e-12)
    assert shield.mass_kg == pytest.approx(1750 * 1.5e-3 * area, rel=1e-12)
    assert components.heat_shield_area_m2(0.6, 6.0, RecoveryAssumptions()) == pytest.approx(
        1.1 * (2 * math.pi * 0.6 * 6.0 + 0.5 * math.pi * 0.36))


def test_rcs_impulse_from_uniform_cylinder(reusable, design, mission):
    s1 = reusable.stage1
    m_sep = s1.dry_mass_kg + s1.entry_burn_propellant_kg + s1.landing_burn_propellant_kg
    r, length = design.diameter_m / 2, s1.length_m
    j_pitch = m_sep * (3 * r ** 2 + length ** 2) / 12
    j_roll = m_sep * r ** 2 / 2
    impulse = (6 * j_pitch * 0.1 + 4 * j_pitch * 0.05) / (length / 2) + 4 * j_roll * 0.05 / r
    assert s1.rcs_impulse_ns == pytest.approx(impulse, rel=1e-9)
    assert s1.rcs_gas_mass_kg == pytest.approx(impulse / (65.0 * G0), rel=1e-9)
    # The flip-over alone (2 pitch impulses at 0.1 rad/s) is within what the gas provides.
    assert 2 * j_pitch * 0.1 / (length / 2) < s1.rcs_impulse_ns


# ------------------------------------------------------------------ stages and closure

def test_component_names(reusable, expendable):
    assert [c.name for c in reusable.upper.components] == list(UPPER_COMPONENT_NAMES)
    names1 = {c.name for c in reusable.stage1.components}
    assert names1 == set(STAGE_COMPONENT_NAMES) | set(RECOVERY_SYSTEM_NAMES)
    assert [c.name for c in reusable.recovery_systems] == list(RECOVERY_SYSTEM_NAMES)
    for rs in reusable.recovery_systems:
        assert reusable.stage1.component(rs.name) == rs
    for stage in (expendable.stage1, expendable.stage2, reusable.stage2):
        assert [c.name for c in stage.components] == list(STAGE_COMPONENT_NAMES)
    assert expendable.recovery_systems == ()


def test_dry_mass_is_sum_of_components_with_margin(reusable, expendable):
    for stage in (reusable.stage1, reusable.stage2, expendable.stage1):
        others = sum(c.mass_kg for c in stage.components if c.name != "dry_mass_margin")
        assert mass(stage.components, "dry_mass_margin") == pytest.approx(0.05 * others, rel=1e-12)
        assert stage.dry_mass_kg == pytest.approx(1.05 * others, rel=1e-12)


def test_additional_components(reusable, expendable, design):
    for stage in (reusable.stage1, reusable.stage2):
        base = sum(mass(stage.components, n)
                   for n in ("oxidiser_tank", "fuel_tank", "turbopumps", "engines"))
        assert mass(stage.components, "additional_components") == pytest.approx(base, rel=1e-12)
    # Expendable stage 1 also carries the plain interstage (height = stage-2 nozzle).
    s1 = expendable.stage1
    base = sum(mass(s1.components, n) for n in ("oxidiser_tank", "fuel_tank", "turbopumps", "engines"))
    h = nozzle_length(expendable.stage2.engine)
    ro = design.diameter_m / 2
    plain = 1.1 * 1750 * math.pi * h * (ro ** 2 - (ro - 0.01) ** 2)
    assert mass(s1.components, "additional_components") == pytest.approx(base + plain, rel=1e-10)


def test_stage_lengths_with_length_margin(reusable, expendable, design):
    for launcher in (reusable, expendable):
        s1, s2 = launcher.stages
        noz2 = nozzle_length(s2.engine)
        tanks2 = s2.component("oxidiser_tank").length_m + s2.component("fuel_tank").length_m
        assert s2.length_m == pytest.approx(1.1 * (tanks2 + s2.component("engines").length_m - noz2),
                                            rel=1e-10)
        core1 = s1.component("oxidiser_tank").length_m + s1.component("fuel_tank").length_m \
            + s1.component("engines").length_m
        interstage = noz2 + (1.1 * 0.65 * design.diameter_m if launcher.reusable else 0.0)
        assert s1.length_m == pytest.approx(1.1 * core1 + interstage, rel=1e-10)
        assert launcher.length_m == pytest.approx(s1.length_m + s2.length_m + launcher.upper.length_m)
        assert launcher.length_to_diameter == pytest.approx(launcher.length_m / design.diameter_m)


@pytest.mark.parametrize("reusable_flag", [True, False])
def test_mass_closure_thrust_and_flow(design, mission, reusable_flag):
    launcher = size_launcher(design, mission, reusable=reusable_flag)
    s1, s2 = launcher.stages
    assert s1.engine.thrust_sl_n == pytest.approx(design.thrust_to_weight_s1 * launcher.glom_kg * G0,
                                                  rel=1e-10)
    upper_composite = s2.wet_mass_kg + launcher.upper.mass_kg + design.payload_mass_kg
    assert s2.engine.thrust_vac_n == pytest.approx(
        design.thrust_to_weight_s2 * upper_composite * G0, rel=1e-10)
    for stage in (s1, s2):
        e = stage.engine
        assert e.mass_flow_kgps == pytest.approx(e.thrust_vac_n / (G0 * float(e.isp_s(0.0))), rel=1e-12)
    glom = s1.dry_mass_kg + s1.propellant_mass_kg + upper_composite
    assert launcher.glom_kg == pytest.approx(glom, rel=1e-12)


def test_propellant_allotments(reusable, expendable, design):
    s1 = reusable.stage1
    f = design.recovery_propellant_fraction
    assert s1.ascent_propellant_kg == pytest.approx(design.propellant_mass_s1_kg * (1 - f))
    assert s1.entry_burn_propellant_kg == pytest.approx(design.propellant_mass_s1_kg * f
                                                        * design.entry_burn_share)
    assert s1.ascent_propellant_kg + s1.entry_burn_propellant_kg + s1.landing_burn_propellant_kg \
        == pytest.approx(design.propellant_mass_s1_kg)
    e1 = expendable.stage1
    assert e1.ascent_propellant_kg == design.propellant_mass_s1_kg
    assert e1.entry_burn_propellant_kg == e1.landing_burn_propellant_kg == 0.0
    assert e1.rcs_gas_mass_kg == e1.rcs_impulse_ns == 0.0
    assert s1.reusable and not e1.reusable


def test_reusable_first_stage_heavier_than_expendable(reusable, expendable):
    assert reusable.stage1.dry_mass_kg > expendable.stage1.dry_mass_kg
    assert reusable.stage1.inert_ratio > expendable.stage1.inert_ratio
    assert reusable.stage1.length_m > expendable.stage1.length_m
    assert reusable.glom_kg > expendable.glom_kg
    recovery = sum(c.mass_kg for c in reusable.recovery_systems)
    assert 0.1 * reusable.stage1.dry_mass_kg < recovery < 0.6 * reusable.stage1.dry_mass_kg


def test_same_code_path_when_recovery_is_free(design, mission):
    """With every recovery system weighing nothing, no clearance and no reserve, the reusable
    sizing reproduces the expendable one: one code path, switched by the flag."""
    data = {"assumptions": {"sizing": {"recovery": {
        "grid_fin_mass_coefficient": 0.0, "landing_leg_mass_coefficient": 0.0,
        "heat_shield_thickness_m": 0.0, "rcs_factor": 1.0, "rcs_pitch_impulses": 0,
        "rcs_yaw_impulses": 0, "rcs_roll_impulses": 0, "grid_fin_height_factor": 0.0}}}}
    free = mission_from_mapping(data)
    d0 = design.replace(recovery_propellant_fraction=0.0)
    reu = size_launcher(d0, free, reusable=True)
    exp = size_launcher(d0, free, reusable=False)
    assert reu.glom_kg == pytest.approx(exp.glom_kg, rel=1e-9)
    assert reu.stage1.dry_mass_kg == pytest.approx(exp.stage1.dry_mass_kg, rel=1e-9)
    assert reu.length_m == pytest.approx(exp.length_m, rel=1e-12)


def test_margins_on_reusable_stage_switch(design, mission):
    off = mission_from_mapping({"assumptions": {"sizing": {"stage": {"margins_on_reusable_stage": False}}}})
    on = size_launcher(design, mission, reusable=True)
    no_margin = size_launcher(design, off, reusable=True)
    assert mass(no_margin.stage1.components, "dry_mass_margin") == 0.0
    assert no_margin.stage1.length_m < on.stage1.length_m
    assert mass(no_margin.stage2.components, "dry_mass_margin") > 0.0   # stage 2 keeps its margins


def test_assumption_override_from_toml_changes_the_sizing(design, mission, tmp_path):
    path = tmp_path / "mission.toml"
    path.write_text("[assumptions.sizing.recovery]\ngrid_fin_mass_exponent = 1.0\n")
    launcher = size_launcher(design, load_mission(path))
    assert launcher.stage1.component("grid_fins").mass_kg == pytest.approx(77.1 * design.diameter_m)


# ------------------------------------------------------------------ plausibility

def test_inert_ratios_in_real_small_launcher_band(design, paper_mission, mission):
    """docs/sizing.md: stage inert ratios ~0.08-0.15 (Electron 0.10 / 0.12), the
    reusable first stage above the expendable one: all four with the paper's engines; with
    flown engines (heavier, and the additional components scale with them) the expendable
    stages stay in the band and the reusable first stage rises above it."""
    paper = [size_launcher(design, paper_mission, reusable=r) for r in (True, False)]
    for stage in (*paper[0].stages, *paper[1].stages):
        assert 0.08 <= stage.inert_ratio <= 0.15, (stage.name, stage.inert_ratio)
    reusable, expendable = (size_launcher(design, mission, reusable=r) for r in (True, False))
    for stage in (reusable.stage2, *expendable.stages):
        assert 0.08 <= stage.inert_ratio <= 0.15, (stage.name, stage.inert_ratio)
    assert reusable.stage1.inert_ratio > expendable.stage1.inert_ratio


def _ideal_delta_v(launcher):
    s1, s2 = launcher.stages
    isp1 = 0.5 * (s1.engine.isp_s(ATM) + s1.engine.isp_s(0.0))
    m0 = launcher.glom_kg
    dv1 = G0 * isp1 * math.log(m0 / (m0 - s1.ascent_propellant_kg))
    m2 = s2.wet_mass_kg + launcher.upper.mass_kg + launcher.upper.payload_mass_kg
    dv2 = G0 * s2.engine.isp_s(0.0) * math.log(m2 / (m2 - s2.propellant_mass_kg))
    return dv1 + dv2


@pytest.mark.parametrize("reusable_flag", [True, False])
def test_lightest_design_with_orbital_delta_v_is_below_electron(design, paper_mission,
                                                               reusable_flag):
    """A 100 kg, 400 km polar methalox launcher needs ~9.4 km/s of ideal delta-v (7.67 km/s
    orbital speed plus gravity, drag and steering losses); the lightest baseline-like design
    that has it must weigh well below Electron's 13 t, and the reusable one more than the
    expendable one."""
    best = math.inf
    for p1 in np.arange(3000.0, 16001.0, 500.0):
        for p2 in np.arange(800.0, 4001.0, 200.0):
            launcher = size_launcher(design.replace(propellant_mass_s1_kg=p1,
                                                    propellant_mass_s2_kg=p2), paper_mission,
                                     reusable=reusable_flag)
            if _ideal_delta_v(launcher) >= 9400.0:
                best = min(best, launcher.glom_kg)
    assert 4000.0 < best < 13000.0 * (0.9 if reusable_flag else 0.7)


# ------------------------------------------------------------------ smoothness

def _glom_sweep(design, mission, name, values):
    return np.array([size_launcher(design.replace(**{name: v}), mission).glom_kg for v in values])


def test_glom_smooth_in_stage1_propellant(design, mission):
    glom = _glom_sweep(design, mission, "propellant_mass_s1_kg", np.linspace(11000, 13000, 201))
    d1 = np.diff(glom)
    assert np.all(d1 > 0)
    # Second differences tiny against first: no cliffs or iteration noise.
    assert np.max(np.abs(np.diff(d1))) < 1e-3 * np.mean(d1)


def test_glom_continuous_across_tank_shape_switch(design, mission):
    """Across the diameter where stage-2 tanks turn from cylinders into spheres, GLOM may
    change slope but never jump."""
    diameters = np.linspace(1.30, 1.60, 301)
    shapes = {size_launcher(design.replace(diameter_m=d), mission).stage2
              .component("oxidiser_tank").length_m < d for d in diameters[[0, -1]]}
    assert shapes == {False, True}   # tank longer than D (cylinder) at one end, a sphere at the other
    d1 = np.diff(_glom_sweep(design, mission, "diameter_m", diameters))
    assert np.max(np.abs(d1)) < 2.0 * np.median(np.abs(d1))
    assert np.max(np.abs(np.diff(d1))) < 0.2 * np.median(np.abs(d1))


def test_glom_derivative_is_stable_under_small_steps(design, mission):
    """Central differences at 1e-3 and 1e-5 relative steps agree: fixed-point noise is far
    below what finite-difference users see."""
    x0 = design.thrust_to_weight_s1

    def glom(x):
        return size_launcher(design.replace(thrust_to_weight_s1=x), mission).glom_kg

    slopes = [(glom(x0 * (1 + h)) - glom(x0 * (1 - h))) / (2 * x0 * h) for h in (1e-3, 1e-5)]
    assert slopes[1] == pytest.approx(slopes[0], rel=1e-4)


# ------------------------------------------------------------------ impossible designs

@pytest.mark.parametrize("changes, fragment", [
    ({"diameter_m": 0.0}, "diameter_m"),
    ({"diameter_m": -1.0}, "diameter_m"),
    ({"diameter_m": 0.5}, "payload envelope"),
    ({"propellant_mass_s2_kg": 0.0}, "propellant_mass_s2_kg"),
    ({"exit_pressure_s1_pa": 9e6}, "exit pressure"),
    ({"diameter_m": float("nan")}, "not finite"),
    ({"recovery_propellant_fraction": 1.0}, "recovery_propellant_fraction"),
    ({"entry_burn_share": 1.5}, "entry_burn_share"),
])
def test_design_error_for_impossible_designs(design, mission, changes, fragment):
    with pytest.raises(DesignError, match=fragment):
        size_launcher(design.replace(**changes), mission)


def test_design_error_when_nozzles_do_not_fit_the_base(design, mission):
    many = mission_from_mapping({"vehicle": {"engines_stage1": 30}})
    with pytest.raises(DesignError, match="nozzle"):
        size_launcher(design.replace(diameter_m=1.0, chamber_pressure_s1_pa=10 * ATM,
                                     exit_pressure_s1_pa=0.1 * ATM, thrust_to_weight_s1=3.0), many)


def test_design_error_when_mass_closure_diverges(design, mission):
    heavy = mission_from_mapping({"assumptions": {
        "propulsion": {"engine_set": "paper"},
        "sizing": {"engine": {"turbopump_mass_coefficient": 50.0, "turbopump_mass_exponent": 1.5}}}})
    with pytest.raises(DesignError, match="mass closure"):
        size_launcher(design.replace(thrust_to_weight_s1=5.0), heavy)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-1e7, 1e7, allow_nan=False), min_size=len(VARIABLE_NAMES),
                max_size=len(VARIABLE_NAMES)), st.floats(0.0, 1.0), st.booleans())
def test_any_finite_design_sizes_or_raises_design_error(values, blend, reusable_flag):
    """Finite inputs give a Launcher or a DesignError, never another exception. Half the
    coordinates are pulled into the physical ranges so that both outcomes are exercised."""
    mission = load_mission()
    x = []
    for name, v in zip(VARIABLE_NAMES, values):
        info = VARIABLES[name]
        inside = info.physical_lo + (info.physical_hi - info.physical_lo) * blend
        x.append(inside if abs(v) < 5e6 else v)
    design = load_design().from_array(x)
    try:
        launcher = size_launcher(design, mission, reusable=reusable_flag)
    except DesignError as exc:
        assert str(exc)
        return
    assert math.isfinite(launcher.glom_kg) and launcher.glom_kg > 0
    assert launcher.length_m > 0


def test_mass_closure_takes_few_assemblies(design, mission, monkeypatch):
    """Sizing time is the number of vehicle assemblies the mass closure needs (timed in
    experiments/bench_true_model.py, not here): Anderson-accelerated, 6 on the baseline and at
    most 8 on 200 random designs of the space when measured; plain fixed-point iteration needs more."""
    from surrogate_mdo.vehicle import sizing
    calls = []
    assemble = sizing._assemble
    monkeypatch.setattr(sizing, "_assemble", lambda *a, **k: calls.append(1) or assemble(*a, **k))
    size_launcher(design, mission)
    assert len(calls) <= 8
