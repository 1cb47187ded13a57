"""Component sizing rules: pressure vessels, the upper structure, thrust chambers, turbopumps
and the recovery systems, each a pure function of its own inputs (docs/sizing.md).

``sizing.size_launcher`` assembles them into a launcher and solves the mass fixed point; the
rules here know nothing of that loop, so each can be checked against its own reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from surrogate_mdo.assumptions.sizing import EngineAssumptions, RecoveryAssumptions, UpperStructureAssumptions
from surrogate_mdo.errors import DesignError
from surrogate_mdo.inputs.mission import PayloadSpec

G0 = 9.80665
R_N2 = 8314.462618 / 28.0134  # J/(kg K)


# --------------------------------------------------------------------------- pressure vessels

@dataclass(frozen=True)
class Wall:
    """A wall material with its allowable stress and the rules that turn pressure into mass."""
    density_kgpm3: float
    strength_pa: float
    safety_factor: float
    min_gauge_m: float
    mass_factor: float = 1.0

    def thickness_m(self, pressure_pa: float, radius_m: float, *, sphere: bool) -> float:
        """Thin-wall membrane stress: p R SF / sigma (cylinder), half of it for a sphere."""
        t = pressure_pa * radius_m * self.safety_factor / self.strength_pa
        return max(0.5 * t if sphere else t, self.min_gauge_m)


@dataclass(frozen=True)
class Tank:
    shape: str                   # "sphere" or "cylinder" (cylinder with hemispherical caps)
    radius_m: float
    cylinder_length_m: float     # 0 for a sphere
    length_m: float
    area_m2: float
    pressure_pa: float           # design pressure at the tank bottom
    cylinder_thickness_m: float  # 0 for a sphere
    cap_thickness_m: float
    mass_kg: float


def size_tank(volume_m3: float, max_radius_m: float, wall: Wall, ullage_pressure_pa: float,
              head_pa_per_m: float = 0.0) -> Tank:
    """A sphere if the volume fits in a sphere of ``max_radius_m``, else a cylinder of that
    radius with hemispherical caps; the two shapes coincide at the switch, so mass and length
    are continuous in the volume. Pressure = ullage + liquid head over the tank height."""
    if not (volume_m3 > 0.0 and max_radius_m > 0.0):
        raise DesignError(f"tank of volume {volume_m3:.3g} m^3 and radius {max_radius_m:.3g} m "
                          "cannot be built")
    sphere_volume = 4.0 / 3.0 * math.pi * max_radius_m ** 3
    if volume_m3 <= sphere_volume:
        radius = (3.0 * volume_m3 / (4.0 * math.pi)) ** (1.0 / 3.0)
        cyl_length = 0.0
    else:
        radius = max_radius_m
        cyl_length = (volume_m3 - sphere_volume) / (math.pi * radius ** 2)
    length = cyl_length + 2.0 * radius
    pressure = ullage_pressure_pa + head_pa_per_m * length
    cyl_area = 2.0 * math.pi * radius * cyl_length
    cap_area = 4.0 * math.pi * radius ** 2
    t_cap = wall.thickness_m(pressure, radius, sphere=True)
    t_cyl = wall.thickness_m(pressure, radius, sphere=False) if cyl_length > 0.0 else 0.0
    mass = wall.density_kgpm3 * wall.mass_factor * (cyl_area * t_cyl + cap_area * t_cap)
    return Tank("sphere" if cyl_length == 0.0 else "cylinder", radius, cyl_length, length,
                cyl_area + cap_area, pressure, t_cyl, t_cap, mass)


def cylindrical_shell_volume(height_m: float, outer_radius_m: float, thickness_m: float) -> float:
    inner = outer_radius_m - thickness_m
    return math.pi * height_m * (outer_radius_m ** 2 - inner ** 2)


def frustum_lateral_area(r1: float, r2: float, length: float) -> float:
    return math.pi * (r1 + r2) * math.sqrt((r1 - r2) ** 2 + length ** 2)


# --------------------------------------------------------------------------- upper structure

@dataclass(frozen=True)
class Fairing:
    length_m: float
    nose_length_m: float
    cylinder_length_m: float
    area_m2: float               # lateral (wetted) area
    mass_kg: float


def adapter_mass_kg(payload_mass_kg: float, a: UpperStructureAssumptions) -> float:
    return a.adapter_mass_coefficient * payload_mass_kg ** a.adapter_mass_exponent


def veb_mass_kg(dry_mass_kg: float, a: UpperStructureAssumptions) -> float:
    return a.veb_mass_coefficient * max(dry_mass_kg, 0.0) ** a.veb_mass_exponent


def _nose(radius: float, tip_radius: float, truncated_length: float, profile: str,
          envelope_radius: float) -> tuple[float, float]:
    """Lateral area of the nose without its tip cap, and how far above the nose base the
    profile still clears ``envelope_radius``."""
    drop = radius - tip_radius
    if profile == "cone":
        area = frustum_lateral_area(radius, tip_radius, truncated_length)
        depth = (radius - envelope_radius) / drop * truncated_length
        return area, min(depth, truncated_length)
    # Tangent ogive from the base radius down to the tip radius: the arc's radius rho follows
    # from passing through (truncated_length, tip_radius); area of a revolved circular arc.
    rho = (truncated_length ** 2 + drop ** 2) / (2.0 * drop)
    phi_tip = math.asin(min(truncated_length / rho, 1.0))
    area = 2.0 * math.pi * rho * ((radius - rho) * phi_tip + truncated_length)
    lift = envelope_radius - radius + rho  # envelope radius measured from the arc centre line
    depth = math.sqrt(max(rho ** 2 - lift ** 2, 0.0))
    return area, min(depth, truncated_length)


def size_fairing(diameter_m: float, payload: PayloadSpec, adapter_height_m: float,
                 a: UpperStructureAssumptions) -> Fairing:
    """Cylinder + nose (tangent ogive or cone) + hemispherical tip, at the launcher diameter.
    The cylinder is just long enough that the payload envelope, standing on the adapter, clears
    the nose profile."""
    radius = diameter_m / 2.0
    envelope_radius = payload.envelope_diameter_m / 2.0 + a.payload_radial_clearance_m
    if envelope_radius >= radius:
        raise DesignError(f"payload envelope ({payload.envelope_diameter_m:.3g} m plus clearance) "
                          f"does not fit in a {diameter_m:.3g} m fairing")
    tip = a.fairing_bluntness * radius
    nose_length = a.fairing_nose_fineness * diameter_m
    truncated = nose_length - tip
    if truncated <= 0.0 or tip >= envelope_radius:
        raise DesignError("fairing nose too blunt or too short for the payload envelope")
    nose_area, depth = _nose(radius, tip, truncated, a.fairing_profile, envelope_radius)
    needed = adapter_height_m + payload.envelope_height_m + a.payload_axial_clearance_m
    cylinder = max(needed - depth, 0.0)
    area = 2.0 * math.pi * radius * cylinder + nose_area + 2.0 * math.pi * tip ** 2
    mass = a.fairing_mass_coefficient * area ** a.fairing_mass_exponent
    return Fairing(cylinder + nose_length, nose_length, cylinder, area, mass)


# --------------------------------------------------------------------------- engines

def engine_correction_factor(chamber_pressure_pa: float, a: EngineAssumptions) -> float:
    """k_e(pc), clipped linear between the paper's 2.5 and 5 (PLACEHOLDER law, see assumptions)."""
    span = a.correction_pc_high_pa - a.correction_pc_low_pa
    x = (chamber_pressure_pa - a.correction_pc_low_pa) / span if span > 0 else 1.0
    x = min(max(x, 0.0), 1.0)
    return a.correction_factor_min + (a.correction_factor_max - a.correction_factor_min) * x


@dataclass(frozen=True)
class ThrustChamber:
    """One engine's combustion chamber and conical nozzle."""
    throat_radius_m: float
    chamber_radius_m: float
    contraction_ratio: float
    chamber_length_m: float      # cylindrical part, from L*
    convergent_length_m: float
    nozzle_length_m: float
    exit_radius_m: float
    chamber_thickness_m: float
    nozzle_thickness_m: float
    chamber_mass_kg: float       # cylinder + convergent
    nozzle_mass_kg: float
    correction_factor: float
    mass_kg: float               # k_e (chamber + nozzle)
    length_m: float              # head + chamber + convergent + nozzle


def size_thrust_chamber(throat_area_m2: float, expansion_ratio: float, chamber_pressure_pa: float,
                        a: EngineAssumptions) -> ThrustChamber:
    r_t = math.sqrt(throat_area_m2 / math.pi)
    contraction = a.contraction_coefficient * (200.0 * r_t) ** a.contraction_exponent \
        + a.contraction_offset
    r_c = r_t * math.sqrt(contraction)
    chamber_length = a.characteristic_length_m / contraction  # V_c / A_c with V_c = L* A_t
    convergent_length = (r_c - r_t) / math.tan(math.radians(a.convergent_half_angle_deg))
    r_e = r_t * math.sqrt(expansion_ratio)
    nozzle_length = (r_e - r_t) / math.tan(math.radians(a.nozzle_half_angle_deg))
    wall = Wall(a.wall_density_kgpm3, a.wall_strength_pa, a.safety_factor, a.min_gauge_m)
    t_c = wall.thickness_m(chamber_pressure_pa, r_c, sphere=False)
    t_n = wall.thickness_m(chamber_pressure_pa, r_t, sphere=False)  # throat value, kept uniform
    chamber_area = 2.0 * math.pi * r_c * chamber_length \
        + frustum_lateral_area(r_c, r_t, convergent_length)
    m_cc = wall.density_kgpm3 * chamber_area * t_c
    m_noz = wall.density_kgpm3 * frustum_lateral_area(r_t, r_e, nozzle_length) * t_n
    k_e = engine_correction_factor(chamber_pressure_pa, a)
    length = a.head_length_factor * 2.0 * r_c + chamber_length + convergent_length + nozzle_length
    return ThrustChamber(r_t, r_c, contraction, chamber_length, convergent_length, nozzle_length,
                         r_e, t_c, t_n, m_cc, m_noz, k_e, k_e * (m_cc + m_noz), length)


@dataclass(frozen=True)
class Pump:
    mass_flow_kgps: float
    pressure_rise_pa: float
    power_w: float
    shaft_speed_radps: float
    torque_nm: float
    mass_kg: float


def size_pump(mass_flow_kgps: float, density_kgpm3: float, pressure_rise_pa: float,
              a: EngineAssumptions) -> Pump:
    """Incompressible pump work; the shaft speed follows from the specific speed, and the
    turbopump mass from a torque correlation."""
    if pressure_rise_pa <= 0.0:
        raise DesignError(f"pump pressure rise {pressure_rise_pa:.3g} Pa is not positive "
                          "(tank pressure above the chamber feed pressure)")
    head = pressure_rise_pa / density_kgpm3  # g H, J/kg
    power = mass_flow_kgps * head / a.pump_efficiency
    speed = a.pump_specific_speed * head ** 0.75 / math.sqrt(mass_flow_kgps / density_kgpm3)
    torque = power / speed
    mass = a.turbopump_mass_coefficient * torque ** a.turbopump_mass_exponent
    return Pump(mass_flow_kgps, pressure_rise_pa, power, speed, torque, mass)


# --------------------------------------------------------------------------- recovery systems

@dataclass(frozen=True)
class Rcs:
    inertia_pitch_kgm2: float    # = yaw (uniform cylinder)
    inertia_roll_kgm2: float
    impulse_per_pitch_ns: float
    impulse_ns: float            # total, programmed + corrections
    gas_mass_kg: float
    tank: Tank
    mass_kg: float               # k_RCS (gas + tank)


def size_rcs(stage_mass_kg: float, radius_m: float, length_m: float, max_tank_radius_m: float,
             a: RecoveryAssumptions, tank_mass_factor: float) -> Rcs:
    """Impulse from J*omega over the thruster lever arm (L/2 in pitch and yaw, r in roll) of a
    uniform solid cylinder of the stage's separation mass; gas from I / (Isp g0); a Ti tank."""
    j_pitch = stage_mass_kg * (3.0 * radius_m ** 2 + length_m ** 2) / 12.0
    j_roll = stage_mass_kg * radius_m ** 2 / 2.0
    i_pitch = j_pitch * a.rcs_pitch_rate_radps / (length_m / 2.0)
    i_yaw = j_pitch * a.rcs_yaw_rate_radps / (length_m / 2.0)
    i_roll = j_roll * a.rcs_roll_rate_radps / radius_m
    impulse = a.rcs_pitch_impulses * i_pitch + a.rcs_yaw_impulses * i_yaw \
        + a.rcs_roll_impulses * i_roll
    gas = impulse / (a.rcs_isp_s * G0)
    density = a.rcs_pressure_pa / (a.rcs_gas_compressibility * R_N2 * a.rcs_gas_temperature_k)
    wall = Wall(a.rcs_tank_density_kgpm3, a.rcs_tank_strength_pa, a.rcs_tank_safety_factor,
                0.0, tank_mass_factor)
    # A tiny floor keeps the tank defined when no impulse is asked for.
    tank = size_tank(max(gas / density, 1e-12), max_tank_radius_m, wall, a.rcs_pressure_pa)
    return Rcs(j_pitch, j_roll, i_pitch, impulse, gas, tank, a.rcs_factor * (gas + tank.mass_kg))


def heat_shield_area_m2(radius_m: float, height_m: float, a: RecoveryAssumptions) -> float:
    return a.heat_shield_leg_factor * (2.0 * math.pi * radius_m * height_m
                                       + (1.0 - a.heat_shield_nozzle_fraction) * math.pi * radius_m ** 2)
