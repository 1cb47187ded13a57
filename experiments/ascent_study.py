"""The ascent against the upper stage's thrust: payload capability over stage-2 thrust-to-weight,
and the Δv budget of a design.

Payload capability of a design: the largest payload for which the ascent still reaches the
target orbit (perigee, eccentricity and inclination within the mission's tolerances) within
the dynamic-pressure and axial-load limits; found by a descending scan and bisection on the
payload design variable (the vehicle is re-sized at each payload; 0.02 kg).

    python experiments/ascent_study.py tw --out results/ascent/after.json
    PYTHONPATH=/path/to/older/checkout python experiments/ascent_study.py tw --out before.json
    python experiments/ascent_study.py plot results/ascent/before.json results/ascent/after.json
    python experiments/ascent_study.py budget [--design FILE] [--mission FILE]
    python experiments/ascent_study.py budget --mission experiments/data/ascent_before.toml \
        --design experiments/data/ascent_before_design.toml      # the ascent before issue 16
    python experiments/ascent_study.py smooth [--points 201]

``tw`` sweeps stage-2 thrust-to-weight over its design range with every other design variable
held at the baseline, twice: with the guidance variables (pitch-over angle, coast) held too,
and with them re-solved for the largest capability at each point (the best of a 6 x 2 grid
and the baseline's values, then Nelder-Mead). It uses only the true model's public interface, so it runs on any version
of the package (for the before/after figure). ``budget`` prints the Δv budget of the baseline
(flight/losses.py).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

sys.path.insert(0, str(Path(__file__).resolve().parent))

from surrogate_mdo.inputs import load_design, load_design_space, load_mission
from surrogate_mdo.true_model import evaluate

GUIDANCE = ("pitch_over_gamma_deg", "coast_duration_s")
TOLERANCE_KG = 0.02


def reaches_orbit(e, mission) -> bool:
    o, lim = mission.orbit, mission.limits
    return (e.ok and e.perigee_km >= (o.altitude_m - o.perigee_tolerance_m) / 1e3
            and e.eccentricity <= o.eccentricity_max
            and abs(e.inclination_deg - o.inclination_deg) <= o.inclination_tolerance_deg
            and e.max_q_kpa * 1e3 <= lim.max_dynamic_pressure_pa
            and e.max_axial_g <= lim.max_axial_load_g)


def capability(design, mission, hi: float = 250.0, step: float = 10.0) -> float:
    """Largest payload (kg) the design delivers to the target orbit; 0 if not even 1 kg.
    Down from ``hi`` (2.5 times the mission's 100 kg; no design of the sweeps comes near it) in steps until the orbit is reached, then bisection inside the step: the
    orbit need not be reached by every lighter payload (a guidance that fails with a light,
    quickly accelerating upper stage), so a plain bisection from 0 could stop at the wrong
    edge."""
    def reaches(payload):
        return reaches_orbit(evaluate(design.replace(payload_mass_kg=payload), mission), mission)

    top = hi
    while top > step and not reaches(top - step):
        top -= step
    lo = max(top - step, 1.0)
    if not reaches(lo):
        return 0.0
    while top - lo > TOLERANCE_KG:
        mid = 0.5 * (lo + top)
        if reaches(mid):
            lo = mid
        else:
            top = mid
    return lo


def best_guidance(design, mission, space) -> tuple[float, dict]:
    """Capability with the guidance variables re-solved inside their bounds: the best of a
    coarse grid (and of the design's own values), then Nelder-Mead from there."""
    lower = np.array([space[n].lower for n in GUIDANCE])
    upper = np.array([space[n].upper for n in GUIDANCE])
    scale = upper - lower

    def negative(u):
        x = lower + np.clip(u, 0.0, 1.0) * scale
        return -capability(design.replace(**dict(zip(GUIDANCE, x))), mission)

    own = (np.array([getattr(design, n) for n in GUIDANCE]) - lower) / scale
    grid = [own] + [np.array([a, b]) for a in np.linspace(0.0, 1.0, 6) for b in (0.0, 0.5)]
    values = [negative(u) for u in grid]
    start = grid[int(np.argmin(values))]
    simplex = np.array([start, start + [0.06, 0.0], start + [0.0, 0.25]])
    res = minimize(negative, start, method="Nelder-Mead",
                   options={"initial_simplex": np.clip(simplex, 0, 1), "xatol": 2e-3,
                            "fatol": TOLERANCE_KG, "maxfev": 60})
    best = res.x if res.fun <= min(values) else start
    x = lower + np.clip(best, 0.0, 1.0) * scale
    return -min(res.fun, min(values)), dict(zip(GUIDANCE, map(float, x)))


def sweep_tw(points: int) -> dict:
    mission, space = load_mission(), load_design_space()
    base = space.baseline()
    var = space["thrust_to_weight_s2"]
    rows = []
    for tw in np.linspace(var.lower, var.upper, points):
        d = base.replace(thrust_to_weight_s2=float(tw))
        held = capability(d, mission)
        solved, guidance = best_guidance(d, mission, space)
        rows.append({"thrust_to_weight_s2": float(tw), "capability_held_kg": held,
                     "capability_resolved_kg": solved, **guidance})
        print(json.dumps(rows[-1]), flush=True)
    return {"code": _code_version(),
            "baseline": {n: getattr(base, n) for n in base.__dataclass_fields__},
            "held": "every design variable but stage-2 thrust-to-weight at the baseline",
            "resolved": "as held, with " + " and ".join(GUIDANCE) + " re-solved at each point",
            "rows": rows}


def _code_version() -> str:
    """The commit of the package that ran, never its path on this machine."""
    import subprocess

    import surrogate_mdo
    root = Path(surrogate_mdo.__file__).resolve().parent
    try:
        out = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"],
                             capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        out = ""
    return out or "unknown (not a git checkout)"


def plot(before_path: str, after_path: str, out: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.0, 4.4))
    for path, label, colour in ((before_path, "before", "tab:red"), (after_path, "after", "tab:blue")):
        rows = json.loads(Path(path).read_text())["rows"]
        tw = [r["thrust_to_weight_s2"] for r in rows]
        ax.plot(tw, [r["capability_resolved_kg"] for r in rows], "o-", color=colour,
                label=f"{label}: guidance re-solved")
        ax.plot(tw, [r["capability_held_kg"] for r in rows], "s--", color=colour, alpha=0.6,
                label=f"{label}: guidance held at the baseline")
    ax.set_xlabel("stage-2 thrust-to-weight at ignition")
    ax.set_ylabel("payload to 400 km polar, kg")
    ax.set_title("Payload capability over stage-2 thrust-to-weight\n"
                 "(other design variables at each version's baseline)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


def budget(design_file: str | None, mission_file: str | None) -> None:
    from surrogate_mdo.flight.losses import delta_v_budget
    from surrogate_mdo.vehicle.aerodynamics import build_tables
    mission = load_mission(mission_file)
    design = load_design(design_file, load_design_space())
    e = evaluate(design, mission, histories=True)
    tables = build_tables(e.launcher, mission.assumptions.aerodynamics)
    stack = np.ascontiguousarray(np.stack([tables.cd_off, tables.cd_on, tables.cl, tables.cl]))
    b = delta_v_budget(e.flight.ascent_history, stack,
                       (tables.mach_start, tables.mach_step, tables.alpha_step))
    print(f"orbit reached: perigee {e.perigee_km:.1f} km, apogee {e.apogee_km:.1f} km, "
          f"stage-2 propellant left {e.stage2_propellant_left_kg:.1f} kg")
    print(f"rocket equation on the sized stages (fairing off at stage-2 ignition): "
          f"{rocket_equation_delta_v(e.launcher):.0f} m/s")
    for name, value in (("ideal (propellant burnt)", b.ideal_mps), ("orbit: inertial speed gained",
                        b.orbit_mps), ("gravity", b.gravity_mps), ("drag", b.drag_mps),
                        ("steering", b.steering_mps), ("back-pressure", b.back_pressure_mps),
                        ("residual", b.residual_mps)):
        print(f"  {name:<32}{value:9.1f} m/s")


ASCENT_SWEEPS = (("thrust_to_weight_s2", 0.9, 1.1), ("pitch_over_gamma_deg", 0.99, 1.01),
                 ("coast_duration_s", 0.5, 1.5), ("exit_pressure_s2_pa", 0.8, 1.2),
                 ("propellant_mass_s2_kg", 0.98, 1.02), ("payload_mass_kg", 0.8, 1.1))


def smoothness(points: int) -> dict:
    """Fine one-variable sweeps around the baseline of the ascent's outputs: perigee, apogee
    and the stage-2 propellant left (bench_true_model.jump_ratio: about 1 on a smooth curve or
    at a kink, large at a jump). The payload sweep stops at 1.1 times the baseline's, some
    200 km of perigee short of the orbit: further out the transfer orbit closes into a
    near-circular orbit at the 150 km insertion altitude, whose osculating perigee J2 moves
    by +-20 km from point to point (jump ratio ~5 there, at a perigee constraint of ~2.7)."""
    from bench_true_model import jump_ratio
    mission, base = load_mission(), load_design_space().baseline()
    result = {}
    for name, lo, hi in ASCENT_SWEEPS:
        v0 = getattr(base, name)
        out = [evaluate(base.replace(**{name: float(v)}), mission)
               for v in np.linspace(v0 * lo, v0 * hi, points)]
        ok = [e for e in out if e.ok]
        result[name] = {"points": points, "ok": len(ok), **{
            f"{key}_jump_ratio": jump_ratio(np.array([getattr(e, key) for e in ok]), tol)
            for key, tol in (("perigee_km", 1e-3), ("apogee_km", 1e-3),
                             ("stage2_propellant_left_kg", 1e-3))}}
        print(name, json.dumps(result[name]), flush=True)
    return result


def rocket_equation_delta_v(launcher) -> float:
    """Ideal Δv of both stages with all their ascent propellant, vacuum Isp, the fairing
    dropped at stage-2 ignition (the figure the issue measured)."""
    s1, s2, up = launcher.stage1, launcher.stage2, launcher.upper
    g0 = 9.80665
    m0 = launcher.glom_kg
    m1 = m0 - s1.ascent_propellant_kg
    upper = s2.wet_mass_kg + up.mass_kg + up.payload_mass_kg - up.fairing_mass_kg
    dv1 = g0 * s1.engine.isp_s(0.0) * math.log(m0 / m1)
    dv2 = g0 * s2.engine.isp_s(0.0) * math.log(upper / (upper - s2.propellant_mass_kg))
    return dv1 + dv2


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    t = sub.add_parser("tw", help="capability over stage-2 thrust-to-weight")
    t.add_argument("--points", type=int, default=10)
    t.add_argument("--out", required=True)
    p = sub.add_parser("plot", help="before/after figure from two tw tables")
    p.add_argument("before")
    p.add_argument("after")
    p.add_argument("--out", default="results/ascent/payload_vs_stage2_thrust_to_weight.png")
    b = sub.add_parser("budget", help="Δv budget of the baseline (or --design)")
    b.add_argument("--design")
    b.add_argument("--mission")
    m = sub.add_parser("smooth", help="jump ratios of the ascent's outputs in fine sweeps")
    m.add_argument("--points", type=int, default=201)
    args = ap.parse_args(argv)
    if args.command == "tw":
        table = sweep_tw(args.points)
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(table, indent=1) + "\n")
    elif args.command == "plot":
        plot(args.before, args.after, args.out)
    elif args.command == "smooth":
        smoothness(args.points)
    else:
        budget(args.design, args.mission)
    return 0


if __name__ == "__main__":
    sys.exit(main())
