"""The adapter between the launcher and the optimizer: objectives, constraints, failures."""

import numpy as np
import pytest

from surrogate_mdo.inputs import RECOVERY_VARIABLES, load_design_space, load_mission
from surrogate_mdo.launcher_problem import (CONSTRAINTS, ConstraintCheck, LauncherProblem,
                                            natural_objectives)
from surrogate_mdo.optimizer.evaluation import evaluate_design
from surrogate_mdo.true_model import evaluate, reserve_delta_v_mps

MISSION = load_mission()
SPACE = load_design_space()


@pytest.fixture(scope="module")
def problem():
    return LauncherProblem(MISSION, SPACE)


def test_dimensions_and_bounds(problem):
    assert problem.n_var == len(SPACE.names) and problem.n_obj == 3
    assert problem.n_ieq_constr == len(CONSTRAINTS)
    np.testing.assert_array_equal(problem.xl, SPACE.lower)
    np.testing.assert_array_equal(problem.xu, SPACE.upper)


def test_baseline_objectives_and_constraints(problem):
    x = problem.vector(SPACE.baseline())
    out = problem.evaluate(x[None, :], return_as_dictionary=True)
    e = evaluate(SPACE.baseline(), MISSION)
    F, G = out["F"][0], out["G"][0]
    assert F[0] == -e.payload_kg and F[1] == e.cost_per_launch_musd
    assert F[2] == e.touchdown_speed_mps
    assert np.all(G <= 0), dict(zip(CONSTRAINTS, G))  # the baseline meets every constraint
    o = MISSION.orbit
    r = 6378137.0 + o.altitude_m
    dv_per_100_km = np.sqrt(3.986004418e14 / r) * 1e5 / (4 * r)   # d(r_p) = 4 r dv / v
    shortfall = (o.altitude_m - o.perigee_tolerance_m) / 1e5 - e.perigee_km / 100
    assert shortfall < 0 < e.stage2_delta_v_reserve_mps
    assert G[0] == pytest.approx(shortfall - e.stage2_delta_v_reserve_mps / dv_per_100_km)
    assert natural_objectives(out["F"])[0, 0] == e.payload_kg


def test_the_reserve_is_the_rocket_equation():
    assert reserve_delta_v_mps(300.0, 1000.0, 100.0) == pytest.approx(300.0 * 9.80665 * np.log(1000 / 900))
    assert reserve_delta_v_mps(300.0, 1000.0, 0.0) == 0.0


def test_a_reserve_deepens_only_a_met_measure():
    met = ConstraintCheck("perigee", "km", 400.0, ">=", 395.0, 100.0, reserve=2.0)
    missed = ConstraintCheck("perigee", "km", 300.0, ">=", 395.0, 100.0, reserve=2.0)
    assert met.g == pytest.approx(-0.05 - 2.0) and met.margin == pytest.approx(5.0)
    assert missed.g == pytest.approx(0.95) and not missed.met


def test_the_orbit_and_touchdown_measures_have_no_flat_side(problem):
    """Guidance holds the perigee at its target and the landing burn ends at its cut-off speed
    whenever they can, so the bare measures are flat on the feasible side; with the reserves
    they fall steadily through the limit."""
    base = SPACE.baseline()
    g_orbit = [problem.outputs(evaluate(base.replace(payload_mass_kg=p), MISSION))[1][0]
               for p in (80.0, 100.0, 110.0, 140.0)]   # the limit lies between 100 and 110 kg
    assert g_orbit[1] < 0 < g_orbit[2]
    assert np.all(np.diff(g_orbit) > 0) and g_orbit[1] - g_orbit[0] > 0.5   # 20 kg: ~200 m/s
    touchdown = CONSTRAINTS.index("touchdown")
    g_land = [problem.outputs(evaluate(base.replace(entry_burn_share=s), MISSION))[1][touchdown]
              for s in (0.3, 0.45, 0.6, 0.75)]   # the limit lies between 0.45 and 0.6
    assert g_land[1] < 0 < g_land[2]
    assert np.all(np.diff(g_land) > 0) and g_land[1] - g_land[0] > 0.5


def test_constraint_measures_grow_with_the_violation(problem):
    base = SPACE.baseline()
    g_heavy = [problem.outputs(evaluate(base.replace(payload_mass_kg=p), MISSION))[1][0]
               for p in (130.0, 150.0, 170.0)]   # the baseline carries about 20 kg spare
    assert 0 < g_heavy[0] < g_heavy[1] < g_heavy[2]  # perigee shortfall, continuous
    touchdown = CONSTRAINTS.index("touchdown")
    g_short = [problem.outputs(evaluate(base.replace(entry_burn_share=s), MISSION))[1][touchdown]
               for s in (0.89, 0.90, 0.91)]   # ever less landing propellant
    assert 0 < g_short[0] < g_short[1] < g_short[2]


def test_exact_outputs_equal_the_true_ones(problem):
    x = problem.vector(SPACE.baseline().replace(payload_mass_kg=120.0))
    exact = problem.exact_outputs(x[None, :])
    out = problem.evaluate(x[None, :], return_as_dictionary=True)
    FG = np.concatenate([out["F"][0], out["G"][0]])
    for index, values in exact.items():
        assert values[0] == pytest.approx(FG[index])


def test_failed_design_is_nan_with_its_reason(problem):
    x = problem.vector(SPACE.baseline().replace(thrust_to_weight_s1=0.9))
    outcome = evaluate_design(problem, x)
    assert outcome.status == "failed" and "thrust-to-weight" in outcome.error
    assert np.all(np.isnan(outcome.f)) and np.all(np.isnan(outcome.g))


def test_expendable_variant_drops_recovery():
    p = LauncherProblem(MISSION, SPACE, reusable=False)
    assert p.n_obj == 2 and "touchdown" not in p.constraints
    assert not set(RECOVERY_VARIABLES) & set(p.variables)
    d = p.design(p.vector(SPACE.baseline()))
    assert d.recovery_propellant_fraction == 0.0
    out = p.evaluate(p.vector(SPACE.baseline())[None, :], return_as_dictionary=True)
    assert out["status"][0] == "ok" and out["F"].shape == (1, 2)


@pytest.mark.parametrize("pe1_atm, separates", [(0.75, False), (0.31, True)])
def test_flow_separation_constrains_the_stage1_nozzle(problem, pe1_atm, separates):
    """Schmucker: at sea level a nozzle of exit Mach M separates below pe/pa =
    (1.88 M - 1)^-0.64 (about 0.36 for an 80 atm stage-1 nozzle); checked against the
    isentropic exit Mach number computed here from the surfaces' area exponent."""
    from surrogate_mdo.vehicle.propulsion import ATM, performance
    design = SPACE.baseline().replace(chamber_pressure_s1_pa=80 * ATM, exit_pressure_s1_pa=pe1_atm * ATM)
    e = evaluate(design, MISSION)
    g = problem.outputs(e)[1][CONSTRAINTS.index("flow_separation")]
    perf = performance(design.chamber_pressure_s1_pa, pe1_atm * ATM, MISSION.assumptions.propulsion)
    gam = float(perf.combustion.gamma_area)
    ratio = design.chamber_pressure_s1_pa / (pe1_atm * ATM)
    mach = np.sqrt(2 / (gam - 1) * (ratio ** ((gam - 1) / gam) - 1))
    critical = (1.88 * mach - 1) ** -0.64
    assert g == pytest.approx((critical - pe1_atm) / critical, rel=1e-9)
    assert (g > 0) == separates


@pytest.mark.parametrize("reusable", [True, False])
def test_a_vector_of_the_wrong_length_is_refused(reusable):
    p = LauncherProblem(load_mission(), load_design_space(), reusable=reusable)
    for n in (0, p.n_var - 1, p.n_var + 1):
        with pytest.raises(ValueError, match=f"has {p.n_var} values"):
            p.evaluate_design(np.zeros(n))
