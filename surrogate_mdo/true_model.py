"""The true model: one full physics evaluation of a design.

    evaluate(design, mission) -> Evaluation

chains preliminary design (which calls the propulsion surfaces), aerodynamics, trajectory
(ascent, then recovery of a reusable first stage) and cost. It never raises: a design the
models cannot realise comes back with ``status == "failed"`` and a readable physical ``reason``,
its numeric outputs NaN. Any other exception is a fault of the code, not of the design: it
comes back with ``status == "error"`` and the exception with where it was raised, so that a bug
never hides among the designs that do not fly.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from surrogate_mdo.errors import DesignError
from surrogate_mdo.flight.earth import STANDARD_GRAVITY_MPS2
from surrogate_mdo.inputs import Design, Mission
from surrogate_mdo.inputs.design import VARIABLES

NAN = math.nan


@dataclass(frozen=True)
class Evaluation:
    """The flat record of one true evaluation. SI units, unless the name says otherwise."""
    status: str                                  # "ok", "failed" (physics) or "error" (a bug)
    reason: str = ""
    reusable: bool = True
    recovery_mode: str = ""                      # "downrange" or "rtls" (reusable only)
    # vehicle
    payload_kg: float = NAN
    glom_kg: float = NAN
    length_m: float = NAN
    diameter_m: float = NAN
    length_to_diameter: float = NAN
    stage1_dry_mass_kg: float = NAN
    stage2_dry_mass_kg: float = NAN
    stage1_inert_ratio: float = NAN
    stage2_inert_ratio: float = NAN
    liftoff_thrust_to_weight: float = NAN
    stage1_exit_pressure_ratio: float = NAN       # nozzle exit over launch-site ambient pressure
    stage1_separation_pressure_ratio: float = NAN  # below this ratio the flow separates
    # orbit at payload separation
    perigee_km: float = NAN
    apogee_km: float = NAN
    eccentricity: float = NAN
    inclination_deg: float = NAN
    # ascent loads
    max_q_kpa: float = NAN
    max_axial_g: float = NAN
    # stage separation
    separation_time_s: float = NAN
    separation_altitude_km: float = NAN
    separation_speed_mps: float = NAN
    separation_flight_path_deg: float = NAN
    separation_downrange_km: float = NAN
    burnout_time_s: float = NAN
    stage2_propellant_left_kg: float = NAN      # unburnt at the orbital-energy cut-off
    stage2_delta_v_reserve_mps: float = NAN     # what that propellant could still give, in vacuum
    # recovery: touchdown and descent loads are the worst over the nominal and dispersed
    # descents (the "_nominal", "_under", "_over" fields give each case)
    touchdown_speed_mps: float = NAN
    touchdown_vertical_speed_mps: float = NAN
    touchdown_horizontal_speed_mps: float = NAN
    touchdown_speed_nominal_mps: float = NAN
    touchdown_speed_under_mps: float = NAN
    touchdown_speed_over_mps: float = NAN
    descent_max_q_kpa: float = NAN
    descent_max_axial_g: float = NAN
    descent_max_heat_flux_kw_m2: float = NAN     # Sutton-Graves stagnation proxy
    landing_propellant_margin_kg: float = NAN    # least landing propellant left over the cases
    landing_delta_v_reserve_mps: float = NAN     # what that margin could still give the landed stage
    # recovery, nominal flight
    landing_downrange_km: float = NAN
    recovery_max_deceleration_g: float = NAN
    recovery_max_heat_flux_kw_m2: float = NAN
    recovery_propellant_left_kg: float = NAN
    recovery_apogee_km: float = NAN
    rcs_impulse_margin_ns: float = NAN
    entry_burn_duration_s: float = NAN
    entry_burn_end_speed_mps: float = NAN
    entry_burn_end_altitude_km: float = NAN
    landing_ignition_altitude_m: float = NAN     # 0: never lit before the ground
    landing_ignition_speed_mps: float = NAN
    landing_burn_duration_s: float = NAN
    entry_burn_propellant_kg: float = NAN        # the allotments the descent flew with
    landing_burn_propellant_kg: float = NAN
    # return to the launch site (recovery mode "rtls"; NaN downrange): great-circle distance
    # from the touchdown point to the landing site, nominal and in each dispersed descent
    landing_miss_m: float = NAN
    landing_miss_under_m: float = NAN
    landing_miss_over_m: float = NAN
    landing_miss_worst_m: float = NAN
    boostback_delta_v_mps: float = NAN
    boostback_propellant_kg: float = NAN
    boostback_duration_s: float = NAN
    boostback_ignition_predicted_miss_km: float = NAN   # vacuum impact point from the site
    boostback_cutoff_predicted_miss_km: float = NAN
    # cost
    cost_per_launch_musd: float = NAN
    price_per_launch_musd: float = NAN
    development_cost_musd: float = NAN
    # objects behind the record, for plots and reports (not part of the record)
    launcher: object = field(default=None, repr=False, compare=False)
    flight: object = field(default=None, repr=False, compare=False)
    cost: object = field(default=None, repr=False, compare=False)

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def record(self) -> dict:
        """The flat record: every field but the objects behind it."""
        return {name: getattr(self, name) for name in RECORD_FIELDS}


RECORD_FIELDS = tuple(f.name for f in dataclasses.fields(Evaluation)
                      if f.name not in ("launcher", "flight", "cost"))
# the fields only the return-to-launch-site recovery sets (NaN in the other modes)
RTLS_FIELDS = tuple(n for n in RECORD_FIELDS if n.startswith(("landing_miss_", "boostback_")))


def _outside_validity(design: Design) -> str:
    for name, info in VARIABLES.items():
        value = getattr(design, name)
        if not math.isfinite(value):
            return f"{name} is not finite"
        if not info.physical_lo <= value <= info.physical_hi:
            return (f"{name} = {value:g} {info.unit} is outside the range the models support "
                    f"[{info.physical_lo:g}, {info.physical_hi:g}]")
    return ""


def evaluate(design: Design, mission: Mission, *, reusable: bool = True,
             histories: bool = False) -> Evaluation:
    """One true-model evaluation; never raises."""
    try:
        problem = _outside_validity(design)
        if problem:
            return Evaluation("failed", problem, reusable)
        return _evaluate(design, mission, reusable, histories)
    except DesignError as exc:
        return Evaluation("failed", str(exc), reusable)
    except Exception as exc:  # noqa: BLE001 - the contract is: never raise, and tell a bug apart
        import traceback
        where = traceback.extract_tb(exc.__traceback__)[-1]
        return Evaluation("error", f"{type(exc).__name__}: {exc} (at {where.filename}:{where.lineno})",
                          reusable)


def _evaluate(design: Design, mission: Mission, reusable: bool, histories: bool) -> Evaluation:
    from surrogate_mdo.cost import estimate_cost
    from surrogate_mdo.flight.atmosphere import atmosphere
    from surrogate_mdo.flight.trajectory import fly
    from surrogate_mdo.vehicle.aerodynamics import build_tables
    from surrogate_mdo.vehicle.propulsion import ATM, separation_pressure_ratio
    from surrogate_mdo.vehicle.sizing import size_launcher

    if not reusable:
        design = design.replace(recovery_propellant_fraction=0.0)
    launcher = size_launcher(design, mission, reusable=reusable)
    tables = build_tables(launcher, mission.assumptions.aerodynamics)
    flight = fly(launcher, design, mission, tables, histories=histories)
    cost = estimate_cost(launcher, mission)
    a, rec = flight.ascent, flight.recovery
    s1, s2 = launcher.stage1, launcher.stage2
    fields = dict(
        payload_kg=design.payload_mass_kg, glom_kg=launcher.glom_kg, length_m=launcher.length_m,
        diameter_m=launcher.diameter_m, length_to_diameter=launcher.length_to_diameter,
        stage1_dry_mass_kg=s1.dry_mass_kg, stage2_dry_mass_kg=s2.dry_mass_kg,
        stage1_inert_ratio=s1.inert_ratio, stage2_inert_ratio=s2.inert_ratio,
        liftoff_thrust_to_weight=s1.engine.thrust_sl_n / (launcher.glom_kg * STANDARD_GRAVITY_MPS2),
        stage1_exit_pressure_ratio=float(s1.engine.performance.exit_pressure_pa)
        / float(atmosphere(mission.launch_site.altitude_m)[1]),
        stage1_separation_pressure_ratio=float(separation_pressure_ratio(
            s1.engine.performance, mission.assumptions.propulsion.nozzle_separation_criterion)),
        perigee_km=a.perigee_altitude_m / 1e3, apogee_km=a.apogee_altitude_m / 1e3,
        eccentricity=a.eccentricity, inclination_deg=a.inclination_deg,
        max_q_kpa=a.max_dynamic_pressure_pa / 1e3, max_axial_g=a.max_axial_load_g,
        separation_time_s=a.separation.time_s, separation_altitude_km=a.separation.altitude_m / 1e3,
        separation_speed_mps=a.separation.speed_mps,
        separation_flight_path_deg=a.separation.flight_path_angle_deg,
        separation_downrange_km=a.separation.downrange_m / 1e3, burnout_time_s=a.burnout.time_s,
        stage2_propellant_left_kg=a.stage2_propellant_left_kg,
        stage2_delta_v_reserve_mps=reserve_delta_v_mps(s2.engine.isp_s(0.0), a.burnout.mass_kg,
                                                       a.stage2_propellant_left_kg),
        cost_per_launch_musd=cost.cost_per_launch_musd,
        price_per_launch_musd=cost.price_per_launch_musd,
        development_cost_musd=cost.development_total_musd,
    )
    if rec is not None:
        nominal = rec.case("nominal")
        fields.update(
            touchdown_speed_mps=rec.worst_touchdown_speed_mps,
            touchdown_vertical_speed_mps=rec.worst_touchdown_vertical_speed_mps,
            touchdown_horizontal_speed_mps=rec.worst_touchdown_horizontal_speed_mps,
            **{f"touchdown_speed_{c.case}_mps": c.touchdown_speed_mps for c in rec.cases},
            descent_max_q_kpa=rec.max_dynamic_pressure_pa / 1e3,
            descent_max_axial_g=rec.max_axial_load_g,
            descent_max_heat_flux_kw_m2=rec.worst_max_heat_flux_w_m2 / 1e3,
            landing_propellant_margin_kg=rec.landing_propellant_margin_kg,
            landing_delta_v_reserve_mps=reserve_delta_v_mps(
                s1.engine.isp_s(ATM), s1.dry_mass_kg + rec.landing_propellant_margin_kg,
                rec.landing_propellant_margin_kg),
            landing_downrange_km=rec.landing_downrange_m / 1e3,
            recovery_max_deceleration_g=rec.max_deceleration_g,
            recovery_max_heat_flux_kw_m2=rec.max_heat_flux_w_m2 / 1e3,
            recovery_propellant_left_kg=rec.propellant_left_kg,
            recovery_apogee_km=rec.apogee_altitude_m / 1e3,
            rcs_impulse_margin_ns=rec.rcs_impulse_margin_ns,
            entry_burn_duration_s=nominal.entry_burn_duration_s,
            entry_burn_end_speed_mps=nominal.entry_burn_end_speed_mps,
            entry_burn_end_altitude_km=nominal.entry_burn_end_altitude_m / 1e3,
            landing_ignition_altitude_m=nominal.landing_ignition_altitude_m,
            landing_ignition_speed_mps=nominal.landing_ignition_speed_mps,
            landing_burn_duration_s=nominal.landing_burn_duration_s,
            entry_burn_propellant_kg=rec.entry_burn_propellant_kg,
            landing_burn_propellant_kg=rec.landing_burn_propellant_kg)
        if rec.boostback is not None:
            b = rec.boostback
            fields.update(
                landing_miss_m=rec.miss_m, landing_miss_worst_m=rec.worst_miss_m,
                **{f"landing_miss_{c.case}_m": c.miss_m for c in rec.cases if c.case != "nominal"},
                boostback_delta_v_mps=b.delta_v_mps, boostback_propellant_kg=b.propellant_kg,
                boostback_duration_s=b.duration_s,
                boostback_ignition_predicted_miss_km=b.ignition_predicted_miss_m / 1e3,
                boostback_cutoff_predicted_miss_km=b.cutoff_predicted_miss_m / 1e3)
    for name, value in fields.items():
        if not math.isfinite(value):
            return Evaluation("failed", f"non-finite {name}", reusable)
    return Evaluation("ok", "", reusable, mission.recovery.mode if reusable else "",
                      launcher=launcher, flight=flight, cost=cost,
                      **{k: float(v) for k, v in fields.items()})


def reserve_delta_v_mps(isp_s: float, mass_kg: float, propellant_kg: float) -> float:
    """The velocity change that ``propellant_kg`` left in a stage of ``mass_kg`` (that propellant
    included) could still give it (Tsiolkovsky): a flight-performance reserve in the unit a
    launcher designer budgets it in."""
    return float(isp_s * STANDARD_GRAVITY_MPS2 * math.log(mass_kg / (mass_kg - propellant_kg)))
