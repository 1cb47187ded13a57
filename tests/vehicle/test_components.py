"""Component sizing rules (vehicle/components.py), each against a hand calculation from the
reference formulas or a numerical integration: tanks, thrust chamber and nozzle, turbopump,
fairing, RCS."""

from __future__ import annotations

import dataclasses
import math

import pytest
from scipy.integrate import quad

from surrogate_mdo.assumptions.sizing import EngineAssumptions, RecoveryAssumptions, UpperStructureAssumptions
from surrogate_mdo.inputs.mission import PayloadSpec
from surrogate_mdo.vehicle import components
from surrogate_mdo.vehicle.components import Wall

G0 = 9.80665
ATM = 101_325.0


WALL = Wall(density_kgpm3=2840.0, strength_pa=350e6, safety_factor=1.25, min_gauge_m=1e-4,
            mass_factor=1.3)


def test_tank_sphere_branch_hand_calculation():
    # 0.5 m^3 fits in a sphere of radius 0.6 m (0.905 m^3): single sphere.
    tank = components.size_tank(0.5, 0.6, WALL, ullage_pressure_pa=0.3e6, head_pa_per_m=1141 * 3 * G0)
    r = (3 * 0.5 / (4 * math.pi)) ** (1 / 3)            # 0.4924 m
    p = 0.3e6 + 1141 * 3 * G0 * 2 * r                    # liquid head over the diameter
    t = p * r * 1.25 / (2 * 350e6)
    assert tank.shape == "sphere"
    assert tank.radius_m == pytest.approx(r, rel=1e-12)
    assert tank.length_m == pytest.approx(2 * r, rel=1e-12)
    assert tank.pressure_pa == pytest.approx(p, rel=1e-12)
    assert tank.cap_thickness_m == pytest.approx(t, rel=1e-12)
    assert tank.mass_kg == pytest.approx(2840 * 1.3 * 4 * math.pi * r ** 2 * t, rel=1e-12)


def test_tank_cylinder_branch_hand_calculation():
    tank = components.size_tank(5.0, 0.6, WALL, ullage_pressure_pa=0.3e6, head_pa_per_m=0.0)
    l_cyl = (5.0 - 4 / 3 * math.pi * 0.6 ** 3) / (math.pi * 0.36)   # 3.622 m
    t_cyl = 0.3e6 * 0.6 * 1.25 / 350e6
    assert tank.shape == "cylinder"
    assert tank.cylinder_length_m == pytest.approx(l_cyl, rel=1e-12)
    assert tank.length_m == pytest.approx(l_cyl + 1.2, rel=1e-12)
    assert tank.area_m2 == pytest.approx(2 * math.pi * 0.6 * l_cyl + 4 * math.pi * 0.36, rel=1e-12)
    expected = 2840 * 1.3 * (2 * math.pi * 0.6 * l_cyl * t_cyl + 4 * math.pi * 0.36 * t_cyl / 2)
    assert tank.mass_kg == pytest.approx(expected, rel=1e-12)


def test_tank_minimum_gauge():
    wall = dataclasses.replace(WALL, min_gauge_m=2e-3)
    tank = components.size_tank(5.0, 0.6, wall, ullage_pressure_pa=0.1e6)
    assert tank.cylinder_thickness_m == tank.cap_thickness_m == 2e-3


def test_tank_shape_switch_is_continuous():
    radius = 0.6
    v_switch = 4 / 3 * math.pi * radius ** 3
    below = components.size_tank(v_switch * (1 - 1e-9), radius, WALL, 0.3e6, 1e4)
    above = components.size_tank(v_switch * (1 + 1e-9), radius, WALL, 0.3e6, 1e4)
    assert (below.shape, above.shape) == ("sphere", "cylinder")
    assert above.mass_kg == pytest.approx(below.mass_kg, rel=1e-6)
    assert above.length_m == pytest.approx(below.length_m, rel=1e-6)


def test_nozzle_and_chamber_hand_calculation():
    a = EngineAssumptions()
    r_t = 0.05                                           # D_t = 10 cm
    tc = components.size_thrust_chamber(math.pi * r_t ** 2, 25.0, 100 * ATM, a)
    assert tc.throat_radius_m == pytest.approx(0.05, rel=1e-12)
    assert tc.nozzle_length_m == pytest.approx(0.05 * 4 / math.tan(math.radians(15)), rel=1e-12)
    assert tc.nozzle_length_m == pytest.approx(0.74641, rel=1e-5)
    assert tc.exit_radius_m == pytest.approx(0.25, rel=1e-12)
    eps_c = 8.0 * 10 ** -0.6 + 1.25                     # Humble fit at 10 cm: 3.2595
    assert tc.contraction_ratio == pytest.approx(3.25950, rel=1e-5)
    assert tc.chamber_length_m == pytest.approx(1.3 / eps_c, rel=1e-12)   # L* A_t / A_c
    r_c = 0.05 * math.sqrt(eps_c)
    t_c = 100 * ATM * r_c * 1.5 / 250e6
    assert tc.chamber_thickness_m == pytest.approx(t_c, rel=1e-12)
    l_conv = (r_c - r_t) / math.tan(math.radians(30))
    area = 2 * math.pi * r_c * tc.chamber_length_m \
        + math.pi * (r_c + r_t) * math.hypot(r_c - r_t, l_conv)
    assert tc.chamber_mass_kg == pytest.approx(8000 * area * t_c, rel=1e-12)
    t_n = max(100 * ATM * r_t * 1.5 / 250e6, 1e-3)
    a_n = math.pi * (0.05 + 0.25) * math.hypot(0.2, tc.nozzle_length_m)
    assert tc.nozzle_mass_kg == pytest.approx(8000 * a_n * t_n, rel=1e-12)
    k_e = 2.5 + 2.5 * 90 / 240
    assert tc.mass_kg == pytest.approx(k_e * (tc.chamber_mass_kg + tc.nozzle_mass_kg), rel=1e-12)


@pytest.mark.parametrize("pc_atm, k_e", [(5.0, 2.5), (10.0, 2.5), (130.0, 3.75), (250.0, 5.0),
                                         (400.0, 5.0)])
def test_engine_correction_factor_stays_in_paper_range(pc_atm, k_e):
    assert components.engine_correction_factor(pc_atm * ATM, EngineAssumptions()) == pytest.approx(k_e)


def test_turbopump_hand_calculation():
    pump = components.size_pump(10.0, 1000.0, 1e7, EngineAssumptions())
    assert pump.power_w == pytest.approx(10 * 1e4 / 0.6, rel=1e-12)
    assert pump.shaft_speed_radps == pytest.approx(0.5 * 1e4 ** 0.75 / math.sqrt(0.01), rel=1e-12)
    torque = (10 * 1e4 / 0.6) / 5000.0
    assert pump.mass_kg == pytest.approx(1.5 * torque ** 0.6, rel=1e-12)


def _revolved_area(profile, x0, x1):
    def integrand(x):
        h = 1e-6
        slope = (profile(x + h) - profile(x - h)) / (2 * h)
        return 2 * math.pi * profile(x) * math.sqrt(1 + slope ** 2)
    return quad(integrand, x0, x1, limit=200)[0]


@pytest.mark.parametrize("profile", ["ogive", "cone"])
def test_fairing_area_against_numerical_surface_of_revolution(profile):
    a = dataclasses.replace(UpperStructureAssumptions(), fairing_profile=profile)
    payload = PayloadSpec(required_mass_kg=100.0, envelope_diameter_m=0.8, envelope_height_m=1.0)
    fairing = components.size_fairing(1.2, payload, 0.32, a)
    R, tip = 0.6, 0.06
    lt = fairing.nose_length_m - tip
    drop = R - tip
    if profile == "ogive":
        rho = (lt ** 2 + drop ** 2) / (2 * drop)
        def radius(s):  # s measured from the nose base
            return R - rho + math.sqrt(rho ** 2 - s ** 2)
    else:
        def radius(s):
            return R - drop * s / lt
    assert radius(0.0) == pytest.approx(R)
    assert radius(lt) == pytest.approx(tip)
    # The cylinder is as short as the envelope (adapter + payload + clearance) allows.
    depth = 0.32 + 1.0 + 0.1 - fairing.cylinder_length_m
    assert radius(depth) == pytest.approx(0.4 + 0.05, rel=1e-9)
    expected = 2 * math.pi * R * fairing.cylinder_length_m + _revolved_area(radius, 0.0, lt) \
        + 2 * math.pi * tip ** 2
    assert fairing.area_m2 == pytest.approx(expected, rel=1e-6)
    assert fairing.nose_length_m == pytest.approx(a.fairing_nose_fineness * 1.2)
    assert fairing.mass_kg == pytest.approx(4.95 * fairing.area_m2 ** 1.15, rel=1e-12)


def test_rcs_tank_and_mass_hand_calculation():
    a = RecoveryAssumptions()
    rcs = components.size_rcs(3000.0, 0.6, 18.0, 0.59, a, tank_mass_factor=1.3)
    j = 3000 * (3 * 0.36 + 324) / 12
    impulse = 6 * j * 0.1 / 9 + 4 * j * 0.05 / 9 + 4 * (3000 * 0.36 / 2) * 0.05 / 0.6
    gas = impulse / (65 * G0)
    density = 240e5 / (1.05 * 8314.462618 / 28.0134 * 293.0)       # ~ 263 kg/m^3
    volume = gas / density
    r_s = (3 * volume / (4 * math.pi)) ** (1 / 3)
    t = 240e5 * r_s * 1.5 / (2 * 880e6)
    tank = 4430 * 1.3 * 4 * math.pi * r_s ** 2 * t
    assert rcs.impulse_ns == pytest.approx(impulse, rel=1e-12)
    assert rcs.tank.shape == "sphere"
    assert rcs.tank.mass_kg == pytest.approx(tank, rel=1e-12)
    assert rcs.mass_kg == pytest.approx(2.0 * (gas + tank), rel=1e-12)
