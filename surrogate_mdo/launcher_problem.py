"""The one place where the rocket meets the optimizer: the launcher MDO as a pymoo ``Problem``.

Objectives (pymoo minimises, so the payload is negated):

=====  ===============================  ======  ==========================================
index  objective                        unit    meaning
=====  ===============================  ======  ==========================================
0      payload to the target orbit      kg      maximised (F0 = -payload); a design variable
1      cost per launch                  M$      minimised (TRANSCOST-type model)
2      first-stage touchdown speed      m/s     minimised (reusable variant only; worst case)
=====  ===============================  ======  ==========================================

Inequality constraints ``G <= 0``, each a continuous, normalised measure of how far it is from
being met (limits from the mission):

* ``perigee``: (target altitude - tolerance - perigee) / 100 km;
* ``eccentricity``: (e - e_max) / e_max;
* ``inclination``: (|i - i*| - tolerance) / tolerance;
* ``max_q``: (max dynamic pressure - limit) / limit;
* ``axial_load``: (max axial load factor - limit) / limit;
* ``length_to_diameter``: (L/D - limit) / limit;
* ``flow_separation``: (r_sep - pe/pa) / r_sep, pe/pa the stage-1 nozzle's exit over the
  launch site's ambient pressure and r_sep the ratio below which the flow separates inside
  it (Schmucker's criterion by default, ``assumptions.propulsion.nozzle_separation_criterion``):
  an over-expanded sea-level nozzle separates asymmetrically and side loads break it;
* ``payload``: (required payload - payload) / required payload (exact: a design variable);
* ``touchdown``: (vertical touchdown speed - critical speed) / critical speed (reusable only);
* ``descent_max_q``, ``descent_axial_load``: the first stage's descent, from separation to
  touchdown, against the mission's descent limits, as for the ascent (reusable only);
* ``landing_miss``: (miss distance - tolerance) / tolerance, the great-circle distance from
  the touchdown point to the landing site (return-to-launch-site mode only; the worst of the
  descents when the grid fins steer them, the nominal one otherwise).

The touchdown objective and every recovery constraint read the worst of the descents the
recovery flies: the nominal one and the mission's dispersed cases.

Three met measures are deepened by a reserve (``ConstraintCheck.reserve``), because guidance
holds their values at the target whenever it can: every design that reaches orbit sits at the
target perigee with a circular orbit, whatever propellant its upper stage has left, and every
landing burn ends at the same cut-off speed. A surrogate of the bare value sees a flat feasible
side and a hinge at the limit (on the launcher the perigee GP ranked the next batch with a
Kendall tau of 0.07-0.20). So a met ``perigee`` and ``eccentricity`` measure goes down by the
upper stage's delta-v reserve (``Evaluation.stage2_delta_v_reserve_mps``) over the delta-v worth
one unit of it (``orbit_reserve_scales_mps``: 28 m/s per 100 km of perigee at 400 km), and a met
``touchdown`` measure by the landing delta-v reserve over the critical speed. A violated measure
is untouched, so the sign of every g, the feasible set and pymoo's constraint violation (the sum
of the positive parts) are those of the bare values.

The measures go to the optimizer as they are: a suborbital design's perigee thousands of
kilometres below the target gives a g in the tens. The optimizer's constraint GPs model each
measure's bilog, sign(g) ln(1 + |g|) (``surrogate_mdo.optimizer.GP.constraint_warp``), so such
designs do not swamp the boundary g = 0, as they would a GP of the bare values.

A true evaluation that fails (see ``surrogate_mdo.true_model.evaluate``) returns NaN rows with
status "failed" and its physical reason, the optimizer's failure convention: it is infeasible,
archived with its reason, and never enters a regression target. An unexpected exception in the
models comes back with status "error" (a bug, counted apart). Every evaluation also hands the
optimizer the true model's flat record as ``out["record"]``, which the archive keeps, so that
tables and plots never evaluate again.

The expendable variant has no recovery variables (they are fixed, the recovery propellant at
zero) and no touchdown objective or constraint. The mission's recovery mode selects the design
space (the return-to-launch-site space adds the boostback's variables) and, for RTLS, adds the
miss-distance constraint.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pymoo.core.problem import Problem

from surrogate_mdo.flight.earth import EQUATORIAL_RADIUS_M
from surrogate_mdo.flight.orbit import circular_speed
from surrogate_mdo.inputs import RECOVERY_VARIABLES, RTLS_VARIABLES, Design, DesignSpace, Mission
from surrogate_mdo.true_model import Evaluation, evaluate

PERIGEE_SCALE_KM = 100.0


@dataclass(frozen=True)
class Output:
    name: str
    unit: str
    description: str


@dataclass(frozen=True)
class ConstraintCheck:
    """One constraint of one design: ``value`` must be ``sense`` ("<=" or ">=") ``limit``.
    ``g`` is the optimizer's measure, (value - limit) / scale for "<=" and
    (limit - value) / scale for ">=": negative or zero when met; ``margin`` is that measure
    times -scale, in the value's unit, positive when met.

    ``reserve`` (>= 0, in units of g) deepens a met g by how far the design is inside the limit
    beyond what the value shows: where guidance holds the value at its target whenever it can
    (the perigee of every design that reaches orbit), the value alone is flat across the whole
    feasible side, and a surrogate sees only a hinge at the limit. A violated g is untouched, so
    the sign of g, and the feasible set, do not depend on it."""

    name: str
    unit: str
    value: float
    sense: str
    limit: float
    scale: float
    reserve: float = 0.0

    @property
    def _shortfall(self):
        sign = 1.0 if self.sense == "<=" else -1.0
        return sign * (np.asarray(self.value, float) - self.limit) / self.scale

    @property
    def g(self):
        d = self._shortfall
        return np.where(d > 0.0, d, d - self.reserve)

    @property
    def margin(self) -> float:
        return float(-self._shortfall * self.scale)

    @property
    def met(self) -> bool:
        return bool(self.g <= 0.0)


OBJECTIVES = (Output("payload_kg", "kg", "payload to the target orbit, maximised"),
              Output("cost_per_launch_musd", "M$", "cost per launch, minimised"),
              Output("touchdown_speed_mps", "m/s",
                     "first-stage touchdown speed, worst of the nominal and dispersed descents, "
                     "minimised"))
RECOVERY_CONSTRAINTS = ("touchdown", "descent_max_q", "descent_axial_load")
CONSTRAINTS = ("perigee", "eccentricity", "inclination", "max_q", "axial_load",
               "length_to_diameter", "flow_separation", "payload") + RECOVERY_CONSTRAINTS
RTLS_CONSTRAINTS = ("landing_miss",)   # after CONSTRAINTS, in the rtls recovery mode


class LauncherProblem(Problem):
    """pymoo problem over the design space; ``reusable=False`` gives the expendable variant."""

    def __init__(self, mission: Mission, space: DesignSpace, reusable: bool = True):
        mode = mission.recovery.mode
        if reusable and space.mode != mode:
            raise ValueError(f"the mission's recovery mode is {mode!r} but the design space is "
                             f"the {space.mode!r} one (load it with load_design_space(mode=...))")
        self.mission = mission
        self.space = space
        self.reusable = reusable
        self.rtls = reusable and mode == "rtls"
        names = [n for n in space.names
                 if reusable or n not in RECOVERY_VARIABLES + RTLS_VARIABLES]
        self.variables = tuple(names)
        self.objectives = OBJECTIVES if reusable else OBJECTIVES[:2]
        self.constraints = (CONSTRAINTS + (RTLS_CONSTRAINTS if self.rtls else ()) if reusable
                            else CONSTRAINTS[:-len(RECOVERY_CONSTRAINTS)])
        idx = [space.names.index(n) for n in names]
        super().__init__(n_var=len(names), n_obj=len(self.objectives),
                         n_ieq_constr=len(self.constraints),
                         xl=space.lower[idx], xu=space.upper[idx])
        self._fixed = space.baseline().replace(recovery_propellant_fraction=0.0) \
            if not reusable else space.baseline()
        self._payload_index = names.index("payload_mass_kg")

    # --- mapping between the optimizer's vectors and the rocket's designs ---
    def design(self, x) -> Design:
        x = np.asarray(x, float)
        if x.shape != (self.n_var,):
            raise ValueError(f"a design vector of this problem has {self.n_var} values "
                             f"({', '.join(self.variables)}); got shape {x.shape}")
        return self._fixed.replace(**{n: float(v) for n, v in zip(self.variables, x)})

    def vector(self, design: Design) -> np.ndarray:
        return np.array([getattr(design, n) for n in self.variables])

    # --- the outputs ---
    def constraint_checks(self, e: Evaluation) -> list[ConstraintCheck]:
        """Each constraint of a successful evaluation in the designer's terms: the value, the
        limit, and the scale that G is measured in (the order of ``constraints``)."""
        m = self.mission
        o, lim = m.orbit, m.limits
        dv_perigee, dv_eccentricity = orbit_reserve_scales_mps(o.altitude_m, o.eccentricity_max)
        dv = e.stage2_delta_v_reserve_mps
        checks = [
            ConstraintCheck("perigee", "km", e.perigee_km, ">=",
                            o.altitude_m / 1e3 - o.perigee_tolerance_m / 1e3, PERIGEE_SCALE_KM,
                            reserve=dv / dv_perigee),
            ConstraintCheck("eccentricity", "-", e.eccentricity, "<=", o.eccentricity_max, o.eccentricity_max,
                            reserve=dv / dv_eccentricity),
            ConstraintCheck("inclination", "deg off target", abs(e.inclination_deg - o.inclination_deg), "<=",
                            o.inclination_tolerance_deg, o.inclination_tolerance_deg),
            ConstraintCheck("max_q", "Pa", e.max_q_kpa * 1e3, "<=", lim.max_dynamic_pressure_pa,
                            lim.max_dynamic_pressure_pa),
            ConstraintCheck("axial_load", "g", e.max_axial_g, "<=", lim.max_axial_load_g, lim.max_axial_load_g),
            ConstraintCheck("length_to_diameter", "-", e.length_to_diameter, "<=", lim.max_length_to_diameter,
                            lim.max_length_to_diameter),
            ConstraintCheck("flow_separation", "pe/pa at sea level", e.stage1_exit_pressure_ratio, ">=",
                            e.stage1_separation_pressure_ratio, e.stage1_separation_pressure_ratio),
            self._payload_check(e.payload_kg)]
        if self.reusable:   # the worst of the descents flown, never the ascent
            v_crit = m.recovery.critical_touchdown_speed_mps
            checks += [
                ConstraintCheck("touchdown", "m/s vertical", e.touchdown_vertical_speed_mps, "<=",
                                v_crit, v_crit, reserve=e.landing_delta_v_reserve_mps / v_crit),
                ConstraintCheck("descent_max_q", "Pa", e.descent_max_q_kpa * 1e3, "<=",
                                lim.descent_max_dynamic_pressure_pa,
                                lim.descent_max_dynamic_pressure_pa),
                ConstraintCheck("descent_axial_load", "g", e.descent_max_axial_g, "<=",
                                lim.descent_max_axial_load_g, lim.descent_max_axial_load_g)]
        if self.rtls:   # steered descents all aim at the site; an unsteered one only nominally
            r = m.recovery
            miss = e.landing_miss_worst_m if r.grid_fin_steering else e.landing_miss_m
            checks.append(ConstraintCheck("landing_miss", "m from the landing site", miss, "<=",
                                          r.landing_miss_tolerance_m, r.landing_miss_tolerance_m))
        return checks

    def outputs(self, e: Evaluation) -> tuple[np.ndarray, np.ndarray]:
        """F and G rows of one evaluation (NaN when it failed)."""
        n_f, n_g = self.n_obj, self.n_ieq_constr
        if not e.ok:
            return np.full(n_f, np.nan), np.full(n_g, np.nan)
        f = [-e.payload_kg, e.cost_per_launch_musd]
        if self.reusable:
            f.append(e.touchdown_speed_mps)
        g = [c.g for c in self.constraint_checks(e)]
        return np.array(f, float), np.array(g, float)

    def _payload_check(self, payload_kg) -> ConstraintCheck:
        required = self.mission.payload.required_mass_kg
        return ConstraintCheck("payload", "kg", payload_kg, ">=", required, required)

    def _payload_constraint(self, payload_kg):
        return self._payload_check(payload_kg).g

    def exact_outputs(self, X) -> dict[int, np.ndarray]:
        """The payload objective and constraint are the payload design variable itself."""
        payload = np.asarray(X, float)[:, self._payload_index]
        return {0: -payload, self.n_obj + CONSTRAINTS.index("payload"): self._payload_constraint(payload)}

    def _evaluate(self, X, out, *args, **kwargs):
        F = np.empty((len(X), self.n_obj))
        G = np.empty((len(X), self.n_ieq_constr))
        status, error, record = [], [], []
        for i, x in enumerate(np.atleast_2d(X)):
            e = self.evaluate_design(x)
            F[i], G[i] = self.outputs(e)
            status.append(e.status)
            error.append(e.reason)
            record.append(e.record())
        out["F"], out["G"] = F, G
        out["status"], out["error"] = np.array(status, dtype=object), np.array(error, dtype=object)
        out["record"] = np.array(record, dtype=object)

    def evaluate_design(self, x, histories: bool = False) -> Evaluation:
        """The full true-model record of one optimizer vector."""
        return evaluate(self.design(x), self.mission, reusable=self.reusable, histories=histories)


def orbit_reserve_scales_mps(altitude_m: float, eccentricity_max: float) -> tuple[float, float]:
    """The velocity changes worth one unit of the perigee and of the eccentricity measure at the
    target circular orbit (textbook small-change relations of a near-circular orbit): a
    tangential dv at apogee raises the perigee by 4 r dv / v and changes e by 2 dv / v. So the
    upper stage's reserve and a perigee shortfall are measured on one scale across the limit."""
    r = EQUATORIAL_RADIUS_M + altitude_m
    v = circular_speed(r)
    return v * PERIGEE_SCALE_KM * 1e3 / (4.0 * r), v * eccentricity_max / 2.0


def natural_objectives(F: np.ndarray) -> np.ndarray:
    """Objectives in their natural senses (payload positive again)."""
    F = np.array(F, float, copy=True)
    F[:, 0] = -F[:, 0]
    return F
