"""The archive: one process at a time, readable or refused in one sentence, outputs kept."""

import os
import signal
import socket
import sqlite3
import subprocess
import sys

import numpy as np
import pytest

from surrogate_mdo.optimizer import Archive, ProcessPoolEvaluator, optimize
from surrogate_mdo.optimizer.archive import ArchiveError
from surrogate_mdo.optimizer.lock import Locked
from surrogate_mdo.optimizer.testing import Instrumented, small_algorithm


def test_a_second_opener_is_refused_naming_the_holder(tmp_path):
    path = tmp_path / "a.sqlite"
    with Archive(path):
        with pytest.raises(Locked) as info:
            Archive(path)
        message = str(info.value)
        assert f"process {os.getpid()}" in message and socket.gethostname() in message
        assert str(path) in message and "\n" not in message
    Archive(path).close()  # released on close


def test_a_killed_holder_leaves_no_stale_lock(tmp_path):
    path = tmp_path / "a.sqlite"
    code = ("import sys, time; from surrogate_mdo.optimizer import Archive; a = Archive(sys.argv[1]); "
            "print('locked', flush=True); time.sleep(60)")
    holder = subprocess.Popen([sys.executable, "-c", code, str(path)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(Locked, match=f"process {holder.pid} "):
            Archive(path)
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
        holder.stdout.close()
    Archive(path).close()


def test_garbage_is_refused_in_one_sentence(tmp_path):
    path = tmp_path / "a.sqlite"
    path.write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(ArchiveError, match="not a readable archive"):
        Archive(path)
    Archive(tmp_path / "b.sqlite").close()
    with pytest.raises(ArchiveError, match="no archive here"):
        Archive(tmp_path / "missing.sqlite", create=False)


def test_another_identity_is_refused(tmp_path):
    p = Instrumented("zdt1", n_var=3)
    optimize(p, small_algorithm(), budget=8, seed=1, archive=tmp_path / "x.sqlite", identity={"mission": "a"})
    with pytest.raises(ArchiveError, match="another run: identity"):
        optimize(p, small_algorithm(), budget=8, seed=1, archive=tmp_path / "x.sqlite", identity={"mission": "b"})


def test_the_reference_point_reaches_the_algorithm_and_another_one_is_refused(tmp_path):
    p = Instrumented("zdt1", n_var=3)
    alg = small_algorithm()
    optimize(p, alg, budget=8, seed=1, archive=tmp_path / "x.sqlite", ref_point=[1.1, 9.0])
    assert alg.ref_point.tolist() == [1.1, 9.0]
    with pytest.raises(ArchiveError, match="another run: ref_point"):
        optimize(p, small_algorithm(), budget=8, seed=1, archive=tmp_path / "x.sqlite", ref_point=[1.1, 8.0])


@pytest.mark.parametrize("executor", ["serial", "process"])
def test_each_evaluation_keeps_the_record_it_was_evaluated_with(tmp_path, executor):
    p = Instrumented("zdt1", n_var=3, with_record=True, fail_above=0.8)
    ex = ProcessPoolEvaluator(2) if executor == "process" else None
    try:
        res = optimize(p, small_algorithm(), budget=12, seed=4, archive=tmp_path / "r.sqlite", executor=ex)
    finally:
        if ex is not None:
            ex.close()
    assert len(res.records) == 12
    ok = res.status == "ok"
    assert (~ok).any()  # failed ones keep their record too
    for x, f, r, good in zip(res.X, res.F, res.records, ok):
        assert r["x0"] == x[0]
        assert r["sum_f"] == pytest.approx(np.sum(f)) if good else np.isnan(r["sum_f"])


def test_an_archive_of_the_first_schema_is_opened_and_resumed(tmp_path):
    path = tmp_path / "old.sqlite"
    p = Instrumented("zdt1", n_var=3)
    optimize(p, small_algorithm(), budget=12, seed=1, archive=path)
    with sqlite3.connect(path) as db:  # back to the columns of the first archives, last cycle lost
        for table, column in (("evaluations", "record"), ("cycles", "n_failed"), ("cycles", "n_error")):
            db.execute(f"ALTER TABLE {table} DROP COLUMN {column}")
        db.execute("DELETE FROM evaluations WHERE cycle = 1")
        db.execute("DELETE FROM cycles WHERE cycle = 1")
    res = optimize(p, small_algorithm(), budget=12, seed=1, archive=path)
    assert len(res.X) == 12 and list(res.history.n_error) == [0, 0]
