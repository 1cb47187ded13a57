"""Same seed, same archive; a run killed with SIGKILL resumes to the uninterrupted archive."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pytest

from surrogate_mdo.optimizer import NSGA2Baseline, optimize
from surrogate_mdo.optimizer.testing import Instrumented, dump_archive as _dump, small_algorithm

BUDGET = 20


@pytest.mark.parametrize("name", ["zdt1", "c2dtlz2"])  # c2dtlz2: constrained, so two searches per cycle
def test_same_seed_same_archive_and_different_seed_differs(tmp_path, name):
    p = Instrumented(name, n_var=5)
    for name, seed in (("a", 3), ("b", 3), ("c", 4)):
        optimize(p, small_algorithm(), budget=BUDGET, seed=seed, archive=tmp_path / f"{name}.sqlite")
    a, b, c = (_dump(tmp_path / f"{n}.sqlite") for n in "abc")
    assert len(a["evaluations"]) == BUDGET
    assert a == b
    assert a["evaluations"] != c["evaluations"]


def test_resume_refuses_another_runs_archive(tmp_path):
    p = Instrumented("zdt1", n_var=3)
    optimize(p, small_algorithm(), budget=8, seed=1, archive=tmp_path / "x.sqlite")
    with pytest.raises(ValueError, match="another run: seed"):
        optimize(p, small_algorithm(), budget=8, seed=2, archive=tmp_path / "x.sqlite")


def test_nsga2_baseline_replays_on_resume(tmp_path):
    p = Instrumented("zdt1", n_var=3)
    full = optimize(p, NSGA2Baseline(pop_size=8, n_offsprings=4), budget=24, seed=5, archive=tmp_path / "full.sqlite")
    optimize(p, NSGA2Baseline(pop_size=8, n_offsprings=4), budget=24, seed=5, archive=tmp_path / "part.sqlite")
    # drop the last two cycles, as if killed after cycle 2, then resume
    with sqlite3.connect(tmp_path / "part.sqlite") as db:
        db.execute("DELETE FROM evaluations WHERE cycle >= 3")
        db.execute("DELETE FROM cycles WHERE cycle >= 3")
    resumed = optimize(p, NSGA2Baseline(pop_size=8, n_offsprings=4), budget=24, seed=5, archive=tmp_path / "part.sqlite")
    assert np.array_equal(full.X, resumed.X) and np.array_equal(full.F, resumed.F)
    assert _dump(tmp_path / "full.sqlite") == _dump(tmp_path / "part.sqlite")


_CHILD = """
import sys
from surrogate_mdo.optimizer import optimize
from surrogate_mdo.optimizer.testing import Instrumented, dump_archive as _dump, small_algorithm
optimize(Instrumented("zdt1", n_var=3, delay_s={delay}), small_algorithm(), budget={budget}, seed=11,
         archive={archive!r})
"""


def _n_done(path):
    if not os.path.exists(path):
        return 0
    try:
        with sqlite3.connect(path, timeout=1) as db:
            return db.execute("SELECT COUNT(*) FROM evaluations WHERE status != 'pending'").fetchone()[0]
    except sqlite3.OperationalError:
        return 0


@pytest.mark.parametrize("kill_after", [9, 14])
def test_kill_minus_9_then_resume_equals_uninterrupted(tmp_path, kill_after):
    reference = tmp_path / "reference.sqlite"
    optimize(Instrumented("zdt1", n_var=3), small_algorithm(), budget=BUDGET, seed=11, archive=reference)

    killed = tmp_path / "killed.sqlite"
    code = _CHILD.format(delay=0.05, budget=BUDGET, archive=str(killed))
    child = subprocess.Popen([sys.executable, "-c", code])
    deadline = time.time() + 60
    while _n_done(killed) < kill_after and child.poll() is None and time.time() < deadline:
        time.sleep(0.01)
    assert child.poll() is None, "the child finished before it could be killed"
    os.kill(child.pid, signal.SIGKILL)
    child.wait()
    n_before = _n_done(killed)
    assert kill_after <= n_before < BUDGET

    optimize(Instrumented("zdt1", n_var=3), small_algorithm(), budget=BUDGET, seed=11, archive=killed)
    assert _dump(killed) == _dump(reference)
    with sqlite3.connect(killed) as db:
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        times = db.execute("SELECT t_completed FROM evaluations").fetchall()
    assert all(t is not None for (t,) in times)
