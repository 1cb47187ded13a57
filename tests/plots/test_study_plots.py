"""Study plots: choose_highlights on constructed fronts, hypervolume bands, and every plot
written as a readable PNG, including one-design and two-objective inputs."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from surrogate_mdo.plots import study as sp
from surrogate_mdo.plots.parallel import plot_parallel_coordinates

OBJ3 = ("payload_kg", "cost_per_launch_musd", "touchdown_speed_mps")
OBJ2 = ("payload_kg", "cost_per_launch_musd")


def natural(F: np.ndarray) -> pd.DataFrame:
    """Minimisation-space points in [0, 1] as natural objectives (payload maximised)."""
    F = np.atleast_2d(F)
    cols = {"payload_kg": 250.0 - 200.0 * F[:, 0], "cost_per_launch_musd": 5.0 + 5.0 * F[:, 1]}
    if F.shape[1] > 2:
        cols["touchdown_speed_mps"] = 1.0 + 9.0 * F[:, 2]
    return pd.DataFrame(cols)


def simplex_front(steps: int = 6) -> np.ndarray:
    pts = [(i / steps, j / steps, (steps - i - j) / steps)
           for i, j in itertools.product(range(steps + 1), repeat=2) if i + j <= steps]
    return np.array(pts)


def assert_png(path, min_width=1000, max_width=1700):
    assert path.exists()
    with open(path, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    with Image.open(path) as im:
        w, h = im.size
        pixels = np.asarray(im.convert("L"), dtype=float)
    assert min_width <= w <= max_width and 500 <= h <= 1700, (w, h)
    assert pixels.std() > 5.0  # not a blank canvas


# --------------------------------------------------------------------------- highlights

def test_highlights_on_simplex_front_pick_extremes_and_centre():
    F = simplex_front(6)
    rng = np.random.default_rng(3)
    order = rng.permutation(len(F))
    F = F[order]
    h = sp.choose_highlights(natural(F))
    assert set(h) == {"max payload", "min cost", "knee"}
    # Best payload is the whole edge f1 = 0; ties break on cost, then touchdown speed.
    np.testing.assert_allclose(F[h["max payload"]], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(F[h["min cost"]], [0.0, 0.0, 1.0])
    # Closest to the ideal point after normalisation: the centre of the simplex.
    np.testing.assert_allclose(F[h["knee"]], [1 / 3, 1 / 3, 1 / 3])


def test_min_cost_tie_breaks_on_payload():
    F = np.array([[0.5, 0.0, 0.0], [0.2, 0.0, 0.9], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0]])
    h = sp.choose_highlights(natural(F))
    assert h["min cost"] == 1  # cost tied with row 0, better payload
    assert h["max payload"] == 3


def test_knee_on_an_l_shaped_front():
    F = np.array([[0.0, 1.0], [0.05, 0.3], [0.1, 0.1], [0.3, 0.05], [1.0, 0.0]])
    perm = np.array([3, 0, 4, 2, 1])
    h = sp.choose_highlights(natural(F[perm]), objectives=OBJ2, senses=("max", "min"))
    assert perm[h["knee"]] == 2
    assert perm[h["max payload"]] == 0
    assert perm[h["min cost"]] == 4


def test_knee_is_not_fooled_by_objective_scales():
    # Same front as above with cost in other units: min-max normalisation removes the scale.
    F = np.array([[0.0, 1.0], [0.05, 0.3], [0.1, 0.1], [0.3, 0.05], [1.0, 0.0]])
    df = natural(F)
    df["cost_per_launch_musd"] *= 1000.0
    assert sp.choose_highlights(df, OBJ2, ("max", "min"))["knee"] == 2


def test_one_and_two_point_fronts():
    one = natural(np.array([[0.3, 0.4, 0.5]]))
    assert sp.choose_highlights(one) == {"max payload": 0, "min cost": 0, "knee": 0}
    two = natural(np.array([[1.0, 0.0, 1.0], [0.0, 1.0, 0.0]]))
    h = sp.choose_highlights(two)
    assert h == {"max payload": 1, "min cost": 0, "knee": 1}  # (0,1,0) nearer the ideal
    tie = natural(np.array([[1.0, 0.0], [0.0, 1.0]]))
    assert sp.choose_highlights(tie, OBJ2, ("max", "min"))["knee"] == 0


def test_rows_with_nan_are_never_chosen():
    df = natural(np.array([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5], [1.0, 0.2, 0.1]]))
    df.loc[0, "touchdown_speed_mps"] = np.nan
    h = sp.choose_highlights(df)
    assert 0 not in h.values()
    assert all(isinstance(v, int) for v in h.values())
    df["payload_kg"] = np.nan
    with pytest.raises(ValueError):
        sp.choose_highlights(df)


def test_bad_senses_rejected():
    with pytest.raises(ValueError):
        sp.choose_highlights(natural(simplex_front(2)), senses=("max", "min"))
    with pytest.raises(ValueError):
        sp.choose_highlights(natural(simplex_front(2)), senses=("up", "min", "min"))


def test_front_2d_keeps_the_non_dominated_designs_in_payload_order():
    payload = np.array([100.0, 200.0, 150.0, 120.0, 200.0, np.nan])
    cost = np.array([5.0, 8.0, 9.0, 6.0, 7.0, 1.0])
    # (150, 9) is dominated by (200, 7), (200, 8) by (200, 7); NaN row left out.
    assert list(sp.front_2d(payload, cost)) == [0, 3, 4]


# --------------------------------------------------------------------------- hypervolume bands

def test_bands_hold_the_last_value_and_cover_the_common_range():
    a = pd.DataFrame({"n_evaluations": [10, 20, 30], "hypervolume": [np.nan, 1.0, 2.0]})
    b = pd.DataFrame({"n_evaluations": [15, 25, 40], "hypervolume": [0.5, 1.5, 3.0]})
    c = pd.DataFrame({"n_evaluations": [15, 30], "hypervolume": [0.2, 4.0]})
    band = sp.hypervolume_bands([a, b, c])
    # Every run has a value from 15 (b's and c's start) to 30 (a's and c's end).
    assert list(band["n_evaluations"]) == [15, 20, 25, 30]
    # At 15: a 0 (NaN: no feasible design yet), b 0.5, c 0.2.
    np.testing.assert_allclose(band.iloc[0][["median", "min", "max"]], [0.2, 0.0, 0.5])
    # At 25: a 1.0 (held from 20), b 1.5, c 0.2 (held from 15).
    np.testing.assert_allclose(band.iloc[2][["median", "min", "max"]], [1.0, 0.2, 1.5])
    np.testing.assert_allclose(band.iloc[3][["median", "min", "max"]], [2.0, 1.5, 4.0])
    assert not band.isna().any().any()
    assert sp.hypervolume_bands([]).empty


# --------------------------------------------------------------------------- the plots

@pytest.fixture(scope="module")
def study_frames():
    rng = np.random.default_rng(7)
    F = simplex_front(5)
    pareto = natural(F)
    pareto["diameter_m"] = rng.uniform(1.0, 1.8, len(F))
    pareto["payload_mass_kg"] = pareto["payload_kg"]
    pareto["chamber_pressure_s1_pa"] = rng.uniform(3e6, 2e7, len(F))
    feasible = natural(np.clip(simplex_front(8) + rng.uniform(0.0, 0.4, (45, 3)), 0, 1.5))
    history = pd.DataFrame({"n_evaluations": np.arange(20, 201, 20),
                            "hypervolume": [np.nan] + list(np.linspace(0.1, 0.9, 9)),
                            "n_feasible": np.arange(0, 100, 10)})
    return pareto, feasible, history


VARIABLES = ["diameter_m", "payload_mass_kg", "chamber_pressure_s1_pa"]
BOUNDS = {"diameter_m": (1.0, 1.8), "payload_mass_kg": (50.0, 250.0),
          "chamber_pressure_s1_pa": (3.04e6, 2.03e7)}
UNITS = {"diameter_m": "m", "payload_mass_kg": "kg", "chamber_pressure_s1_pa": "Pa"}


def test_all_study_plots_on_a_three_objective_front(study_frames, tmp_path):
    pareto, feasible, history = study_frames
    h = sp.choose_highlights(pareto)
    expendable = natural(np.column_stack([np.linspace(0, 1, 8), 1 - np.linspace(0, 1, 8) ** 0.5]))
    other = history.assign(hypervolume=history["hypervolume"] * 0.7)
    paths = [
        sp.plot_front_3d(pareto, tmp_path / "f3d.png", all_feasible=feasible, highlight=h),
        sp.plot_front_projections(pareto, tmp_path / "proj.png", all_feasible=feasible, highlight=h),
        plot_parallel_coordinates(pareto, VARIABLES, tmp_path / "pc.png", bounds=BOUNDS,
                                     units=UNITS, highlight=h),
        sp.plot_hypervolume(history, tmp_path / "hv.png", others={"NSGA-II": other}),
        sp.plot_hypervolume_bands({"SA": [history, other], "NSGA-II": [other]},
                                  tmp_path / "bands.png", reference_hv=1.0),
        sp.plot_reuse_comparison(pareto, expendable, tmp_path / "reuse.png"),
    ]
    for p in paths:
        assert_png(p)


def test_plots_handle_one_design_and_two_objectives(tmp_path):
    one = natural(np.array([[0.2, 0.3, 0.4]])).assign(diameter_m=1.2)
    h = sp.choose_highlights(one)
    assert_png(sp.plot_front_3d(one, tmp_path / "a.png", highlight=h))
    assert_png(sp.plot_front_projections(one, tmp_path / "b.png", highlight=h))
    assert_png(plot_parallel_coordinates(one, ["diameter_m"], tmp_path / "c.png"))
    two_obj = natural(np.array([[0.0, 1.0], [0.3, 0.2], [1.0, 0.0]]))
    h2 = sp.choose_highlights(two_obj, OBJ2, ("max", "min"))
    assert_png(sp.plot_front_3d(two_obj, tmp_path / "d.png", objectives=OBJ2, highlight=h2))
    assert_png(sp.plot_front_projections(two_obj, tmp_path / "e.png", objectives=OBJ2,
                                         all_feasible=two_obj, highlight=h2))
    assert_png(sp.plot_reuse_comparison(one, two_obj.iloc[:1], tmp_path / "f.png"))
    single = pd.DataFrame({"n_evaluations": [20], "hypervolume": [0.4]})
    assert_png(sp.plot_hypervolume(single, tmp_path / "g.png"))
    assert_png(sp.plot_hypervolume_bands({"SA": [single]}, tmp_path / "h.png"))


def test_projections_reject_four_objectives(tmp_path):
    df = natural(simplex_front(2)).assign(extra=1.0)
    with pytest.raises(ValueError):
        sp.plot_front_projections(df, tmp_path / "x.png", objectives=OBJ3 + ("extra",))


# --------------------------------------------------------------------------- nearly constant objective

def _captured(monkeypatch):
    """Keep the figure a plot function saves, drawn, instead of closing it."""
    figures = []

    def keep(fig, path):
        fig.canvas.draw()
        figures.append(fig)
        return path
    monkeypatch.setattr(sp, "save_png", keep)
    return figures


def _offset_texts(fig):
    texts = []
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis) + ((ax.zaxis,) if hasattr(ax, "zaxis") else ()):
            texts.append(axis.get_offset_text().get_text())
    return [t for t in texts if t]


@pytest.mark.parametrize("plot", ["plot_front_projections", "plot_front_3d"])
def test_nearly_constant_objective_is_drawn_at_its_value_and_said_so(monkeypatch, tmp_path, plot):
    """Touchdown speeds of 0.5 m/s plus 1e-9 of noise: no axis may draw the noise as a spread
    through an offset ('1e-9 + 5e-1'), and the plot says the objective is nearly constant."""
    figures = _captured(monkeypatch)
    front = natural(simplex_front(5))
    front["touchdown_speed_mps"] = 0.5 + 1e-9 * np.random.default_rng(0).random(len(front))
    getattr(sp, plot)(front, tmp_path / "front.png", objectives=OBJ3)
    fig = figures[0]
    assert _offset_texts(fig) == []
    notes = [t.get_text() for t in fig.texts if "nearly constant" in t.get_text()]
    assert notes and "touchdown speed" in notes[0] and "0.5 m/s" in notes[0]
    import matplotlib.pyplot as plt
    plt.close(fig)


def test_spread_objective_gets_no_constant_note(monkeypatch, tmp_path):
    figures = _captured(monkeypatch)
    sp.plot_front_projections(natural(simplex_front(5)), tmp_path / "front.png", objectives=OBJ3)
    assert not [t for t in figures[0].texts if "nearly constant" in t.get_text()]
    import matplotlib.pyplot as plt
    plt.close(figures[0])
