"""Vehicle plots of the baseline launcher: the side view's geometry against the sizing's
numbers, the mass breakdown's totals, and both plots written as readable PNGs."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from PIL import Image

from surrogate_mdo.inputs import load_design, load_mission
from surrogate_mdo.plots import vehicle as vp
from surrogate_mdo.plots.side_view import plot_side_view
from surrogate_mdo.plots.side_view_geometry import side_view_geometry
from surrogate_mdo.vehicle.sizing import size_launcher


@pytest.fixture(scope="module")
def mission():
    return load_mission()


@pytest.fixture(scope="module", params=[True, False], ids=["reusable", "expendable"])
def launcher(request, mission):
    return size_launcher(load_design(), mission, reusable=request.param)


def parts(g, kind=None, stage=None):
    return [p for p in g.parts if (kind is None or p.kind == kind) and (stage is None or p.stage == stage)]


def test_stages_stack_to_the_launcher_length(launcher, mission):
    g = side_view_geometry(launcher, mission.assumptions.sizing)
    z = g.stage_z_m
    assert z["stage1"][0] == 0.0
    assert z["stage1"][1] == pytest.approx(z["stage2"][0], abs=1e-12)
    assert z["stage2"][1] == pytest.approx(z["upper"][0], abs=1e-12)
    assert z["upper"][1] == pytest.approx(launcher.length_m, rel=1e-12)
    for stage in ("stage1", "stage2"):
        sections = sorted(parts(g, "section", stage), key=lambda p: p.z0_m)
        assert sections[0].z0_m == pytest.approx(z[stage][0], abs=1e-9)
        assert sections[-1].z1_m == pytest.approx(z[stage][1], abs=1e-9)
        for a, b in zip(sections, sections[1:]):
            assert b.z0_m == pytest.approx(a.z1_m, abs=1e-9)


def test_length_margin_recovered_from_the_sizing(launcher, mission):
    """The stage lengths hold the length margin; the drawing infers it from the component
    lengths and the re-sized stage-2 nozzle, and must land on the mission's value."""
    g = side_view_geometry(launcher, mission.assumptions.sizing)
    margin = mission.assumptions.sizing.stage.length_margin
    assert g.length_margin["stage2"] == pytest.approx(margin, rel=1e-9)
    applies = not launcher.reusable or mission.assumptions.sizing.stage.margins_on_reusable_stage
    assert g.length_margin["stage1"] == pytest.approx(margin if applies else 0.0, abs=1e-9)
    assert g.notes == ()


def test_tanks_and_engines_drawn_at_their_sized_dimensions(launcher, mission):
    g = side_view_geometry(launcher, mission.assumptions.sizing)
    R = launcher.diameter_m / 2
    for stage_name, stage in (("stage1", launcher.stage1), ("stage2", launcher.stage2)):
        tanks = {p.name: p for p in parts(g, "tank", stage_name)}
        assert set(tanks) == {"oxidiser_tank", "fuel_tank"}
        for name, p in tanks.items():
            assert p.z1_m - p.z0_m == pytest.approx(stage.component(name).length_m, rel=1e-12)
            assert p.radius_m < R
            lo, hi = g.stage_z_m[stage_name]
            assert lo - 1e-9 <= p.z0_m and p.z1_m <= hi + 1e-9
        engines = [e for e in g.engines if e.stage == stage_name]
        assert len(engines) == stage.engine.count
        exit_d = 2 * math.sqrt(stage.engine.exit_area_m2 / math.pi)
        for e in engines:
            assert 2 * e.chamber.exit_radius_m == pytest.approx(exit_d, rel=1e-9)
            assert e.chamber.length_m == pytest.approx(stage.component("engines").length_m, rel=1e-9)
            assert abs(e.x_m) + e.chamber.exit_radius_m <= R + 1e-9  # within the base
    # Stage-1 nozzle exits on the base plane; the stage-2 nozzle hangs in the interstage.
    assert all(e.z0_m == 0.0 for e in g.engines if e.stage == "stage1")
    inter = next(p for p in g.parts if p.name == "interstage")
    e2 = next(e for e in g.engines if e.stage == "stage2")
    assert inter.z0_m - 1e-9 <= e2.z0_m < inter.z1_m == pytest.approx(g.stage_z_m["stage2"][0])


def test_recovery_hardware_only_on_the_reusable_stage(launcher, mission):
    g = side_view_geometry(launcher, mission.assumptions.sizing)
    kinds = {p.kind: p for p in g.parts}
    if launcher.reusable:
        lengths = {c.name: c.length_m for c in launcher.recovery_systems}
        assert kinds["legs"].z1_m - kinds["legs"].z0_m == pytest.approx(lengths["landing_legs"])
        assert kinds["fins"].z1_m - kinds["fins"].z0_m == pytest.approx(lengths["grid_fins"])
        assert kinds["shield"].z1_m == pytest.approx(lengths["heat_shield"])
        inter = next(p for p in g.parts if p.name == "interstage")
        assert inter.z1_m - inter.z0_m == pytest.approx(lengths["interstage"])
    else:
        assert not {"legs", "fins", "shield"} & set(kinds)


@pytest.mark.parametrize("profile", ["ogive", "cone"])
def test_nose_profile_closes_at_the_tip(launcher, mission, profile):
    a = mission.assumptions.sizing
    a = dataclasses.replace(a, upper=dataclasses.replace(a.upper, fairing_profile=profile))
    g = side_view_geometry(launcher, a)
    z = np.array([p[0] for p in g.nose_profile])
    r = np.array([p[1] for p in g.nose_profile])
    R = launcher.diameter_m / 2
    nose_base = launcher.length_m - launcher.upper.fairing_nose_length_m
    assert r[0] == pytest.approx(R) and z[0] == pytest.approx(nose_base)
    assert z[-1] == pytest.approx(launcher.length_m) and r[-1] == pytest.approx(0.0, abs=1e-12)
    assert np.all(np.diff(z) >= -1e-12) and np.all(np.diff(r) <= 1e-12)
    if profile == "ogive":  # tangent to the cylinder: fuller than the cone at mid-length
        mid = np.argmin(abs(z - z[0] - 0.5 * (z[-1] - z[0])))
        assert r[mid] > 0.7 * R  # baseline: ogive ~0.79 R, cone ~0.55 R


def test_other_assumptions_are_flagged(launcher, mission):
    a = mission.assumptions.sizing
    other = dataclasses.replace(a, engine=dataclasses.replace(a.engine, nozzle_half_angle_deg=20.0))
    g = side_view_geometry(launcher, other)
    assert any("engine outline" in n for n in g.notes)


def test_lift_off_blocks_add_up_to_the_glom(launcher):
    blocks = vp.lift_off_blocks(launcher)
    total = sum(m for _, segments in blocks for _, m, _ in segments)
    assert total == pytest.approx(launcher.glom_kg, rel=1e-12)
    stage1 = dict((n, m) for n, m, _ in blocks[0][1])
    assert ("entry-burn propellant" in stage1) == launcher.reusable


def _assert_png(path):
    with open(path, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    with Image.open(path) as im:
        w, h = im.size
        pixels = np.asarray(im.convert("L"), dtype=float)
    assert 1000 <= w <= 1700 and 700 <= h <= 1700, (w, h)
    assert pixels.std() > 5.0


def test_plots_written(launcher, mission, tmp_path):
    name = "reusable" if launcher.reusable else "expendable"
    p1 = vp.plot_mass_breakdown(launcher, tmp_path / f"{name}/mass.png", title="baseline")
    p2 = plot_side_view(launcher, tmp_path / f"{name}/side.png", title="baseline",
                        assumptions=mission.assumptions.sizing)
    p3 = plot_side_view(launcher, tmp_path / f"{name}/side_default.png")
    for p in (p1, p2, p3):
        _assert_png(p)
