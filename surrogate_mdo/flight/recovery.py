"""The recovery of the first stage, then the powered descent to touchdown (descent.py), flown
nominally and again for each dispersed case of the mission, with the same guidance.

Downrange (``recovery.mode = "downrange"``): ballistic arc to apogee, flip-over, ballistic arc
tail first to the entry-burn altitude. Return to the launch site (``"rtls"``): coast, flip-over,
boostback burn to the landing site, turn, steered ballistic arc (boostback.py); its descent is
steered towards the site by the grid fins.

``_Arcs`` flies the phases before the entry burn, and every descent starts from the state at
the entry-burn ignition, the one the dispersed cases share.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from surrogate_mdo.errors import DesignError
from surrogate_mdo.flight import kernel as K
from surrogate_mdo.flight.boostback import (Boostback, fly_boostback, miss_distance_m,
                                            set_landing_site)
from surrogate_mdo.flight.descent import (CASES, GROUND_TOLERANCE_M, PROPELLANT_TOLERANCE_KG,
                                          Descent, DescentPlan, PhaseRunner, dispersions,
                                          fly_descent)
from surrogate_mdo.flight.propagator import (G0, HISTORY_ROWS, Propagator, StateSummary,
                                             frame_params, phase_params)
from surrogate_mdo.inputs import Design, Mission
from surrogate_mdo.vehicle import aerodynamics as aero
from surrogate_mdo.vehicle.launcher import Launcher
from surrogate_mdo.vehicle.components import size_rcs

DESCENT_ROWS = 2000   # history rows of a dispersed descent (its peaks are read from them)


@dataclass(frozen=True)
class Recovery:
    """The recovery: the nominal flight (touchdown, the fields before ``cases``) and every
    descent flown (``cases``, the nominal one first). The properties read the worst case."""
    touchdown: StateSummary
    touchdown_vertical_speed_mps: float
    touchdown_horizontal_speed_mps: float
    landing_downrange_m: float
    max_deceleration_g: float
    max_heat_flux_w_m2: float       # Sutton-Graves stagnation proxy
    propellant_left_kg: float
    apogee_altitude_m: float
    flip_rcs_impulse_ns: float
    rcs_impulse_margin_ns: float    # carried minus used by the flip
    entry_burn_start_altitude_m: float
    landing_burn_start_altitude_m: float
    events: tuple[str, ...]          # what happened, in order (nominal flight)
    cases: tuple[Descent, ...] = ()
    before_entry_max_dynamic_pressure_pa: float = 0.0
    before_entry_max_axial_load_g: float = 0.0
    mode: str = "downrange"
    boostback: Boostback | None = None    # RTLS only
    entry_burn_propellant_kg: float = 0.0
    landing_burn_propellant_kg: float = 0.0

    @property
    def miss_m(self) -> float:
        """RTLS: the nominal touchdown's distance from the landing site (NaN downrange)."""
        return self.case("nominal").miss_m

    @property
    def worst_miss_m(self) -> float:
        return max(c.miss_m for c in self.cases)

    @property
    def touchdown_speed_mps(self) -> float:
        return math.hypot(self.touchdown_vertical_speed_mps, self.touchdown_horizontal_speed_mps)

    def case(self, name: str) -> Descent:
        return next(c for c in self.cases if c.case == name)

    @property
    def worst_touchdown_speed_mps(self) -> float:
        return max(c.touchdown_speed_mps for c in self.cases)

    @property
    def worst_touchdown_vertical_speed_mps(self) -> float:
        return max(c.touchdown_vertical_speed_mps for c in self.cases)

    @property
    def worst_touchdown_horizontal_speed_mps(self) -> float:
        return max(c.touchdown_horizontal_speed_mps for c in self.cases)

    @property
    def max_dynamic_pressure_pa(self) -> float:
        """Highest dynamic pressure of the descent, over every case flown."""
        return max([self.before_entry_max_dynamic_pressure_pa]
                   + [c.max_dynamic_pressure_pa for c in self.cases])

    @property
    def max_axial_load_g(self) -> float:
        """Highest axial load factor of the descent, over every case flown."""
        return max([self.before_entry_max_axial_load_g] + [c.max_axial_load_g for c in self.cases])

    @property
    def worst_max_heat_flux_w_m2(self) -> float:
        return max(c.max_heat_flux_w_m2 for c in self.cases)

    @property
    def landing_propellant_margin_kg(self) -> float:
        """Least landing propellant left over the cases (0: one of them spent it all)."""
        return min(c.landing_propellant_left_kg for c in self.cases)


class _Arcs(PhaseRunner):
    """The unpowered phases before the entry burn, on the nominal propagator."""

    def __init__(self, prop: Propagator, base, ta, t_limit: float):
        super().__init__(prop, ta, t_limit, events=["separation"])
        self.base = base

    def arc(self, name, config, control, event, value) -> None:
        P = phase_params(self.base, config=config, control=control)
        self.coast(name, P, event, value, step=self.ta.ballistic_step_s)


class _Turns:
    """The RCS turns of one recovery: each an instantaneous attitude change whose cold gas
    (the flip-over impulse at the stage's mass then) leaves the stage."""

    def __init__(self, arcs: _Arcs, launcher: Launcher, mission: Mission):
        self.arcs, self.launcher, self.mission = arcs, launcher, mission
        self.impulse_ns = 0.0

    def __call__(self, name: str) -> None:
        prop = self.arcs.prop
        impulse = flip_over_impulse_ns(prop.y[6], self.launcher, self.mission)
        prop.y[6] -= impulse / (self.mission.assumptions.sizing.recovery.rcs_isp_s * G0)
        self.impulse_ns += impulse
        self.arcs.events.append(name)


def _downrange_arcs(arcs: _Arcs, turns: _Turns, design: Design) -> float:
    """The phases before the entry burn, downrange; returns the apogee altitude."""
    prop = arcs.prop
    # 2. first ballistic arc, nose first, to apogee
    if prop.y[1] > 0.0:
        arcs.arc("ballistic arc 1", aero.STAGE1_CLEAN, K.CTRL_ZERO, K.EV_APOGEE, 0.0)
    apogee = prop.altitude
    # 3. flip-over by the RCS at apogee (instantaneous attitude change), 4. grid fins out
    turns("flip-over")
    # 5. second ballistic arc, tail first, down to the entry-burn altitude
    if prop.altitude > design.entry_burn_altitude_m:
        arcs.arc("ballistic arc 2", aero.STAGE1_FINS, K.CTRL_RETRO, K.EV_ALTITUDE_BELOW,
                 design.entry_burn_altitude_m)
    return apogee


def fly_recovery(launcher: Launcher, mission: Mission, tables, aero_stack, frame, ta, sep_time,
                 sep_state, stage1_mass, design: Design):
    s1 = launcher.stage1
    y0 = sep_state.copy()
    y0[6] = stage1_mass
    prop = Propagator(tables, aero_stack, frame, y0, sep_time, HISTORY_ROWS)
    base = frame_params(frame)
    base[K.P_SREF] = launcher.reference_area_m2
    base[K.P_NOSE_RADIUS] = launcher.diameter_m / 2.0
    base[K.P_HEAT_K] = ta.heat_flux_coefficient
    rtls = mission.recovery.mode == "rtls"
    if rtls:
        set_landing_site(base, frame, mission)
    t_limit = sep_time + ta.max_flight_time_s
    arcs = _Arcs(prop, base, ta, t_limit)
    turns = _Turns(arcs, launcher, mission)
    prop.start_row("separation", phase_params(base, config=aero.STAGE1_CLEAN, control=K.CTRL_ZERO))
    entry_kg, landing_kg = s1.entry_burn_propellant_kg, s1.landing_burn_propellant_kg
    boost = None
    if rtls:
        allotment = entry_kg + landing_kg
        boost = fly_boostback(arcs, base, s1.engine.scaled(mission.vehicle.boostback_burn_engines_stage1),
                              allotment, design, mission, turns)
        left = allotment - boost.propellant_kg
        if boost.allotment_spent or left <= PROPELLANT_TOLERANCE_KG:
            # none left (not a rounding residue: a burn whose mass cut starts at or below
            # the stage's mass would never see its end event)
            left = 0.0
        entry_kg = left * design.entry_burn_share
        landing_kg = left - entry_kg
    else:
        apogee = _downrange_arcs(arcs, turns, design)
    if arcs.landed or prop.altitude <= GROUND_TOLERANCE_M:
        raise DesignError("the first stage reached the ground before its entry burn")
    before = prop.rows()
    if rtls:
        apogee = float(before[:, K.H_ALT].max())
    entry_time, entry_state, entry_altitude = prop.t, prop.y.copy(), prop.altitude
    # 6.-9. the descent: nominal on this propagator (its history), then each dispersed case
    steer = rtls and mission.recovery.grid_fin_steering
    plan = DescentPlan(base, s1.engine.scaled(mission.vehicle.entry_burn_engines_stage1),
                       s1.engine.scaled(mission.vehicle.landing_burn_engines_stage1),
                       entry_kg, landing_kg, t_limit,
                       aero_control=K.CTRL_STEERED if steer else K.CTRL_RETRO,
                       site_miss=(lambda y: miss_distance_m(y, base)) if rtls else None)
    planned_throttle = 1.0 - design.landing_throttle_margin
    cases = []
    for case in dispersions(mission, entry_state[6]):
        p = prop if case.name == "nominal" else Propagator(
            tables, aero_stack, frame, entry_state, entry_time, DESCENT_ROWS)
        cases.append(fly_descent(p, plan, case, ta, planned_throttle))
    assert tuple(c.case for c in cases) == CASES
    nominal = cases[0]
    rows = prop.rows()
    recovery = Recovery(
        touchdown=nominal.touchdown,
        touchdown_vertical_speed_mps=nominal.touchdown_vertical_speed_mps,
        touchdown_horizontal_speed_mps=nominal.touchdown_horizontal_speed_mps,
        landing_downrange_m=nominal.touchdown.downrange_m,
        max_deceleration_g=float(rows[:, K.H_ACCEL_G].max()),
        max_heat_flux_w_m2=float(rows[:, K.H_HEAT].max()),
        propellant_left_kg=nominal.entry_propellant_left_kg + nominal.landing_propellant_left_kg,
        apogee_altitude_m=apogee, flip_rcs_impulse_ns=float(turns.impulse_ns),
        rcs_impulse_margin_ns=float(s1.rcs_impulse_ns - turns.impulse_ns),
        entry_burn_start_altitude_m=float(entry_altitude),
        landing_burn_start_altitude_m=nominal.landing_ignition_altitude_m,
        events=tuple(arcs.events) + nominal.events, cases=tuple(cases),
        before_entry_max_dynamic_pressure_pa=float(before[:, K.H_Q].max()),
        before_entry_max_axial_load_g=float(before[:, K.H_AXIAL_G].max()),
        mode=mission.recovery.mode, boostback=boost, entry_burn_propellant_kg=float(entry_kg),
        landing_burn_propellant_kg=float(landing_kg))
    return recovery, prop


def flip_over_impulse_ns(mass_kg: float, launcher: Launcher, mission: Mission) -> float:
    """RCS impulse of the flip-over (a start and a stop pitch impulse), by the sizing module's
    impulse model at the stage's actual mass."""
    s = mission.assumptions.sizing
    radius = launcher.diameter_m / 2.0
    rcs = size_rcs(mass_kg, radius, launcher.stage1.length_m, radius - s.tanks.radial_clearance_m,
                   s.recovery, s.tanks.fittings_factor)
    return 2.0 * rcs.impulse_per_pitch_ns
